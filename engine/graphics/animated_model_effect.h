#pragma once
// AnimatedModelEffect: the chapter's skinning effect. It draws meshes whose vertices blend four
// bones of a palette, lit by ambient light and two omni lights through a LightMaterial, with an
// optional diffuse texture.
//
// Uniform locations are cached once. Matrices are set individually and marked dirty; Apply()
// derives matWV, matWVP and matVI and uploads only what changed since the last Apply(). The bone
// palette goes into a texture buffer as affine rows (affine_rows.h: three RGBA32F texels per bone,
// converted into a staging array allocated once) with one upload per draw of a model, however many
// parts the model has. Its capacity is kMaxPaletteBones (palette_limit.h), the same number the GLSL
// is compiled with.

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
  // Uploads `count` palette matrices (count <= kMaxPaletteBones; more is a programming error and
  // throws). They must be affine: the last row is not uploaded. Call once per model draw.
  void SetBonePalette(const glm::mat4* palette, size_t count);
  // The same from a palette already in affine rows (kAffineRowsPerMatrix per matrix, as
  // AnimatedModel::AffinePalette() holds it), uploaded as it is.
  void SetBonePaletteRows(const glm::vec4* rows, size_t count);
  // -1 turns the weight heatmap off; otherwise pixels show how much `bone` moves them.
  void SetDebugBone(int bone);

  // Makes the program current, binds the palette and uploads dirty matrices.
  void Apply();
  const LightingUniforms& Lighting() const { return lighting_; }
  const ShaderProgram& Program() const { return program_; }
  size_t UploadCount() const { return paletteUploads_; }  // palettes uploaded so far, for tests

 private:
  ShaderProgram program_;
  LightingUniforms lighting_;
  int world_, view_, viewInverse_, worldView_, worldViewProjection_;
  int paletteSampler_, paletteBase_, debugBone_;
  unsigned paletteBuffer_ = 0;
  unsigned paletteTexture_ = 0;
  std::vector<glm::vec4> paletteRows_;  // kMaxPaletteBones matrices of affine rows, reused
  glm::mat4 worldMatrix_{1.0f}, viewMatrix_{1.0f}, projectionMatrix_{1.0f};
  bool worldDirty_ = true, viewDirty_ = true, projectionDirty_ = true;
  int debugBoneValue_ = -1;
  bool debugDirty_ = true;
  size_t paletteUploads_ = 0;
};

}  // namespace engine
