#pragma once
// Keyframe: the chapter's unit of animation, one bone's complete local transform at one time.
//
// A clip's keyframes are sorted by time, so the chapter's playback can scan them forward and snap
// each bone to the latest key it has passed. This project stores the transform as TRS instead of a
// matrix; the interpolating runtime uses AnimationTrack curves instead (see animation_track.h).

#include <cstdint>

#include "engine/content/bone_transform.h"

namespace engine {

struct Keyframe {
  float time = 0.0f;  // seconds from the start of the clip
  uint32_t bone = 0;  // index into AnimatedModelData's bone arrays
  BoneTransform transform;
};

}  // namespace engine
