#pragma once
// CharacterController: where the player's character is and how it moves on the ground plane.
//
// Input is a move vector relative to the camera (x right, y forward, length up to 1), a run flag
// and a jump press. The target velocity is that vector turned into the world by the camera's yaw,
// scaled to the walk or run speed; the velocity approaches it at a bounded acceleration, so starts
// and stops take a moment but the character never overshoots. The heading turns smoothly toward the
// direction of travel. Heading is in radians about +Y; 0 faces +Z and positive turns toward +X,
// so the facing direction is (sin h, 0, cos h). With a CollisionWorld the move slides along the
// world's colliders instead of passing through them, climbs steps, falls under gravity off edges
// and lands; the deepest penetration after any step is kept for checks. A jump is ballistic: a
// short take-off on the ground, then the launch speed upward on top of the horizontal velocity the
// hero had (steering has only a little grip in the air, so a running jump keeps its momentum), and
// a landing phase once grounded again. The phase and its expected length drive the jump clip.
// Plain data, no allocation.

#include <glm/glm.hpp>

#include "game/collision_world.h"

namespace walker {

struct MoveIntent {
  glm::vec2 move{0.0f};  // camera-relative; x right, y forward
  bool run = false;
  float cameraYaw = 0.0f;  // radians; the camera looks along (sin yaw, 0, cos yaw)
  bool jump = false;       // pressed this step
};

enum class JumpPhase { kNone, kTakeOff, kAirborne, kLanding };

const char* JumpPhaseName(JumpPhase phase);

struct MovementTuning {
  float walkSpeed = 1.4f;      // m/s, matched to the walk clip's stride
  float runSpeed = 3.5f;       // m/s, matched to the run clip's stride
  float acceleration = 14.0f;  // m/s^2
  float deceleration = 10.0f;  // m/s^2
  float turnRate = 10.0f;      // 1/s; the heading closes this fraction of its gap per second
  float gravity = 18.0f;       // m/s^2; more than Earth's, for a snappy arc
  float jumpSpeed = 5.8f;      // m/s upward at launch: 0.93 m high, 0.64 s in the air
  float takeOffTime = 0.1f;    // s on the ground between the press and the launch
  float landingTime = 0.2f;    // s of landing after touching down
  float airControl = 0.25f;    // the part of the ground acceleration that steers in the air
};

class CharacterController {
 public:
  void Update(const MoveIntent& intent, const MovementTuning& tuning, float dt);
  void Teleport(const glm::vec3& position, float heading);
  // Moves collide with `world` (null: nothing collides); the world must outlive the controller.
  void SetCollision(const CollisionWorld* world, const Capsule& capsule) {
    world_ = world;
    capsule_ = capsule;
  }
  const Capsule& CollisionCapsule() const { return capsule_; }
  // The deepest the capsule has been inside a collider after a step, in metres.
  float MaxPenetration() const { return maxPenetration_; }

  bool Grounded() const { return grounded_; }
  JumpPhase Phase() const { return phase_; }
  // How long the current phase is expected to last in all (the flight: a jump's full arc).
  float PhaseLength(const MovementTuning& tuning) const;

  const glm::vec3& Position() const { return position_; }
  const glm::vec3& Velocity() const { return velocity_; }
  float Speed() const;
  float Heading() const { return heading_; }
  glm::vec3 Forward() const;

 private:
  glm::vec3 position_{0.0f};
  glm::vec3 velocity_{0.0f};
  float heading_ = 0.0f;
  bool grounded_ = true;
  JumpPhase phase_ = JumpPhase::kNone;
  float phaseTime_ = 0.0f;
  const CollisionWorld* world_ = nullptr;
  Capsule capsule_;
  float maxPenetration_ = 0.0f;
};

// The angle `from` must turn by to reach `to`, in (-pi, pi].
float AngleDifference(float from, float to);

}  // namespace walker
