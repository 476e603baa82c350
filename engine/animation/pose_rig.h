#pragma once
// PoseRig: what posing needs of one skeleton, derived from its AnimatedModelData once and read-only
// afterwards, and the pose job that every character runs with it.
//
// Layout: per bone, in the skeleton's depth-first order, its parent, its bind pose (TRS), its
// inverse bind matrix in 3x4 form and one past the last bone of its subtree (a subtree is a range,
// since bones are depth-first); per clip, its rest pose (clip_rest_pose.h: what of the clip holds
// one value, applied once); plus what a sampler keeps for the largest clip, so that samplers
// reserve it once. The skeleton was validated when it was built (AnimatedModelData::Build), so
// making a rig checks nothing, and neither do the jobs that read it per frame.
//
// The pose pipeline, shared by AnimatedModel and each Crowd instance: SampleClipPose (below) gives
// the clip's local pose, then PoseToPalette (pose.h) turns it into model-space matrices and the
// skinning palette in one pass; both skip what the clip's rest pose already holds. AnimatedModel
// adds its fades, layer, custom transforms and solver between and after the two.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "engine/animation/affine_transform.h"
#include "engine/animation/clip_rest_pose.h"
#include "engine/animation/clip_state.h"
#include "engine/animation/track_sampler.h"
#include "engine/content/animated_model_data.h"

namespace engine {

class PoseRig {
 public:
  PoseRig() = default;
  // The rig keeps a pointer to `skeleton`, which must outlive it.
  static PoseRig Build(const AnimatedModelData& skeleton);

  const AnimatedModelData& Skeleton() const { return *skeleton_; }
  size_t BoneCount() const { return inverseBind_.size(); }
  const int32_t* Parents() const { return skeleton_->BonesParent().data(); }
  const BoneTransform* BindPose() const { return skeleton_->BonesBindPose().data(); }
  const AffineTransform* InverseBind() const { return inverseBind_.data(); }
  const int* SubtreeEnds() const { return subtreeEnd_.data(); }
  // Clip `clip`'s rest pose; `clip` is one of the skeleton's clips.
  const ClipRestPose& Rest(int clip) const { return (*rests_)[size_t(clip)]; }
  // Binds `sampler` to clip `clip` (none when out of range), evaluating only the tracks that the
  // clip's rest pose does not hold.
  void BindSampler(TrackSampler& sampler, int clip) const;
  // What a sampler needs for any clip BindSampler binds it to; Reserve reserves it.
  const TrackSampler::Capacity& SamplerCapacity() const { return samplerCapacity_; }
  void Reserve(TrackSampler& sampler) const { sampler.Reserve(samplerCapacity_); }

 private:
  const AnimatedModelData* skeleton_ = nullptr;
  std::vector<AffineTransform> inverseBind_;
  std::vector<int> subtreeEnd_;
  // Shared by copies of the rig, since samplers it binds keep pointers into them.
  std::shared_ptr<const std::vector<ClipRestPose>> rests_;
  TrackSampler::Capacity samplerCapacity_;
};

// The pose job: pose = the rig's bind pose with every channel that clip `state.clip` animates
// replaced by its value at `state.time`; just the bind pose when no clip plays. It starts from the
// clip's rest pose, so a sampler bound by BindSampler evaluates only the rest (one bound to every
// track gives the same pose).
// Preconditions: `pose` holds rig.BoneCount() transforms; `sampler` is bound to the rig's clip
// `state.clip` when one plays. Allocates nothing.
void SampleClipPose(const PoseRig& rig, const ClipState& state, TrackSampler& sampler,
                    BoneTransform* pose);

}  // namespace engine
