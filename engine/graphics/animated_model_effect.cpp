#include "engine/graphics/animated_model_effect.h"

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
      view_(program_.Location("matV")),
      viewInverse_(program_.Location("matVI")),
      worldView_(program_.Location("matWV")),
      worldViewProjection_(program_.Location("matWVP")),
      paletteSampler_(program_.Location("bonePalette")),
      paletteBase_(program_.Location("paletteBase")),
      debugBone_(program_.Location("debugBone")),
      paletteRows_(kAffineRowsPerMatrix * kMaxPaletteBones) {
  // An identity palette until the first upload, so a stray draw shows the bind pose.
  const std::vector<glm::mat4> identity(kMaxPaletteBones, glm::mat4(1.0f));
  ToAffineRows(identity.data(), identity.size(), paletteRows_.data());
  glGenBuffers(1, &paletteBuffer_);
  glBindBuffer(GL_TEXTURE_BUFFER, paletteBuffer_);
  glBufferData(GL_TEXTURE_BUFFER, sizeof(glm::vec4) * paletteRows_.size(), paletteRows_.data(),
               GL_DYNAMIC_DRAW);
  glGenTextures(1, &paletteTexture_);
  glBindTexture(GL_TEXTURE_BUFFER, paletteTexture_);
  glTexBuffer(GL_TEXTURE_BUFFER, GL_RGBA32F, paletteBuffer_);
  glBindBuffer(GL_TEXTURE_BUFFER, 0);
  program_.Use();
  glUniform1i(paletteSampler_, kPaletteTextureUnit);
  glUniform1i(paletteBase_, 0);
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

void AnimatedModelEffect::SetBonePalette(const glm::mat4* palette, size_t count) {
  if (count > static_cast<size_t>(kMaxPaletteBones)) {
    throw std::length_error("bone palette of " + std::to_string(count) + " matrices exceeds the " +
                            std::to_string(kMaxPaletteBones) + "-bone limit");
  }
  ToAffineRows(palette, count, paletteRows_.data());
  SetBonePaletteRows(paletteRows_.data(), count);
}

void AnimatedModelEffect::SetBonePaletteRows(const glm::vec4* rows, size_t count) {
  if (count > static_cast<size_t>(kMaxPaletteBones)) {
    throw std::length_error("bone palette of " + std::to_string(count) + " matrices exceeds the " +
                            std::to_string(kMaxPaletteBones) + "-bone limit");
  }
  glBindBuffer(GL_TEXTURE_BUFFER, paletteBuffer_);
  glBufferSubData(GL_TEXTURE_BUFFER, 0, sizeof(glm::vec4) * kAffineRowsPerMatrix * count, rows);
  glBindBuffer(GL_TEXTURE_BUFFER, 0);
  ++paletteUploads_;
}

void AnimatedModelEffect::Apply() {
  program_.Use();
  glActiveTexture(GL_TEXTURE0 + kPaletteTextureUnit);
  glBindTexture(GL_TEXTURE_BUFFER, paletteTexture_);
  glActiveTexture(GL_TEXTURE0);
  if (worldDirty_) glUniformMatrix4fv(world_, 1, GL_FALSE, glm::value_ptr(worldMatrix_));
  if (viewDirty_) {
    const glm::mat4 viewInverse = glm::inverse(viewMatrix_);
    glUniformMatrix4fv(view_, 1, GL_FALSE, glm::value_ptr(viewMatrix_));
    glUniformMatrix4fv(viewInverse_, 1, GL_FALSE, glm::value_ptr(viewInverse));
  }
  if (worldDirty_ || viewDirty_) {
    const glm::mat4 worldView = viewMatrix_ * worldMatrix_;
    glUniformMatrix4fv(worldView_, 1, GL_FALSE, glm::value_ptr(worldView));
  }
  if (worldDirty_ || viewDirty_ || projectionDirty_) {
    const glm::mat4 worldViewProjection = projectionMatrix_ * viewMatrix_ * worldMatrix_;
    glUniformMatrix4fv(worldViewProjection_, 1, GL_FALSE, glm::value_ptr(worldViewProjection));
  }
  if (debugDirty_) glUniform1i(debugBone_, debugBoneValue_);
  worldDirty_ = viewDirty_ = projectionDirty_ = debugDirty_ = false;
}

}  // namespace engine
