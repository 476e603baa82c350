#pragma once
// Look-at: turns one bone (a head) toward a target through its custom transform, within limits.
//
// The bone's frame is given by a forward and an up axis in the bone's own space (for glTF heads
// often +Z forward, +Y up). The direction to the target, seen from the bone, is split into a yaw
// about `up` and a pitch toward `up`; each is clamped to its limit and the custom transform becomes
// yaw * pitch. Because the custom transform applies in the bone's own frame
// (bones[i] = sampled[i] * custom[i]), the bone turns about its own pivot and its children follow.
// The target is in the space of AnimatedModel::BonesAbsolute (the parent matrix's space).

#include <glm/glm.hpp>

#include "engine/animation/animated_model.h"

namespace engine {

struct LookAtLimits {
  float maxYaw = 1.2f;    // radians either side
  float maxPitch = 0.6f;  // radians up or down
};

// The custom transform that aims `forward` toward `target`, given the bone's absolute transform
// without any custom transform.
glm::mat4 LookAtTransform(const glm::mat4& boneAbsolute, const glm::vec3& target,
                          const glm::vec3& forward, const glm::vec3& up,
                          const LookAtLimits& limits);

// Aims `bone` of `model` at `target` from its last computed pose and sets its custom transform;
// call after Update (the new transform shows from the next UpdateAnimation).
void AimBone(AnimatedModel& model, int bone, const glm::vec3& target, const glm::vec3& forward,
             const glm::vec3& up, const LookAtLimits& limits);

}  // namespace engine
