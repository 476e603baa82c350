#include "engine/animation/reference_sampler.h"

namespace engine {

void ReferenceSampler::Sample(const AnimationData& clip, float time, const BoneTransform* bindPose,
                              const glm::mat4* custom, size_t boneCount, glm::mat4* bones) {
  for (size_t i = 0; i < boneCount; ++i) {
    bones[i] = custom ? bindPose[i].ToMatrix() * custom[i] : bindPose[i].ToMatrix();
  }
  const std::vector<Keyframe>& keyframes = clip.keyframes;
  size_t index = 0;
  while (index < keyframes.size() && keyframes[index].time <= time) {
    const Keyframe& key = keyframes[index];
    if (key.bone < boneCount) {
      bones[key.bone] =
          custom ? key.transform.ToMatrix() * custom[key.bone] : key.transform.ToMatrix();
    }
    ++index;
  }
  keyframeIndex_ = static_cast<int>(index) - 1;
}

}  // namespace engine
