#pragma once
// KeyframeList: derives the chapter's flat keyframe list from a clip's authored tracks, so that a
// compiled file stores each key value once (in its track) and the list is rebuilt at load.
//
// Tracks are grouped by bone (consecutive tracks of one bone, as clips keep them sorted). For each
// group, at each distinct time of its tracks' keys, the keyframe holds the bone's bind pose with
// every animated channel replaced by SampleTrack's value at that time. The list is sorted by time,
// stable by bone. SampleTrack is the reference evaluation of one track: Step holds the previous
// key, Linear lerps translation/scale and slerps rotation (shortest way), CubicSpline is glTF's
// Hermite form with the tangents scaled by the key interval; at a key's own time it is that key;
// times outside the keys clamp to the end keys; rotations come back unit.

#include <vector>

#include <glm/glm.hpp>

#include "engine/content/animation_data.h"
#include "engine/content/bone_transform.h"

namespace engine {

// `track` is one of `clip`'s tracks with its runs in range.
glm::vec4 SampleTrack(const AnimationData& clip, const AnimationTrack& track, float time);

// Replaces clip.keyframes. Every track's bone must index `bindPose`.
void BuildKeyframes(AnimationData& clip, const std::vector<BoneTransform>& bindPose);

}  // namespace engine
