#pragma once
// AnimationData: one clip, named after the chapter's class of the same name.
//
// It holds the clip's name and duration, the chapter's flat keyframe list (every bone's full local
// transform at each of its key times, sorted by time; used by the reference sampler), and the
// authored per-channel tracks with their interpolation (used by the default sampler). Tracks are
// sorted by bone, then by target.

#include <string>
#include <vector>

#include "engine/content/animation_track.h"
#include "engine/content/keyframe.h"

namespace engine {

struct AnimationData {
  std::string name;
  float duration = 0.0f;  // seconds; the last key time of any track
  std::vector<Keyframe> keyframes;
  std::vector<AnimationTrack> tracks;
};

}  // namespace engine
