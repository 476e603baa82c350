#pragma once
// AnimatedModelEffect: the chapter's skinning effect. It draws meshes whose vertices blend four
// bones of a palette, lit by ambient light and two omni lights through a LightMaterial, with an
// optional diffuse texture.
//
// Uniform locations are cached once. Matrices, lights and the palette's base are set individually
// and marked dirty (lights only when they differ from what the program holds); Apply() derives
// matWVP and matVI and uploads only what changed since the last Apply().
// Palettes go into one texture buffer as affine rows (affine_rows.h: three RGBA32F texels per
// bone). A frame stages the palettes of every character it draws one after another in a staging
// array allocated once (up to kMaxStagedPalettes of at most kMaxPaletteBones each, the number the
// GLSL is compiled with) and uploads them together, orphaning the buffer so no draw of the last
// frame is still reading it; every pass then only selects a palette's first bone (paletteBase).

#include <cstddef>
#include <vector>

#include <glm/glm.hpp>

#include "engine/graphics/lighting_uniforms.h"
#include "engine/graphics/shader_program.h"

namespace engine {

class AnimatedModelEffect {
 public:
  AnimatedModelEffect();
  ~AnimatedModelEffect();
  AnimatedModelEffect(const AnimatedModelEffect&) = delete;
  AnimatedModelEffect& operator=(const AnimatedModelEffect&) = delete;

  void SetWorld(const glm::mat4& world);
  void SetView(const glm::mat4& view);
  void SetProjection(const glm::mat4& projection);
  // Lights and the eye; uploaded by Apply() only when they differ from the last ones uploaded.
  void SetLights(const SceneLights& lights, const glm::vec3& eyePosition);

  // Once per frame: BeginPalettes(), StagePalette() for each character the frame draws (each
  // returns that palette's first bone, for UsePalette()), then UploadPalettes(). Palettes are
  // `count` affine matrices (count <= kMaxPaletteBones, at most kMaxStagedPalettes of them; more
  // is a programming error and throws), as matrices or already as rows (kAffineRowsPerMatrix per
  // matrix, as AnimatedModel::AffinePalette() holds them).
  static constexpr int kMaxStagedPalettes = 4;
  void BeginPalettes() { stagedBones_ = 0; }
  int StagePalette(const glm::mat4* palette, size_t count);
  int StagePalette(const glm::vec4* rows, size_t count);
  void UploadPalettes();
  // The palette the next draws use, by its first bone.
  void UsePalette(int firstBone);
  // One palette for the next draws: BeginPalettes(), StagePalette(), UploadPalettes() and
  // UsePalette() in one call, for a single model drawn once.
  void SetBonePalette(const glm::mat4* palette, size_t count);
  void SetBonePaletteRows(const glm::vec4* rows, size_t count);
  // -1 turns the weight heatmap off; otherwise pixels show how much `bone` moves them.
  void SetDebugBone(int bone);

  // Makes the program current, binds the palette and uploads dirty matrices and lights.
  void Apply();
  const LightingUniforms& Lighting() const { return lighting_; }
  const ShaderProgram& Program() const { return program_; }
  size_t UploadCount() const { return paletteUploads_; }  // palettes uploaded so far, for tests

 private:
  ShaderProgram program_;
  LightingUniforms lighting_;
  // Where the next palette goes; throws when it does not fit.
  glm::vec4* ReserveStaged(size_t count);

  int world_, viewInverse_, worldViewProjection_;
  int paletteSampler_, paletteBase_, debugBone_;
  unsigned paletteBuffer_ = 0;
  unsigned paletteTexture_ = 0;
  // kMaxStagedPalettes * kMaxPaletteBones matrices of affine rows, allocated once.
  std::vector<glm::vec4> stagedRows_;
  size_t stagedBones_ = 0;
  glm::mat4 worldMatrix_{1.0f}, viewMatrix_{1.0f}, projectionMatrix_{1.0f};
  bool worldDirty_ = true, viewDirty_ = true, projectionDirty_ = true;
  SceneLights lights_;
  glm::vec3 eyePosition_{0.0f};
  bool lightsDirty_ = true;
  int debugBoneValue_ = -1, paletteBaseValue_ = 0;
  bool debugDirty_ = true, paletteBaseDirty_ = true;
  size_t paletteUploads_ = 0;
};

}  // namespace engine
