#pragma once
// Pose jobs: local bone matrices to model-space (absolute) matrices, and absolute matrices to the
// skinning palette.
//
// The runtime's update uses the 3x4 form (affine_transform.h) in one pass per bone: TRS to local,
// the custom transform, parent times local, absolute times inverse bind, so each local and absolute
// matrix is used while it is in registers and the palette comes out as the rows the shaders read.
// The 4x4 jobs below compute the same products for set-up code and as the tests' reference.
//
// Inputs and outputs are flat arrays indexed by bone, in the skeleton's depth-first order, so each
// job is one forward loop: absolute[i] = absolute[parent[i]] * local[i] (roots use the parent
// matrix instead), then palette[i] = absolute[i] * inverseBind[i]. Products are in GLM's
// column-vector order. Neither job allocates; both expect arrays of `count` elements and a skeleton
// whose parents come before their children (AnimatedModelData::Build checks that once).

#include <cstddef>
#include <cstdint>
#include <string>

#include <glm/glm.hpp>

#include "engine/animation/affine_transform.h"
#include "engine/animation/clip_rest_pose.h"
#include "engine/content/bone_transform.h"

namespace engine {

// absolute[i] = (parents[i] < 0 ? parentMatrix : absolute[parents[i]]) * local[i].
void LocalToAbsolute(const int32_t* parents, const glm::mat4* local, size_t count,
                     const glm::mat4& parentMatrix, glm::mat4* absolute);

// palette[i] = absolute[i] * inverseBind[i]: takes a bind-pose vertex into the animated pose.
void ComputePalette(const glm::mat4* absolute, const glm::mat4* inverseBind, size_t count,
                    glm::mat4* palette);

// local[i] = pose[i].ToMatrix() * custom[i]; custom is applied in the bone's own frame, before its
// animated transform (see docs/animation.md). custom may be null for none.
void PoseToMatrices(const BoneTransform* pose, const glm::mat4* custom, size_t count,
                    glm::mat4* local);

// The one pass: for each bone, local = ToAffine(pose[i]) * custom[i] (custom may be null for none),
// absolute[i] = (parents[i] < 0 ? parentMatrix : absolute[parents[i]]) * local and
// palette[i] = absolute[i] * inverseBind[i]. When `pose` is a clip's pose as SampleClipPose gives
// it (no fade or layer blended in), pass that clip's rest pose as `rest`: the bones no sampled
// track writes then take their local matrix from it instead of building it again.
void PoseToPalette(const BoneTransform* pose, const AffineTransform* custom, const int32_t* parents,
                   const AffineTransform& parentMatrix, const AffineTransform* inverseBind,
                   size_t count, AffineTransform* absolute, AffineTransform* palette,
                   const ClipRestPose* rest = nullptr);

// The same pass from local matrices that are already built (the reference sampler's).
void LocalToPalette(const AffineTransform* local, const int32_t* parents,
                    const AffineTransform& parentMatrix, const AffineTransform* inverseBind,
                    size_t count, AffineTransform* absolute, AffineTransform* palette);

}  // namespace engine
