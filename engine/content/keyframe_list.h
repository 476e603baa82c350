#pragma once
// KeyframeList: derives the chapter's flat keyframe list from a clip's authored tracks, so that a
// compiled file stores each key value once (in its track) and the list is rebuilt at load.
//
// Tracks are grouped by bone (consecutive tracks of one bone, as clips keep them sorted). For each
// group, at each distinct time of its tracks' keys, the keyframe holds the bone's bind pose with
// every animated channel replaced by its value at that time from SampleTrack (track_evaluator.h,
// the evaluator the runtime's sampler uses too, so the list and the sampler agree between keys):
// at a key's own time that key, outside the keys the end keys; rotations come back unit. The list
// is sorted by time, stable by bone.

#include <vector>

#include <glm/glm.hpp>

#include "engine/content/animation_data.h"
#include "engine/content/bone_transform.h"

namespace engine {

// Replaces clip.keyframes. Every track's bone must index `bindPose`.
void BuildKeyframes(AnimationData& clip, const std::vector<BoneTransform>& bindPose);

}  // namespace engine
