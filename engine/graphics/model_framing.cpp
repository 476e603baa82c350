#include "engine/graphics/model_framing.h"

#include <algorithm>
#include <cmath>

namespace engine {

Bounds BoundsOf(const glm::vec3* points, size_t count) {
  Bounds bounds;
  if (count == 0) {
    bounds.min = glm::vec3(-0.5f);
    bounds.max = glm::vec3(0.5f);
    return bounds;
  }
  bounds.min = bounds.max = points[0];
  for (size_t i = 1; i < count; ++i) {
    bounds.min = glm::min(bounds.min, points[i]);
    bounds.max = glm::max(bounds.max, points[i]);
  }
  return bounds;
}

void FrameBounds(const Bounds& bounds, const glm::vec3& direction, Camera* camera) {
  const float radius = std::max(bounds.Radius(), 1e-4f);
  const float verticalHalf = 0.5f * camera->fovY;
  const float horizontalHalf = std::atan(std::tan(verticalHalf) * camera->aspect);
  const float fitHalfAngle = std::min(verticalHalf, horizontalHalf);
  const float distance = 1.1f * radius / std::sin(fitHalfAngle);
  const glm::vec3 forward = glm::normalize(direction);
  camera->target = bounds.Center();
  camera->position = camera->target - forward * distance;
  camera->up = std::abs(forward.y) > 0.99f ? glm::vec3(0, 0, -1) : glm::vec3(0, 1, 0);
  camera->nearPlane = std::max(distance - 2.0f * radius, distance * 0.01f);
  camera->farPlane = distance + 2.0f * radius;
}

}  // namespace engine
