#pragma once
// LightingUniforms: the uniform locations of shaders/lighting.glsl in one program, and the code
// that fills them. Both the static and the animated-model effect embed one, so the lighting inputs
// are set the same way everywhere. Locations are looked up once, at construction.

#include "engine/content/light_material.h"
#include "engine/graphics/scene_lights.h"

namespace engine {

class ShaderProgram;
class Texture2D;

class LightingUniforms {
 public:
  explicit LightingUniforms(const ShaderProgram& program);

  // The program must be in use.
  void SetLights(const SceneLights& lights, const glm::vec3& eyePosition) const;
  void SetMaterial(const LightMaterial& material) const;
  // nullptr draws untextured; the texture is bound to unit 0.
  void SetTexture(const Texture2D* texture, const glm::vec2& uvTile) const;

 private:
  int ambient_, light1Position_, light1Color_, light2Position_, light2Color_, eye_;
  int diffuse_, specular_, specularPower_, sampler_, textureEnabled_, uvTile_;
};

}  // namespace engine
