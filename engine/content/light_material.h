#pragma once
// LightMaterial: the chapter's answer of a surface to light, a diffuse colour, a specular colour
// and a specular power. Compiled models store one per material (MaterialData adds the texture); the
// effects take it as it is (LightingUniforms::SetMaterial).

#include <glm/glm.hpp>

namespace engine {

struct LightMaterial {
  glm::vec4 diffuseColor{1.0f};
  glm::vec3 specularColor{0.25f};
  float specularPower = 32.0f;
};

}  // namespace engine
