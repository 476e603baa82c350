#pragma once
// Pose blending: weighted mixes of two local TRS poses, for cross-fades and layered partial blends.
//
// Translation and scale are lerped; rotation is a normalised lerp on the shorter arc (the second
// quaternion is negated when the two lie in opposite hemispheres). Weight 0 gives `a` exactly and
// weight 1 gives `b` exactly. A per-bone mask scales the weight bone by bone, so a layer can drive
// the upper body only. Poses and masks are flat arrays indexed by bone; nothing allocates except
// the mask builders, which run at set-up time.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "engine/content/animated_model_data.h"
#include "engine/content/bone_transform.h"

namespace engine {

BoneTransform BlendBone(const BoneTransform& a, const BoneTransform& b, float weight);

// out[i] = blend(a[i], b[i], weight * (mask ? mask[i] : 1)). out may alias a or b.
void BlendPoses(const BoneTransform* a, const BoneTransform* b, const float* mask, float weight,
                size_t count, BoneTransform* out);

// A mask of `weight` on `rootBone` and every bone below it, 0 elsewhere; all zeros when rootBone
// is out of range.
std::vector<float> SubtreeMask(const AnimatedModelData& skeleton, int32_t rootBone,
                               float weight = 1.0f);

}  // namespace engine
