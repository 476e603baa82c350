#include "game/follow_camera.h"

#include <algorithm>
#include <cmath>

namespace walker {

void FollowCamera::Orbit(float yawDelta, float pitchDelta) {
  yaw = std::remainder(yaw + yawDelta, 2.0f * 3.14159265358979f);
  pitch = std::clamp(pitch + pitchDelta, minPitch, maxPitch);
}

void FollowCamera::Zoom(float steps) {
  distance = std::clamp(distance * std::pow(0.88f, steps), minDistance, maxDistance);
}

glm::vec3 FollowCamera::GoalEye(const glm::vec3& goalLookAt) const {
  const glm::vec3 direction(std::sin(yaw) * std::cos(pitch), -std::sin(pitch),
                            std::cos(yaw) * std::cos(pitch));
  return goalLookAt - direction * distance;
}

void FollowCamera::ClampEye() {
  eye_.y = std::max(eye_.y, minEyeHeight);
  if (!world_) return;
  const glm::vec3 offset = eye_ - lookAt_;
  const float length = glm::length(offset);
  if (length < 1e-4f) return;
  const glm::vec3 direction = offset / length;
  const float free = world_->SphereCast(lookAt_, direction, length, eyeRadius);
  if (free < length) eye_ = lookAt_ + direction * free;
}

void FollowCamera::Snap(const glm::vec3& subject) {
  lookAt_ = subject + glm::vec3(0.0f, lookHeight, 0.0f);
  eye_ = GoalEye(lookAt_);
  ClampEye();
}

void FollowCamera::Update(const glm::vec3& subject, float dt) {
  const glm::vec3 goalLookAt = subject + glm::vec3(0.0f, lookHeight, 0.0f);
  const float blend = 1.0f - std::exp(-smoothing * dt);
  lookAt_ += (goalLookAt - lookAt_) * blend;
  // The eye orbits the smoothed look-at point, so orbiting stays a clean arc.
  const glm::vec3 goalEye = GoalEye(lookAt_);
  eye_ += (goalEye - eye_) * std::min(1.0f, blend * 1.5f);
  ClampEye();
}

void FollowCamera::Apply(engine::Camera& camera) const {
  camera.position = eye_;
  camera.target = lookAt_;
}

}  // namespace walker
