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
  auto rests = std::make_shared<std::vector<ClipRestPose>>();
  rests->reserve(skeleton.Animations().size());
  for (const AnimationData& clip : skeleton.Animations()) {
    rests->push_back(ClipRestPose::Build(clip, skeleton.BonesBindPose().data(), count));
    rig.samplerCapacity_ = rig.samplerCapacity_.Max(
        TrackSampler::Capacity::For(clip, rests->back().SampledTracks(), false));
  }
  rig.rests_ = std::move(rests);
  return rig;
}

void PoseRig::BindSampler(TrackSampler& sampler, int clip) const {
  if (!rests_ || clip < 0 || size_t(clip) >= rests_->size()) {
    sampler.Bind(nullptr);
    return;
  }
  sampler.Bind(&skeleton_->Animations()[size_t(clip)], (*rests_)[size_t(clip)].SampledTracks());
}

void SampleClipPose(const PoseRig& rig, const ClipState& state, TrackSampler& sampler,
                    BoneTransform* pose) {
  const size_t count = rig.BoneCount();
  if (!state.Active()) {
    std::copy(rig.BindPose(), rig.BindPose() + count, pose);
    return;
  }
  const BoneTransform* rest = rig.Rest(state.clip).pose.data();
  std::copy(rest, rest + count, pose);
  sampler.Sample(state.time, pose, count);
}

}  // namespace engine
