#include "game/character_controller.h"

#include <algorithm>
#include <cmath>

namespace walker {

float AngleDifference(float from, float to) {
  constexpr float kPi = 3.14159265358979f;
  float d = std::fmod(to - from, 2.0f * kPi);
  if (d > kPi) d -= 2.0f * kPi;
  if (d <= -kPi) d += 2.0f * kPi;
  return d;
}

const char* JumpPhaseName(JumpPhase phase) {
  switch (phase) {
    case JumpPhase::kNone:
      return "none";
    case JumpPhase::kTakeOff:
      return "take-off";
    case JumpPhase::kAirborne:
      return "airborne";
    case JumpPhase::kLanding:
      return "landing";
  }
  return "?";
}

void CharacterController::Teleport(const glm::vec3& position, float heading) {
  position_ = position;
  heading_ = heading;
  velocity_ = glm::vec3(0.0f);
  grounded_ = true;
  phase_ = JumpPhase::kNone;
  phaseTime_ = 0.0f;
}

float CharacterController::PhaseLength(const MovementTuning& tuning) const {
  switch (phase_) {
    case JumpPhase::kTakeOff:
      return tuning.takeOffTime;
    case JumpPhase::kAirborne:
      return 2.0f * tuning.jumpSpeed / tuning.gravity;
    case JumpPhase::kLanding:
      return tuning.landingTime;
    case JumpPhase::kNone:
      break;
  }
  return 0.0f;
}

float CharacterController::Speed() const {
  return glm::length(glm::vec2(velocity_.x, velocity_.z));
}

glm::vec3 CharacterController::Forward() const {
  return glm::vec3(std::sin(heading_), 0.0f, std::cos(heading_));
}

// One step in a fixed order: steer, the jump's take-off, gravity, the move through the world, the
// phase the move leaves, then the turn. Each stage reads what the one before it left, so it is kept
// as one function rather than split where the order would no longer show.
void CharacterController::Update(const MoveIntent& intent, const MovementTuning& tuning, float dt) {
  glm::vec2 move = intent.move;
  const float amount = glm::length(move);
  if (amount > 1.0f) move /= amount;  // diagonals are no faster than straight lines

  const glm::vec3 forward(std::sin(intent.cameraYaw), 0.0f, std::cos(intent.cameraYaw));
  const glm::vec3 right(-forward.z, 0.0f, forward.x);
  const float topSpeed = intent.run ? tuning.runSpeed : tuning.walkSpeed;
  const glm::vec3 target = (right * move.x + forward * move.y) * topSpeed;

  // Steer the horizontal velocity; in the air only a little.
  const glm::vec3 flat(velocity_.x, 0.0f, velocity_.z);
  const glm::vec3 gap = target - flat;
  const float gapLength = glm::length(gap);
  const float rate = (glm::length(target) > Speed() ? tuning.acceleration : tuning.deceleration) *
                     (grounded_ ? 1.0f : tuning.airControl);
  const float step = rate * dt;
  const glm::vec3 steered = gapLength <= step ? target : flat + gap * (step / gapLength);
  velocity_ = glm::vec3(steered.x, velocity_.y, steered.z);

  // The jump's phases: a press on the ground starts the take-off, which ends in the launch.
  phaseTime_ += dt;
  if (intent.jump && grounded_ && (phase_ == JumpPhase::kNone || phase_ == JumpPhase::kLanding)) {
    phase_ = JumpPhase::kTakeOff;
    phaseTime_ = 0.0f;
  }
  if (phase_ == JumpPhase::kTakeOff && phaseTime_ >= tuning.takeOffTime) {
    velocity_.y = tuning.jumpSpeed;
    grounded_ = false;
    phase_ = JumpPhase::kAirborne;
    phaseTime_ = 0.0f;
  }
  if (!grounded_) velocity_.y -= tuning.gravity * dt;

  const bool wasGrounded = grounded_;
  if (world_) {
    grounded_ = grounded_ && velocity_.y <= 0.0f;
    position_ = world_->Move(position_, velocity_ * dt, capsule_, &velocity_, &grounded_);
    maxPenetration_ = std::max(maxPenetration_, world_->Penetration(position_, capsule_));
  } else {
    position_ += velocity_ * dt;
    if (position_.y <= 0.0f) {
      position_.y = 0.0f;
      velocity_.y = 0.0f;
      grounded_ = true;
    }
  }
  if (grounded_) velocity_.y = 0.0f;
  if (!grounded_ && phase_ != JumpPhase::kAirborne) {
    // Off an edge: falling is the jump's airborne phase without its take-off.
    phase_ = JumpPhase::kAirborne;
    phaseTime_ = 0.0f;
  } else if (grounded_ && !wasGrounded) {
    phase_ = JumpPhase::kLanding;
    phaseTime_ = 0.0f;
  } else if (phase_ == JumpPhase::kLanding && phaseTime_ >= tuning.landingTime) {
    phase_ = JumpPhase::kNone;
  }

  // Turn toward the way the character is going (or about to go, while it speeds up).
  const glm::vec3 facing = glm::length(target) > 1e-3f ? target : velocity_;
  if (glm::length(facing) > 1e-3f) {
    const float wanted = std::atan2(facing.x, facing.z);
    const float blend = 1.0f - std::exp(-tuning.turnRate * dt);
    heading_ += AngleDifference(heading_, wanted) * blend;
    heading_ = std::remainder(heading_, 2.0f * 3.14159265358979f);
  }
}

}  // namespace walker
