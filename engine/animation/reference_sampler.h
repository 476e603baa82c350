#pragma once
// ReferenceSampler: the chapter's playback, kept as the reference that tests and benchmarks compare
// the default sampler with.
//
// Each update it puts every bone back in its bind pose, then scans the clip's time-sorted keyframe
// list from the first key and snaps each bone to the latest key whose time has been reached; there
// is no interpolation, so motion steps from key to key. As in the chapter, the custom bone
// transform is applied on top of each key (here in the bone's own frame, like the default path:
// local = key * custom). The chapter only resets to the bind pose when playback restarts; resetting
// every update gives the same pose because the scan always starts from key 0.
//
// Layout: no state but the index of the last key reached (the chapter's activeAnimationKeyframe).
// Sample() never allocates; its cost grows with the number of keys before `time`.

#include <cstddef>

#include <glm/glm.hpp>

#include "engine/content/animation_data.h"
#include "engine/content/bone_transform.h"

namespace engine {

class ReferenceSampler {
 public:
  // Writes local matrices for `boneCount` bones into `bones`. bindPose is indexed by bone; custom
  // may be null for identity. Keyframes naming a bone >= boneCount are skipped.
  void Sample(const AnimationData& clip, float time, const BoneTransform* bindPose,
              const glm::mat4* custom, size_t boneCount, glm::mat4* bones);

  // The index of the last keyframe applied by the latest Sample(), or -1 for none.
  int KeyframeIndex() const { return keyframeIndex_; }

 private:
  int keyframeIndex_ = -1;
};

}  // namespace engine
