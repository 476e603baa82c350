#include "engine/animation/pose_blend.h"

#include "engine/content/track_evaluator.h"

namespace engine {

BoneTransform BlendBone(const BoneTransform& a, const BoneTransform& b, float weight) {
  if (weight <= 0.0f) return a;
  if (weight >= 1.0f) return b;
  BoneTransform out;
  out.translation = a.translation + (b.translation - a.translation) * weight;
  out.scale = a.scale + (b.scale - a.scale) * weight;
  // A weight between two poses, not a time between keys: the plain nlerp (no slerp correction)
  // is what pose blending uses, and is what the fades and layers have always done.
  const glm::vec4 target = glm::dot(a.rotation, b.rotation) < 0.0f ? -b.rotation : b.rotation;
  out.rotation = NormalizedLerpQuat(a.rotation, target, weight);
  return out;
}

void BlendPoses(const BoneTransform* a, const BoneTransform* b, const float* mask, float weight,
                size_t count, BoneTransform* out) {
  for (size_t i = 0; i < count; ++i) {
    const float w = mask ? weight * mask[i] : weight;
    out[i] = BlendBone(a[i], b[i], w);
  }
}

std::vector<float> SubtreeMask(const AnimatedModelData& skeleton, int32_t rootBone, float weight) {
  const size_t count = skeleton.BoneCount();
  std::vector<float> mask(count, 0.0f);
  if (rootBone < 0 || static_cast<size_t>(rootBone) >= count) return mask;
  // Depth-first order: a bone is in the subtree when its parent is (parents come first).
  std::vector<bool> inside(count, false);
  inside[rootBone] = true;
  mask[rootBone] = weight;
  for (size_t i = rootBone + 1; i < count; ++i) {
    const int32_t parent = skeleton.BonesParent()[i];
    if (parent >= 0 && static_cast<size_t>(parent) < i && inside[parent]) {
      inside[i] = true;
      mask[i] = weight;
    }
  }
  return mask;
}

}  // namespace engine
