#pragma once
// Two-bone IK: the analytic solution for a chain of three joints (hip, knee, ankle; shoulder,
// elbow, wrist) that should put its end on a target.
//
// Everything is in one space (the model's), as joint positions. The law of cosines gives the
// angle at the root for the two bone lengths and the root-to-target distance; the middle joint
// stays in the plane through the root, the target and where the middle joint is now (the current
// knee is the pole), so a knee bent forward stays bent forward. The result is two rotations about
// the joints: `upper` turns the whole chain about the root, then `lower` turns the lower bone
// about the middle joint where `upper` left it. A target out of reach straightens the chain
// toward it; a target closer than the bones allow folds it as far as it goes; zero-length bones
// and a non-finite target give the identity rotations, never NaN. Plain math, no allocation.

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace engine {

struct TwoBoneIkResult {
  glm::quat upper{1.0f, 0.0f, 0.0f, 0.0f};  // about the root joint, applied first
  glm::quat lower{1.0f, 0.0f, 0.0f, 0.0f};  // about the middle joint, after `upper`
  glm::vec3 middle{0.0f};                   // where the middle joint ends
  glm::vec3 end{0.0f};                      // where the end joint ends
  bool reached = false;                     // the end is on the target
};

// `poleHint` picks the bending side only when the chain is straight and in line with the target
// (the current knee gives no plane): the middle joint then moves toward it.
TwoBoneIkResult SolveTwoBoneIk(const glm::vec3& root, const glm::vec3& middle, const glm::vec3& end,
                               const glm::vec3& target, const glm::vec3& poleHint);

// The shortest rotation taking direction `from` to direction `to` (identity when either is
// zero-length; a half turn about a perpendicular when they are opposite).
glm::quat RotationBetween(const glm::vec3& from, const glm::vec3& to);

}  // namespace engine
