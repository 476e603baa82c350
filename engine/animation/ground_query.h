#pragma once
// GroundQuery: what foot placement asks of the world, the surface below a point. The engine has
// no world of its own, so the game implements it (over its collision world); tests implement it
// over hand-made steps.
//
// Below() looks straight down from `point` (world space, +Y up) at most `maxDrop` metres and
// returns the highest surface it meets there: its height and its unit normal. It is called a few
// times per update, so it must not allocate.

#include <glm/glm.hpp>

namespace engine {

struct GroundSample {
  bool hit = false;
  float height = 0.0f;
  glm::vec3 normal{0.0f, 1.0f, 0.0f};
};

class GroundQuery {
 public:
  virtual ~GroundQuery() = default;
  virtual GroundSample Below(const glm::vec3& point, float maxDrop) const = 0;
};

}  // namespace engine
