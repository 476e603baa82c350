#pragma once
// Frustum: the six planes of a camera's view volume, for culling whole objects before they are
// drawn. Each plane is (normal, distance) with the normal pointing into the volume, so a point p is
// inside when dot(normal, p) + distance >= 0 for all six. The planes come straight from a
// view-projection matrix (rows combined as clip space's -w <= x, y, z <= w), so any camera, the
// player's or the shadow map's light, gives its own frustum.
//
// The box test is conservative: it never rejects a box that reaches into the volume, and may keep
// one that only passes near a corner of it.

#include <glm/glm.hpp>

#include "engine/content/bounding_box.h"

namespace engine {

class Frustum {
 public:
  explicit Frustum(const glm::mat4& viewProjection);

  // False only when the box lies wholly outside one of the planes.
  bool Intersects(const Box& box) const;

 private:
  glm::vec4 planes_[6];
};

}  // namespace engine
