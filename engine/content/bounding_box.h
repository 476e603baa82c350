#pragma once
// Box: an axis-aligned bounding box, its min and max corners. Model data, clip bounds, framing
// (as Bounds) and the frustum test all speak of boxes in these terms; TransformBox() gives the box
// around a transformed one.

#include <glm/glm.hpp>

namespace engine {

struct Box {
  glm::vec3 min{0.0f};
  glm::vec3 max{0.0f};
  glm::vec3 Center() const { return 0.5f * (min + max); }
  float Radius() const { return 0.5f * glm::length(max - min); }
};

// The smallest box holding both.
inline Box Union(const Box& a, const Box& b) {
  return {glm::min(a.min, b.min), glm::max(a.max, b.max)};
}

// The axis-aligned box around `box` after the affine transform `matrix`: the centre moves with the
// matrix and the half extents grow by the absolute values of its 3x3 part.
inline Box TransformBox(const glm::mat4& matrix, const Box& box) {
  const glm::vec3 center = 0.5f * (box.min + box.max);
  const glm::vec3 half = 0.5f * (box.max - box.min);
  const glm::vec3 movedCenter(matrix * glm::vec4(center, 1.0f));
  const glm::vec3 movedHalf = glm::abs(glm::vec3(matrix[0])) * half.x +
                              glm::abs(glm::vec3(matrix[1])) * half.y +
                              glm::abs(glm::vec3(matrix[2])) * half.z;
  return {movedCenter - movedHalf, movedCenter + movedHalf};
}

}  // namespace engine
