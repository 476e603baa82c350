#pragma once
// Camera: a view and perspective projection, and the eye position the lighting needs.

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace engine {

struct Camera {
  glm::vec3 position{0.0f, 2.0f, 5.0f};
  glm::vec3 target{0.0f, 1.0f, 0.0f};
  glm::vec3 up{0.0f, 1.0f, 0.0f};
  float fovY = glm::radians(45.0f);
  float nearPlane = 0.1f;
  float farPlane = 200.0f;
  float aspect = 16.0f / 9.0f;

  glm::mat4 View() const { return glm::lookAt(position, target, up); }
  glm::mat4 Projection() const { return glm::perspective(fovY, aspect, nearPlane, farPlane); }
};

}  // namespace engine
