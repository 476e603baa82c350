#pragma once
// FootIk: foot placement on uneven ground, a PoseSolver (pose_solver.h) run inside the
// AnimatedModel's update.
//
// Each update, after the pass has put the animated pose in model space, it looks down from above
// each animated ankle (GroundQuery, in world space) and measures how far the ground under that
// foot lies above or below the ground the character stands on. It then, in model space:
//   1. lowers the pelvis by the lower foot's drop (never raises it), so that foot can reach;
//   2. solves each leg's two-bone IK (two_bone_ik.h) so the ankle keeps its animated height above
//      the ground under it (a swinging foot still swings), the knee staying in its plane;
//   3. turns the foot so the sole meets the surface normal, clamped to an angle and only as far as
//      the foot is planted.
// Each change is written as the bone's custom transform, custom * inverse(absolute) * correction *
// absolute, and the bone's subtree is carried down again before the next. BeforePose puts the
// custom transforms back to what they were, so every update starts from the animation alone.
// Everything is scaled by a weight that follows the character's motion at a bounded rate: full
// while standing and walking, fading out toward a fast run, none while airborne (where it fades
// faster, or the legs would reach for the ground left below at take-off).
// Layout: the bone indices of two legs and the pelvis, fixed per-foot state; no allocation after
// Bind().

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "engine/animation/ground_query.h"
#include "engine/animation/leg_finder.h"
#include "engine/animation/pose_solver.h"

namespace engine {

struct FootIkSettings {
  float maxRaise = 0.45f;       // metres a foot may be lifted to the ground under it
  float maxDrop = 0.45f;        // metres the pelvis may lower so a foot reaches down
  float soleClamp = 0.5f;       // radians the sole may turn toward the surface normal
  float plantedHeight = 0.08f;  // metres: a sole this high above its ground turns not at all
  float fullSpeed = 1.6f;       // m/s: full weight at or below
  float zeroSpeed = 3.2f;       // m/s: no weight at or above
  float blendRate = 4.0f;       // weight per second, in and out
  float airborneRate = 16.0f;   // weight per second out once airborne: legs must not reach down
};

// One foot after the last update, in world space.
struct FootState {
  glm::vec3 rayStart{0.0f}, rayEnd{0.0f};  // the ground ray, to where it hit (or its end)
  bool hit = false;
  float ground = 0.0f;  // the ground's height below the foot
  glm::vec3 normal{0.0f, 1.0f, 0.0f};
  glm::vec3 target{0.0f};                        // where the ankle was sent
  glm::vec3 hip{0.0f}, knee{0.0f}, ankle{0.0f};  // the leg as drawn: the knee plane
  glm::vec3 sole{0.0f};                          // the sole's point under the ankle
};

class FootIk : public PoseSolver {
 public:
  // The legs to drive; `floorHeight` is the bind pose's floor in model units (where the soles
  // are). Returns false, and drives nothing, when `legs` is not Found().
  bool Bind(const AnimatedModelData& skeleton, const LegSet& legs, float floorHeight);
  bool Bound() const { return legs_.Found(); }
  const LegSet& Legs() const { return legs_; }

  void SetGround(const GroundQuery* ground) { ground_ = ground; }
  void SetSettings(const FootIkSettings& settings) { settings_ = settings; }
  const FootIkSettings& Settings() const { return settings_; }
  // Disabled, it still measures (soles and ground for the stats and the debug view) but leaves
  // the pose as animated.
  void SetEnabled(bool enabled) { enabled_ = enabled; }
  bool Enabled() const { return enabled_; }

  // Per step, before the model's update: the model-to-world matrix it is drawn with (rotation,
  // uniform scale and translation; +Y up in both), and how the character moves, which moves the
  // weight toward its target by at most blendRate * dt (airborneRate * dt in the air). SetWeight()
  // jumps there (a placement).
  void SetWorld(const glm::mat4& modelToWorld) { world_ = modelToWorld; }
  void Advance(float speed, bool grounded, float dt);
  void SetWeight(float weight) { weight_ = weight; }
  float Weight() const { return enabled_ ? weight_ : 0.0f; }
  // The pelvis's offset after the last update (metres, <= 0).
  float PelvisOffset() const { return pelvisOffset_; }
  const FootState& Foot(int leg) const { return feet_[leg]; }

  void BeforePose(AnimatedModel& model) override;
  void AfterPose(AnimatedModel& model) override;

 private:
  // Applies the model-space `correction` to `bone` through its custom transform and refreshes
  // its subtree.
  void Correct(AnimatedModel& model, int bone, int slot, const glm::mat4& correction);

  LegSet legs_;
  float floorHeight_ = 0.0f;
  float ankleHeight_[2] = {0.0f, 0.0f};  // model units above the floor in the bind pose
  const GroundQuery* ground_ = nullptr;
  FootIkSettings settings_;
  bool enabled_ = true;
  glm::mat4 world_{1.0f};
  float weight_ = 1.0f;
  float pelvisOffset_ = 0.0f;
  // The bones written (pelvis, then thigh, shin, foot per leg), their custom transforms before the
  // solver touched them, and whether they hold a solver's transform now.
  int bones_[7] = {-1, -1, -1, -1, -1, -1, -1};
  glm::mat4 saved_[7];
  bool written_[7] = {};
  FootState feet_[2];
};

}  // namespace engine
