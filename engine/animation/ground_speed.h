#pragma once
// Ground speed of a locomotion clip, so a game can move a character at the pace its feet show and
// avoid foot sliding.
//
// Two estimates, both run once at load time (they allocate and sample the clip many times):
// - RootMotionSpeed: clips that travel (root motion) move a root bone; the speed is the horizontal
//   distance between the root's first and last translation keys over the clip's duration.
// - FootContactSpeed: clips animated in place keep the root still and slide the planted foot
//   backwards; at each sample the lowest foot is taken as planted, and the speed is the median of
//   its horizontal speed over the clip.
// Both are in model units per second, in the skeleton's model space (the parent matrix is
// identity); `up` names the vertical axis (glTF: +Y). The rig's skeleton was validated when the rig
// was built (an AnimatedModel's Rig(), for one); an unknown clip or foot gives 0.

#include <cstddef>
#include <cstdint>

#include <glm/glm.hpp>

#include "engine/animation/pose_rig.h"

namespace engine {

float RootMotionSpeed(const PoseRig& rig, int clip, int32_t rootBone,
                      const glm::vec3& up = glm::vec3(0, 1, 0));

// feet: bone indices of the feet (toes or ankles); samples: intervals the clip is cut into.
float FootContactSpeed(const PoseRig& rig, int clip, const int32_t* feet, size_t footCount,
                       const glm::vec3& up = glm::vec3(0, 1, 0), int samples = 120);

// The speed a game should move the character at while `clip` plays at speed 1: root motion when
// `rootBone` travels (more than 1% of a foot-based estimate, or at all when there are no feet),
// otherwise the planted-foot estimate. Content that records an explicit ground speed per clip
// should be preferred over both.
float EstimateGroundSpeed(const PoseRig& rig, int clip, int32_t rootBone, const int32_t* feet,
                          size_t footCount, const glm::vec3& up = glm::vec3(0, 1, 0));

}  // namespace engine
