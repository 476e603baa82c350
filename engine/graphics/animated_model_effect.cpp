#include "engine/graphics/animated_model_effect.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/gtc/type_ptr.hpp>

#include "engine/content/palette_limit.h"
#include "engine/graphics/affine_rows.h"
#include "engine/graphics/gl.h"
#include "engine/graphics/heatmap_palette.h"

namespace engine {
namespace {

// Texture unit 0 holds the diffuse texture; the palette uses its own unit.
constexpr int kPaletteTextureUnit = 1;

}  // namespace

AnimatedModelEffect::AnimatedModelEffect()
    : program_("animated_model.vert", "animated_model.frag"),
      lighting_(program_),
      world_(program_.Location("matW")),
      viewInverse_(program_.Location("matVI")),
      worldViewProjection_(program_.Location("matWVP")),
      paletteSampler_(program_.Location("bonePalette")),
      paletteBase_(program_.Location("paletteBase")),
      debugBone_(program_.Location("debugBone")),
      stagedRows_(size_t(kAffineRowsPerMatrix) * kMaxPaletteBones * kMaxStagedPalettes) {
  // Identity palettes until the first upload, so a stray draw shows the bind pose.
  const std::vector<glm::mat4> identity(kMaxPaletteBones * kMaxStagedPalettes, glm::mat4(1.0f));
  ToAffineRows(identity.data(), identity.size(), stagedRows_.data());
  glGenBuffers(1, &paletteBuffer_);
  glBindBuffer(GL_TEXTURE_BUFFER, paletteBuffer_);
  glBufferData(GL_TEXTURE_BUFFER, sizeof(glm::vec4) * stagedRows_.size(), stagedRows_.data(),
               GL_STREAM_DRAW);
  glGenTextures(1, &paletteTexture_);
  glBindTexture(GL_TEXTURE_BUFFER, paletteTexture_);
  glTexBuffer(GL_TEXTURE_BUFFER, GL_RGBA32F, paletteBuffer_);
  glBindBuffer(GL_TEXTURE_BUFFER, 0);
  program_.Use();
  glUniform1i(paletteSampler_, kPaletteTextureUnit);
  glUniform3fv(program_.Location("heatPalette"), kHeatmapStops, &kHeatmapPalette[0].x);
}

AnimatedModelEffect::~AnimatedModelEffect() {
  if (paletteTexture_) glDeleteTextures(1, &paletteTexture_);
  if (paletteBuffer_) glDeleteBuffers(1, &paletteBuffer_);
}

void AnimatedModelEffect::SetWorld(const glm::mat4& world) {
  worldMatrix_ = world;
  worldDirty_ = true;
}

void AnimatedModelEffect::SetView(const glm::mat4& view) {
  viewMatrix_ = view;
  viewDirty_ = true;
}

void AnimatedModelEffect::SetProjection(const glm::mat4& projection) {
  projectionMatrix_ = projection;
  projectionDirty_ = true;
}

void AnimatedModelEffect::SetDebugBone(int bone) {
  if (bone != debugBoneValue_) debugDirty_ = true;
  debugBoneValue_ = bone;
}

void AnimatedModelEffect::SetLights(const SceneLights& lights, const glm::vec3& eyePosition) {
  const auto same = [](const PointLight& a, const PointLight& b) {
    return a.position == b.position && a.color == b.color;
  };
  if (lights.ambient == lights_.ambient && same(lights.lights[0], lights_.lights[0]) &&
      same(lights.lights[1], lights_.lights[1]) && eyePosition == eyePosition_) {
    return;
  }
  lights_ = lights;
  eyePosition_ = eyePosition;
  lightsDirty_ = true;
}

glm::vec4* AnimatedModelEffect::ReserveStaged(size_t count) {
  if (count > static_cast<size_t>(kMaxPaletteBones)) {
    throw std::length_error("bone palette of " + std::to_string(count) + " matrices exceeds the " +
                            std::to_string(kMaxPaletteBones) + "-bone limit");
  }
  if (stagedBones_ + count > size_t(kMaxPaletteBones) * kMaxStagedPalettes) {
    throw std::length_error("more bone palettes staged in one frame than the " +
                            std::to_string(kMaxStagedPalettes) + " the effect holds");
  }
  glm::vec4* rows = stagedRows_.data() + stagedBones_ * kAffineRowsPerMatrix;
  stagedBones_ += count;
  return rows;
}

int AnimatedModelEffect::StagePalette(const glm::mat4* palette, size_t count) {
  const int first = static_cast<int>(stagedBones_);
  ToAffineRows(palette, count, ReserveStaged(count));
  return first;
}

int AnimatedModelEffect::StagePalette(const glm::vec4* rows, size_t count) {
  const int first = static_cast<int>(stagedBones_);
  std::copy(rows, rows + count * kAffineRowsPerMatrix, ReserveStaged(count));
  return first;
}

void AnimatedModelEffect::UploadPalettes() {
  if (stagedBones_ == 0) return;
  // A fresh store of just the staged size: draws still reading the old one keep it.
  glBindBuffer(GL_TEXTURE_BUFFER, paletteBuffer_);
  glBufferData(GL_TEXTURE_BUFFER, sizeof(glm::vec4) * kAffineRowsPerMatrix * stagedBones_,
               stagedRows_.data(), GL_STREAM_DRAW);
  glBindBuffer(GL_TEXTURE_BUFFER, 0);
  ++paletteUploads_;
}

void AnimatedModelEffect::UsePalette(int firstBone) {
  if (firstBone != paletteBaseValue_) paletteBaseDirty_ = true;
  paletteBaseValue_ = firstBone;
}

void AnimatedModelEffect::SetBonePalette(const glm::mat4* palette, size_t count) {
  BeginPalettes();
  UsePalette(StagePalette(palette, count));
  UploadPalettes();
}

void AnimatedModelEffect::SetBonePaletteRows(const glm::vec4* rows, size_t count) {
  BeginPalettes();
  UsePalette(StagePalette(rows, count));
  UploadPalettes();
}

void AnimatedModelEffect::Apply() {
  program_.Use();
  glActiveTexture(GL_TEXTURE0 + kPaletteTextureUnit);
  glBindTexture(GL_TEXTURE_BUFFER, paletteTexture_);
  glActiveTexture(GL_TEXTURE0);
  if (worldDirty_) glUniformMatrix4fv(world_, 1, GL_FALSE, glm::value_ptr(worldMatrix_));
  if (viewDirty_) {
    const glm::mat4 viewInverse = glm::inverse(viewMatrix_);
    glUniformMatrix4fv(viewInverse_, 1, GL_FALSE, glm::value_ptr(viewInverse));
  }
  if (worldDirty_ || viewDirty_ || projectionDirty_) {
    const glm::mat4 worldViewProjection = projectionMatrix_ * viewMatrix_ * worldMatrix_;
    glUniformMatrix4fv(worldViewProjection_, 1, GL_FALSE, glm::value_ptr(worldViewProjection));
  }
  if (lightsDirty_) lighting_.SetLights(lights_, eyePosition_);
  if (debugDirty_) glUniform1i(debugBone_, debugBoneValue_);
  if (paletteBaseDirty_) glUniform1i(paletteBase_, paletteBaseValue_);
  worldDirty_ = viewDirty_ = projectionDirty_ = lightsDirty_ = debugDirty_ = paletteBaseDirty_ =
      false;
}

}  // namespace engine
