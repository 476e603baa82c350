#include "engine/animation/pose_blend.h"

#include "engine/content/rotation_lanes.h"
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

#ifdef WALKER_ROTATION_LANES_SSE2
namespace {

__m128 Load3(const float* p) {
  return _mm_movelh_ps(_mm_loadl_pi(_mm_setzero_ps(), reinterpret_cast<const __m64*>(p)),
                       _mm_load_ss(p + 2));
}

void Store3(float* p, __m128 v) {
  _mm_storel_pi(reinterpret_cast<__m64*>(p), v);
  _mm_store_ss(p + 2, _mm_movehl_ps(v, v));
}

// BlendBone for four bones, their rotations in lanes (one register per component); the same
// operations as the scalar blend, so the same bits. out may alias a or b.
void BlendFour(const BoneTransform* a, const BoneTransform* b, const float* w, BoneTransform* out) {
  using Ops = Sse2Ops;
  QuatLanesT<Ops> qa = {_mm_loadu_ps(&a[0].rotation.x), _mm_loadu_ps(&a[1].rotation.x),
                        _mm_loadu_ps(&a[2].rotation.x), _mm_loadu_ps(&a[3].rotation.x)};
  QuatLanesT<Ops> qb = {_mm_loadu_ps(&b[0].rotation.x), _mm_loadu_ps(&b[1].rotation.x),
                        _mm_loadu_ps(&b[2].rotation.x), _mm_loadu_ps(&b[3].rotation.x)};
  _MM_TRANSPOSE4_PS(qa.x, qa.y, qa.z, qa.w);
  _MM_TRANSPOSE4_PS(qb.x, qb.y, qb.z, qb.w);
  const __m128 weight = _mm_loadu_ps(w);
  // glm::dot's order: (x + y) + (z + w) of the products.
  const __m128 dot = _mm_add_ps(_mm_add_ps(_mm_mul_ps(qa.x, qb.x), _mm_mul_ps(qa.y, qb.y)),
                                _mm_add_ps(_mm_mul_ps(qa.z, qb.z), _mm_mul_ps(qa.w, qb.w)));
  const __m128 flip = _mm_and_ps(_mm_cmplt_ps(dot, _mm_setzero_ps()), _mm_set1_ps(-0.0f));
  auto lerp = [&](__m128 from, __m128 to) {
    return _mm_add_ps(from, _mm_mul_ps(_mm_sub_ps(_mm_xor_ps(to, flip), from), weight));
  };
  QuatLanesT<Ops> q = {lerp(qa.x, qb.x), lerp(qa.y, qb.y), lerp(qa.z, qb.z), lerp(qa.w, qb.w)};
  const __m128 length2 = _mm_add_ps(_mm_add_ps(_mm_mul_ps(q.x, q.x), _mm_mul_ps(q.y, q.y)),
                                    _mm_add_ps(_mm_mul_ps(q.z, q.z), _mm_mul_ps(q.w, q.w)));
  const __m128 inverse = _mm_div_ps(_mm_set1_ps(1.0f), _mm_sqrt_ps(length2));
  const __m128 usable = _mm_cmpgt_ps(length2, _mm_setzero_ps());  // else the first pose's
  q.x = Ops::Select(usable, _mm_mul_ps(q.x, inverse), qa.x);
  q.y = Ops::Select(usable, _mm_mul_ps(q.y, inverse), qa.y);
  q.z = Ops::Select(usable, _mm_mul_ps(q.z, inverse), qa.z);
  q.w = Ops::Select(usable, _mm_mul_ps(q.w, inverse), qa.w);
  _MM_TRANSPOSE4_PS(q.x, q.y, q.z, q.w);
  const __m128 rotation[4] = {q.x, q.y, q.z, q.w};
  __m128 translation[4], scale[4];
  for (int i = 0; i < 4; ++i) {
    const __m128 wi = _mm_set1_ps(w[i]);
    const __m128 ta = Load3(&a[i].translation.x), sa = Load3(&a[i].scale.x);
    translation[i] = _mm_add_ps(ta, _mm_mul_ps(_mm_sub_ps(Load3(&b[i].translation.x), ta), wi));
    scale[i] = _mm_add_ps(sa, _mm_mul_ps(_mm_sub_ps(Load3(&b[i].scale.x), sa), wi));
  }
  // The ends are the poses themselves, as BlendBone gives them. Bone i's stores touch only bone
  // i, whose inputs are all read by now.
  for (int i = 0; i < 4; ++i) {
    if (w[i] <= 0.0f) {
      out[i] = a[i];
    } else if (w[i] >= 1.0f) {
      out[i] = b[i];
    } else {
      Store3(&out[i].translation.x, translation[i]);
      _mm_storeu_ps(&out[i].rotation.x, rotation[i]);
      Store3(&out[i].scale.x, scale[i]);
    }
  }
}

}  // namespace
#endif

void BlendPoses(const BoneTransform* a, const BoneTransform* b, const float* mask, float weight,
                size_t count, BoneTransform* out) {
  size_t i = 0;
#ifdef WALKER_ROTATION_LANES_SSE2
  for (; i + 4 <= count; i += 4) {
    float w[4];
    for (int k = 0; k < 4; ++k) w[k] = mask ? weight * mask[i + k] : weight;
    BlendFour(a + i, b + i, w, out + i);
  }
#endif
  for (; i < count; ++i) {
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
