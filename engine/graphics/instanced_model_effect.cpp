#include "engine/graphics/instanced_model_effect.h"

#include <stdexcept>
#include <string>
#include <vector>

#include <glm/gtc/type_ptr.hpp>

#include "engine/content/palette_limit.h"
#include "engine/graphics/affine_rows.h"
#include "engine/graphics/gl.h"
#include "engine/graphics/gpu_model.h"
#include "engine/graphics/skin_influences.h"

namespace engine {
namespace {

// Unit 0 holds the diffuse texture, as in the single-character effect.
constexpr int kPaletteTextureUnit = 1;
constexpr int kWorldTextureUnit = 2;

std::vector<std::string> Defines(InstancedSkinning skinning, int skinVariant) {
  if (skinning == InstancedSkinning::kPassThrough) return {"PASS_THROUGH 1"};
  return {"SKIN_INFLUENCES " + std::to_string(skinVariant == 0 ? 4 : skinVariant)};
}

void MakeTextureBuffer(unsigned* buffer, unsigned* texture) {
  glGenBuffers(1, buffer);
  glBindBuffer(GL_TEXTURE_BUFFER, *buffer);
  // One identity matrix, so a draw before the first upload reads something defined.
  glm::vec4 identity[kAffineRowsPerMatrix];
  const glm::mat4 matrix(1.0f);
  ToAffineRows(&matrix, 1, identity);
  glBufferData(GL_TEXTURE_BUFFER, sizeof(identity), identity, GL_STREAM_DRAW);
  glGenTextures(1, texture);
  glBindTexture(GL_TEXTURE_BUFFER, *texture);
  glTexBuffer(GL_TEXTURE_BUFFER, GL_RGBA32F, *buffer);
  glBindBuffer(GL_TEXTURE_BUFFER, 0);
}

}  // namespace

InstancedModelEffect::Variant::Variant(InstancedSkinning skinning, int variant, bool depthOnly)
    : skinVariant(variant),
      program("animated_model_instanced.vert",
              depthOnly ? "depth_only.frag" : "animated_model.frag", Defines(skinning, variant)),
      lighting(program),
      viewProjection(program.Location("matVP")),
      viewInverse(program.Location("matVI")),
      bonesPerInstance(program.Location("bonesPerInstance")),
      firstInstance(program.Location("firstInstance")) {
  program.Use();
  glUniform1i(program.Location("bonePalette"), kPaletteTextureUnit);
  glUniform1i(program.Location("instanceWorlds"), kWorldTextureUnit);
  glUniform1i(program.Location("debugBone"), -1);  // animated_model.frag's heatmap stays off
}

InstancedModelEffect::InstancedModelEffect(InstancedSkinning skinning) {
  for (bool depthOnly : {false, true}) {
    Variants& variants = depthOnly ? depthVariants_ : variants_;
    if (skinning == InstancedSkinning::kSkinned) {
      for (int variant : kSkinVariants)
        variants.push_back(std::make_unique<Variant>(skinning, variant, depthOnly));
    } else {
      variants.push_back(std::make_unique<Variant>(skinning, 0, depthOnly));
    }
  }
  MakeTextureBuffer(&paletteBuffer_, &paletteTexture_);
  MakeTextureBuffer(&worldBuffer_, &worldTexture_);
  paletteCapacity_ = worldCapacity_ = sizeof(glm::vec4) * kAffineRowsPerMatrix;
  GLint maxTexels = 0;
  glGetIntegerv(GL_MAX_TEXTURE_BUFFER_SIZE, &maxTexels);
  maxTexels_ = maxTexels > 0 ? static_cast<size_t>(maxTexels) : 65536;  // GL 3.3's minimum
}

InstancedModelEffect::~InstancedModelEffect() {
  if (paletteTexture_) glDeleteTextures(1, &paletteTexture_);
  if (paletteBuffer_) glDeleteBuffers(1, &paletteBuffer_);
  if (worldTexture_) glDeleteTextures(1, &worldTexture_);
  if (worldBuffer_) glDeleteBuffers(1, &worldBuffer_);
}

void InstancedModelEffect::SetView(const glm::mat4& view) {
  viewMatrix_ = view;
  cameraDirty_ = true;
}

void InstancedModelEffect::SetProjection(const glm::mat4& projection) {
  projectionMatrix_ = projection;
  cameraDirty_ = true;
}

void InstancedModelEffect::Apply() {
  if (cameraDirty_) {
    const glm::mat4 viewProjection = projectionMatrix_ * viewMatrix_;
    const glm::mat4 viewInverse = glm::inverse(viewMatrix_);
    for (const Variants* variants : {&variants_, &depthVariants_}) {
      for (const auto& variant : *variants) {
        variant->program.Use();
        glUniformMatrix4fv(variant->viewProjection, 1, GL_FALSE, glm::value_ptr(viewProjection));
        glUniformMatrix4fv(variant->viewInverse, 1, GL_FALSE, glm::value_ptr(viewInverse));
      }
    }
    cameraDirty_ = false;
  }
}

void InstancedModelEffect::SetLights(const SceneLights& lights, const glm::vec3& eyePosition) {
  for (const auto& variant : variants_) {
    variant->program.Use();
    variant->lighting.SetLights(lights, eyePosition);
  }
}

size_t InstancedModelEffect::MaxInstancesPerBatch(size_t bonesPerInstance) const {
  // The palette needs more texels than the one world matrix whenever there is at least one bone.
  const size_t texelsPerInstance =
      kAffineRowsPerMatrix * (bonesPerInstance > 0 ? bonesPerInstance : 1);
  const size_t perBatch = maxTexels_ / texelsPerInstance;
  return perBatch > 0 ? perBatch : 1;
}

void InstancedModelEffect::Upload(unsigned buffer, size_t* capacity, const void* data,
                                  size_t bytes) {
  glBindBuffer(GL_TEXTURE_BUFFER, buffer);
  // Orphan the old storage (same size, so the driver can recycle it) and write the frame whole.
  if (bytes > *capacity) *capacity = bytes;
  glBufferData(GL_TEXTURE_BUFFER, static_cast<GLsizeiptr>(*capacity), nullptr, GL_STREAM_DRAW);
  glBufferSubData(GL_TEXTURE_BUFFER, 0, static_cast<GLsizeiptr>(bytes), data);
  glBindBuffer(GL_TEXTURE_BUFFER, 0);
}

void InstancedModelEffect::UploadBatch(size_t first, size_t batch) {
  const size_t matrices = batch * bonesPerInstanceValue_;
  // Grows only for a batch larger than any before; resize keeps the old storage otherwise.
  if (worldRows_.size() < kAffineRowsPerMatrix * batch) {
    worldRows_.resize(kAffineRowsPerMatrix * batch);
  }
  ToAffineRows(worlds_ + first, batch, worldRows_.data());
  Upload(paletteBuffer_, &paletteCapacity_,
         paletteRows_ + kAffineRowsPerMatrix * first * bonesPerInstanceValue_,
         sizeof(glm::vec4) * kAffineRowsPerMatrix * matrices);
  Upload(worldBuffer_, &worldCapacity_, worldRows_.data(),
         sizeof(glm::vec4) * kAffineRowsPerMatrix * batch);
  ++uploads_;
}

void InstancedModelEffect::BindBuffers() {
  glActiveTexture(GL_TEXTURE0 + kPaletteTextureUnit);
  glBindTexture(GL_TEXTURE_BUFFER, paletteTexture_);
  glActiveTexture(GL_TEXTURE0 + kWorldTextureUnit);
  glBindTexture(GL_TEXTURE_BUFFER, worldTexture_);
  glActiveTexture(GL_TEXTURE0);
}

void InstancedModelEffect::SetInstances(const glm::vec4* paletteRows, size_t bonesPerInstance,
                                        const glm::mat4* worlds, size_t count) {
  if (bonesPerInstance > static_cast<size_t>(kMaxPaletteBones)) {
    throw std::length_error("instanced palette of " + std::to_string(bonesPerInstance) +
                            " bones exceeds the " + std::to_string(kMaxPaletteBones) +
                            "-bone limit");
  }
  paletteRows_ = paletteRows;
  worlds_ = worlds;
  bonesPerInstanceValue_ = bonesPerInstance;
  count_ = count;
  uploaded_ = count > 0 && count <= MaxInstancesPerBatch(bonesPerInstance);
  if (uploaded_) UploadBatch(0, count);
}

void InstancedModelEffect::DrawParts(const Variants& variants, const GpuModel& model, size_t first,
                                     size_t instances, int lod, bool cullClosedBackFaces) {
  for (const auto& variant : variants) {
    if (variant->skinVariant != 0 && model.PartsWithSkinVariant(variant->skinVariant) == 0)
      continue;
    variant->program.Use();
    glUniform1i(variant->bonesPerInstance, static_cast<GLint>(bonesPerInstanceValue_));
    glUniform1i(variant->firstInstance, static_cast<GLint>(first));
    drawCalls_ += model.DrawInstanced(variant->lighting, static_cast<uint32_t>(instances),
                                      variant->skinVariant, lod, cullClosedBackFaces);
  }
}

void InstancedModelEffect::Draw(const GpuModel& model) {
  Draw(model, 0, count_);
}

void InstancedModelEffect::Draw(const GpuModel& model, size_t first, size_t count, int lod,
                                bool cullClosedBackFaces) {
  DrawRange(variants_, model, first, count, lod, cullClosedBackFaces);
}

void InstancedModelEffect::DrawDepth(const GpuModel& model, size_t first, size_t count, int lod,
                                     bool cullClosedBackFaces) {
  DrawRange(depthVariants_, model, first, count, lod, cullClosedBackFaces);
}

void InstancedModelEffect::DrawRange(const Variants& variants, const GpuModel& model, size_t first,
                                     size_t count, int lod, bool cullClosedBackFaces) {
  if (first >= count_) return;
  const size_t end = count > count_ - first ? count_ : first + count;
  if (end == first) return;
  BindBuffers();
  if (uploaded_) {
    DrawParts(variants, model, first, end - first, lod, cullClosedBackFaces);
    return;
  }
  // Too large for one texture buffer: upload and draw the range batch by batch.
  const size_t perBatch = MaxInstancesPerBatch(bonesPerInstanceValue_);
  for (size_t begin = first; begin < end; begin += perBatch) {
    const size_t batch = end - begin < perBatch ? end - begin : perBatch;
    UploadBatch(begin, batch);
    BindBuffers();
    DrawParts(variants, model, 0, batch, lod, cullClosedBackFaces);
  }
}

void InstancedModelEffect::DrawInstances(const GpuModel& model, const glm::vec4* paletteRows,
                                         size_t bonesPerInstance, const glm::mat4* worlds,
                                         size_t count) {
  SetInstances(paletteRows, bonesPerInstance, worlds, count);
  Draw(model);
}

}  // namespace engine
