#pragma once
// PointLight and SceneLights: the chapter's lights. A PointLight is an omni light: a world position
// and a colour, no falloff, as in the chapter. The scene has an ambient colour plus exactly two
// omni lights, which every effect consumes.

#include <glm/glm.hpp>

namespace engine {

struct PointLight {
  glm::vec3 position{0.0f, 10.0f, 0.0f};
  glm::vec3 color{1.0f};
};

struct SceneLights {
  glm::vec3 ambient{0.15f};
  PointLight lights[2];
};

}  // namespace engine
