#include "engine/graphics/frustum.h"

namespace engine {

Frustum::Frustum(const glm::mat4& viewProjection) {
  const glm::mat4 m = glm::transpose(viewProjection);  // m[i] is row i of viewProjection
  planes_[0] = m[3] + m[0];                            // left
  planes_[1] = m[3] - m[0];                            // right
  planes_[2] = m[3] + m[1];                            // bottom
  planes_[3] = m[3] - m[1];                            // top
  planes_[4] = m[3] + m[2];                            // near
  planes_[5] = m[3] - m[2];                            // far
  for (glm::vec4& plane : planes_) {
    const float length = glm::length(glm::vec3(plane));
    if (length > 0.0f) plane /= length;
  }
}

bool Frustum::Intersects(const Box& box) const {
  for (const glm::vec4& plane : planes_) {
    // The box corner furthest along the plane's normal; if even it is outside, all of it is.
    const glm::vec3 corner(plane.x >= 0.0f ? box.max.x : box.min.x,
                           plane.y >= 0.0f ? box.max.y : box.min.y,
                           plane.z >= 0.0f ? box.max.z : box.min.z);
    if (glm::dot(glm::vec3(plane), corner) + plane.w < 0.0f) return false;
  }
  return true;
}

}  // namespace engine
