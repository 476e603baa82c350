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

void CharacterController::Teleport(const glm::vec3& position, float heading) {
  position_ = position;
  heading_ = heading;
  velocity_ = glm::vec3(0.0f);
}

float CharacterController::Speed() const {
  return glm::length(glm::vec2(velocity_.x, velocity_.z));
}

glm::vec3 CharacterController::Forward() const {
  return glm::vec3(std::sin(heading_), 0.0f, std::cos(heading_));
}

void CharacterController::Update(const MoveIntent& intent, const MovementTuning& tuning, float dt) {
  glm::vec2 move = intent.move;
  const float amount = glm::length(move);
  if (amount > 1.0f) move /= amount;  // diagonals are no faster than straight lines

  const glm::vec3 forward(std::sin(intent.cameraYaw), 0.0f, std::cos(intent.cameraYaw));
  const glm::vec3 right(-forward.z, 0.0f, forward.x);
  const float topSpeed = intent.run ? tuning.runSpeed : tuning.walkSpeed;
  const glm::vec3 target = (right * move.x + forward * move.y) * topSpeed;

  const glm::vec3 gap = target - velocity_;
  const float gapLength = glm::length(gap);
  const float rate = glm::length(target) > Speed() ? tuning.acceleration : tuning.deceleration;
  const float step = rate * dt;
  velocity_ = gapLength <= step ? target : velocity_ + gap * (step / gapLength);
  if (world_) {
    position_ = world_->Move(position_, velocity_ * dt, capsule_, &velocity_);
    maxPenetration_ = std::max(maxPenetration_, world_->Penetration(position_, capsule_));
  } else {
    position_ += velocity_ * dt;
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
