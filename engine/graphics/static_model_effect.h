#pragma once
// StaticModelEffect: draws unskinned meshes (ground, props, attachments) with the same lighting
// as the animated-model effect: ambient plus two omni lights, Phong with halfway vectors per pixel.
//
// The camera and lights are set once per frame; the world matrix and material once per draw.
// Uniform locations are cached when the effect is made.

#include <glm/glm.hpp>

#include "engine/graphics/camera.h"
#include "engine/graphics/lighting_uniforms.h"
#include "engine/graphics/shader_program.h"

namespace engine {

class StaticModelEffect {
 public:
  // `depthOnly` links depth_only.frag instead, for shadow-map passes: the same depth, no shading
  // (lights and materials set on it are ignored).
  explicit StaticModelEffect(bool depthOnly = false);

  // Makes the program current and sets the per-frame inputs.
  void Begin(const Camera& camera, const SceneLights& lights);
  void SetWorld(const glm::mat4& world);
  const LightingUniforms& Lighting() const { return lighting_; }
  const ShaderProgram& Program() const { return program_; }

 private:
  ShaderProgram program_;
  LightingUniforms lighting_;
  int world_, worldViewProjection_;
  glm::mat4 viewProjection_{1.0f};
};

}  // namespace engine
