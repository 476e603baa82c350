#include "engine/animation/look_at.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace engine {

glm::mat4 LookAtTransform(const glm::mat4& boneAbsolute, const glm::vec3& target,
                          const glm::vec3& forward, const glm::vec3& up,
                          const LookAtLimits& limits) {
  const glm::vec3 f = glm::normalize(forward);
  const glm::vec3 u = glm::normalize(up - f * glm::dot(up, f));
  const glm::vec3 side = glm::cross(u, f);  // yaw turns forward toward this axis

  // A collapsed bone (zero scale) has no direction to turn.
  if (!(std::fabs(glm::determinant(boneAbsolute)) > 1e-12f)) return glm::mat4(1.0f);
  const glm::vec3 local = glm::vec3(glm::inverse(boneAbsolute) * glm::vec4(target, 1.0f));
  const float along = glm::dot(local, f);
  const float across = glm::dot(local, side);
  const float height = glm::dot(local, u);
  if (along * along + across * across + height * height < 1e-12f) return glm::mat4(1.0f);

  const float yaw = std::clamp(std::atan2(across, along), -limits.maxYaw, limits.maxYaw);
  const float pitch = std::clamp(std::atan2(height, std::sqrt(along * along + across * across)),
                                 -limits.maxPitch, limits.maxPitch);
  // Pitch first (toward up, about the side axis), then yaw about up.
  return glm::rotate(glm::mat4(1.0f), yaw, u) * glm::rotate(glm::mat4(1.0f), -pitch, side);
}

void AimBone(AnimatedModel& model, int bone, const glm::vec3& target, const glm::vec3& forward,
             const glm::vec3& up, const LookAtLimits& limits) {
  if (bone < 0 || static_cast<size_t>(bone) >= model.BoneCount()) return;
  // absolute = parentAbsolute * sampled * custom, so removing the current custom transform gives
  // the pose the aim is measured from (no feedback from frame to frame).
  const glm::mat4 custom = model.CustomBoneTransform(bone);
  const glm::mat4 withoutCustom = std::fabs(glm::determinant(custom)) > 1e-12f
                                      ? model.BoneAbsolute(bone) * glm::inverse(custom)
                                      : model.BoneAbsolute(bone);
  model.SetBoneTransform(bone, LookAtTransform(withoutCustom, target, forward, up, limits));
}

}  // namespace engine
