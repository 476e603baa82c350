// The AVX2 lane path: two lane groups per register. This file alone is compiled for AVX2, and it
// uses nothing but intrinsics and its own template instantiation, so no inline function shared
// with other files is emitted here in a form older CPUs cannot run; whether the CPU has AVX2 is
// asked in track_lanes.cpp, which is built for the baseline.
#include "engine/animation/track_lanes.h"

#if defined(WALKER_HAVE_AVX2_LANES)
#include <immintrin.h>

#include "engine/content/rotation_lanes.h"

namespace engine {

namespace {

struct Avx2Ops {
  using V = __m256;
  static V Zero() { return _mm256_setzero_ps(); }
  static V Set1(float f) { return _mm256_set1_ps(f); }
  static V Add(V a, V b) { return _mm256_add_ps(a, b); }
  static V Sub(V a, V b) { return _mm256_sub_ps(a, b); }
  static V Mul(V a, V b) { return _mm256_mul_ps(a, b); }
  static V Div(V a, V b) { return _mm256_div_ps(a, b); }
  static V Sqrt(V a) { return _mm256_sqrt_ps(a); }
  static V Max(V a, V b) { return _mm256_max_ps(a, b); }
  static V And(V a, V b) { return _mm256_and_ps(a, b); }
  static V Xor(V a, V b) { return _mm256_xor_ps(a, b); }
  static V Or(V a, V b) { return _mm256_or_ps(a, b); }
  // The SSE2 comparisons' predicates: ordered, so a NaN lane compares false.
  static V Less(V a, V b) { return _mm256_cmp_ps(a, b, _CMP_LT_OS); }
  static V LessEqual(V a, V b) { return _mm256_cmp_ps(a, b, _CMP_LE_OS); }
  static V Greater(V a, V b) { return _mm256_cmp_ps(a, b, _CMP_GT_OS); }
  static V Equal(V a, V b) { return _mm256_cmp_ps(a, b, _CMP_EQ_OQ); }
  static V Select(V mask, V a, V b) {
    return _mm256_or_ps(_mm256_and_ps(mask, a), _mm256_andnot_ps(mask, b));
  }
};

// Rows of two groups side by side: lanes 0-3 from `low`, 4-7 from `high`.
inline __m256 Pair(const float* low, const float* high) {
  return _mm256_insertf128_ps(_mm256_castps128_ps256(_mm_load_ps(low)), _mm_load_ps(high), 1);
}

inline void Split(__m256 v, float* low, float* high) {
  _mm_store_ps(low, _mm256_castps256_ps128(v));
  _mm_store_ps(high, _mm256_extractf128_ps(v, 1));
}

}  // namespace

void BlendGroups8(const TrackLaneGroup* groups, int count, bool rotation, float time,
                  TrackLaneValues* out) {
  using Ops = Avx2Ops;
  const __m256 now = _mm256_set1_ps(time);
  const __m256 zero = _mm256_setzero_ps();
  int g = 0;
  for (; g + 1 < count; g += 2) {
    const TrackLaneGroup& lo = groups[g];
    const TrackLaneGroup& hi = groups[g + 1];
    const __m256 keyTime = Pair(lo.keyTime, hi.keyTime);
    const __m256 interval = Pair(lo.interval, hi.interval);
    const __m256 t =
        Ops::And(Ops::Greater(interval, zero), Ops::Div(Ops::Sub(now, keyTime), interval));
    const __m256 hold = Ops::Or(Ops::LessEqual(now, keyTime), Ops::Equal(interval, zero));
    if (rotation) {
      const QuatLanesT<Ops> a = {Pair(lo.a[0], hi.a[0]), Pair(lo.a[1], hi.a[1]),
                                 Pair(lo.a[2], hi.a[2]), Pair(lo.a[3], hi.a[3])};
      const QuatLanesT<Ops> b = {Pair(lo.b[0], hi.b[0]), Pair(lo.b[1], hi.b[1]),
                                 Pair(lo.b[2], hi.b[2]), Pair(lo.b[3], hi.b[3])};
      const QuatLanesT<Ops> q = BlendRotationLanesT<Ops>(a, b, t);
      Split(Ops::Select(hold, a.x, q.x), out[g].v[0], out[g + 1].v[0]);
      Split(Ops::Select(hold, a.y, q.y), out[g].v[1], out[g + 1].v[1]);
      Split(Ops::Select(hold, a.z, q.z), out[g].v[2], out[g + 1].v[2]);
      Split(Ops::Select(hold, a.w, q.w), out[g].v[3], out[g + 1].v[3]);
    } else {
      for (int c = 0; c < 3; ++c) {
        const __m256 a = Pair(lo.a[c], hi.a[c]), b = Pair(lo.b[c], hi.b[c]);
        const __m256 v = Ops::Add(a, Ops::Mul(Ops::Sub(b, a), t));
        Split(Ops::Select(hold, a, v), out[g].v[c], out[g + 1].v[c]);
      }
    }
  }
  _mm256_zeroupper();
  if (g < count) BlendGroups4(groups + g, 1, rotation, time, out + g);
}

}  // namespace engine
#else
namespace engine {
void BlendGroups8(const TrackLaneGroup* groups, int count, bool rotation, float time,
                  TrackLaneValues* out) {
  BlendGroups4(groups, count, rotation, time, out);
}
}  // namespace engine
#endif
