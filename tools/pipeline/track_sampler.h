#pragma once
// Offline sampling of one authored track at one time, used by the processor to build the chapter's
// flat keyframe list (full local TRS per bone at each key time) from per-channel tracks.
//
// Step holds the previous key, Linear lerps translation/scale and slerps rotation (shortest way),
// CubicSpline evaluates glTF's Hermite form with the authored tangents scaled by the key interval.
// Times before the first key or after the last clamp to the end keys. Rotations come back unit.

#include <glm/glm.hpp>

#include "engine/content/animation_data.h"

namespace pipeline {

// `track` is one of `clip`'s tracks.
glm::vec4 SampleTrack(const engine::AnimationData& clip, const engine::AnimationTrack& track,
                      float time);

}  // namespace pipeline
