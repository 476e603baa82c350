#pragma once
// ClipRestPose: the part of one clip's pose that is the same at every time, worked out once per
// clip so that the per-frame jobs skip it.
//
// Key reduction keeps a track that never leaves its first key's budget as that one key, and most
// tracks of a reduced clip end up so (on the robot's walk, 112 of 129). Such a track writes the
// same value at every sample, so it is applied here once, and so is the local matrix of a bone that
// no other track writes. SampleClipPose starts from `pose` instead of the bind pose and the sampler
// evaluates only `sampledTracks`; PoseToPalette takes `local` for every bone not `sampled` instead
// of building it from the pose. The result has the bits of sampling every track.
//
// Layout, per bone in the skeleton's depth-first order: `pose`, the bind pose with every held
// track applied; `local`, its 3x4 matrix (ToAffine); `sampled`, 1 where a sampled track writes the
// bone. Per clip: `sampledTracks`, the indices of the tracks that hold more than one key, in clip
// order (a clip has one track per channel, AnimatedModelData::Build checks).

#include <cstddef>
#include <cstdint>
#include <vector>

#include "engine/animation/affine_transform.h"
#include "engine/content/animation_data.h"
#include "engine/content/bone_transform.h"
#include "engine/content/span.h"

namespace engine {

struct ClipRestPose {
  std::vector<BoneTransform> pose;
  std::vector<AffineTransform> local;
  std::vector<uint8_t> sampled;
  std::vector<uint32_t> sampledTracks;

  // `bindPose` holds `boneCount` transforms; tracks naming a bone past them are left out, as the
  // sampler skips them.
  static ClipRestPose Build(const AnimationData& clip, const BoneTransform* bindPose,
                            size_t boneCount);

  Span<const uint32_t> SampledTracks() const {
    return {sampledTracks.data(), sampledTracks.size()};
  }
};

}  // namespace engine
