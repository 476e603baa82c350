#pragma once
// The channel of a bone's TRS that a track animates, as the track's vec4 value: translation and
// scale in xyz (w = 0), rotation as the quaternion x, y, z, w. SetChannel writes a sampled value
// into a pose; ChannelOf reads one back, for code that builds tracks from poses.

#include <glm/glm.hpp>

#include "engine/content/animation_track.h"
#include "engine/content/bone_transform.h"

namespace engine {

inline void SetChannel(BoneTransform& transform, TrackTarget target, const glm::vec4& value) {
  switch (target) {
    case TrackTarget::kTranslation:
      transform.translation = glm::vec3(value);
      break;
    case TrackTarget::kRotation:
      transform.rotation = value;
      break;
    case TrackTarget::kScale:
      transform.scale = glm::vec3(value);
      break;
  }
}

inline glm::vec4 ChannelOf(const BoneTransform& transform, TrackTarget target) {
  switch (target) {
    case TrackTarget::kTranslation:
      return glm::vec4(transform.translation, 0.0f);
    case TrackTarget::kRotation:
      return transform.rotation;
    case TrackTarget::kScale:
      return glm::vec4(transform.scale, 0.0f);
  }
  return glm::vec4(0.0f);
}

}  // namespace engine
