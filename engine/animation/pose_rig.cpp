#include "engine/animation/pose_rig.h"

#include "engine/animation/track_sampler.h"

#include <algorithm>

namespace engine {

PoseRig PoseRig::Build(const AnimatedModelData& skeleton) {
  PoseRig rig;
  rig.skeleton_ = &skeleton;
  const size_t count = skeleton.BoneCount();
  rig.inverseBind_.resize(count);
  for (size_t i = 0; i < count; ++i)
    rig.inverseBind_[i] = ToAffine(skeleton.BonesInverseBindPose()[i]);
  rig.subtreeEnd_.resize(count);
  for (size_t i = 0; i < count; ++i) rig.subtreeEnd_[i] = static_cast<int>(i) + 1;
  // Children come after their parents, so walking backwards each bone's end is final before it is
  // passed up.
  for (size_t i = count; i-- > 0;) {
    const int parent = skeleton.BonesParent()[i];
    if (parent >= 0)
      rig.subtreeEnd_[parent] = std::max(rig.subtreeEnd_[parent], rig.subtreeEnd_[i]);
  }
  for (const AnimationData& clip : skeleton.Animations()) {
    rig.maxTracks_ = std::max(rig.maxTracks_, clip.tracks.size());
    rig.maxDecodedSlots_ = std::max(rig.maxDecodedSlots_, TrackSampler::DecodedSlots(clip));
  }
  return rig;
}

void SampleClipPose(const PoseRig& rig, const ClipState& state, TrackSampler& sampler,
                    BoneTransform* pose) {
  const size_t count = rig.BoneCount();
  std::copy(rig.BindPose(), rig.BindPose() + count, pose);
  if (state.Active()) sampler.Sample(state.time, pose, count);
}

}  // namespace engine
