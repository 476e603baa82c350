#pragma once
// Rotation lanes: BlendRotation (track_evaluator.h) written once for a SIMD register of any width,
// each quaternion component in its own register, so that four (SSE2) or eight (AVX2) pairs of keys
// blend at once with the operations of the scalar blend in the same order, so the same bits.
//
// `Ops` names the register type V and the handful of lane-wise operations the blend needs (add,
// sub, mul, div, sqrt, max, the comparisons and bit masks, broadcast); Sse2Ops is the x86-64
// baseline's. A wider set is defined where it is compiled for (track_lanes_avx2.cpp), so that no
// other code is built for instructions the CPU may lack.
//
// Layout: QuatLanesT holds four registers, x, y, z and w of every lane.

#if defined(__SSE2__) || defined(_M_X64)
#include <emmintrin.h>
#define WALKER_ROTATION_LANES_SSE2 1
#endif

namespace engine {

template <typename Ops>
struct QuatLanesT {
  typename Ops::V x, y, z, w;
};

// The coefficients of K in SlerpFraction, by powers of x and u; fitted (and the error figure
// re-derived) by tools/fit_nlerp_correction.py.
namespace slerp_fit {
constexpr float kX1U0 = 0.6641753315925598f;
constexpr float kX2U0 = 0.1465918868780136f;
constexpr float kX2U1 = 0.6008825302124023f;
constexpr float kX3U0 = 0.009318942204117775f;
constexpr float kX3U1 = 0.017267419025301933f;
constexpr float kX3U2 = 0.005275770556181669f;
constexpr float kX4U0 = 0.03800806403160095f;
constexpr float kX4U1 = 0.23434388637542725f;
constexpr float kX4U2 = 0.7752275466918945f;
constexpr float kX4U3 = 1.2044886350631714f;
}  // namespace slerp_fit

// BlendRotation for every lane: keys a and b at fraction t.
template <typename Ops>
inline QuatLanesT<Ops> BlendRotationLanesT(const QuatLanesT<Ops>& a, QuatLanesT<Ops> b,
                                           typename Ops::V t) {
  using namespace slerp_fit;
  using V = typename Ops::V;
  const V zero = Ops::Zero();
  const V sign = Ops::Set1(-0.0f);
  V dot = Ops::Add(Ops::Add(Ops::Mul(a.x, b.x), Ops::Mul(a.y, b.y)),
                   Ops::Add(Ops::Mul(a.z, b.z), Ops::Mul(a.w, b.w)));
  const V flip = Ops::And(Ops::Less(dot, zero), sign);  // the shorter arc
  b.x = Ops::Xor(b.x, flip);
  b.y = Ops::Xor(b.y, flip);
  b.z = Ops::Xor(b.z, flip);
  b.w = Ops::Xor(b.w, flip);
  dot = Ops::Xor(dot, flip);

  // SlerpFraction, lane by lane.
  const V x = Ops::Max(Ops::Sub(Ops::Set1(1.0f), dot), zero);
  const V v = Ops::Sub(t, Ops::Set1(0.5f));
  const V u = Ops::Mul(v, v);
  auto mad = [](V c, V m, V r) { return Ops::Add(c, Ops::Mul(m, r)); };
  const V k4 = mad(Ops::Set1(kX4U0), u,
                   mad(Ops::Set1(kX4U1), u, mad(Ops::Set1(kX4U2), u, Ops::Set1(kX4U3))));
  const V k3 = mad(Ops::Set1(kX3U0), u, mad(Ops::Set1(kX3U1), u, Ops::Set1(kX3U2)));
  const V k2 = mad(Ops::Set1(kX2U0), u, Ops::Set1(kX2U1));
  const V k = Ops::Mul(x, mad(Ops::Set1(kX1U0), x, mad(k2, x, mad(k3, x, k4))));
  const V s = Ops::Add(t, Ops::Mul(Ops::Mul(v, Ops::Sub(u, Ops::Set1(0.25f))), k));

  // NormalizedLerpQuat, lane by lane.
  QuatLanesT<Ops> q = {mad(a.x, Ops::Sub(b.x, a.x), s), mad(a.y, Ops::Sub(b.y, a.y), s),
                       mad(a.z, Ops::Sub(b.z, a.z), s), mad(a.w, Ops::Sub(b.w, a.w), s)};
  const V length2 = Ops::Add(Ops::Add(Ops::Mul(q.x, q.x), Ops::Mul(q.y, q.y)),
                             Ops::Add(Ops::Mul(q.z, q.z), Ops::Mul(q.w, q.w)));
  const V inverse = Ops::Div(Ops::Set1(1.0f), Ops::Sqrt(length2));
  const V usable = Ops::Greater(length2, zero);  // else the first key
  auto pick = [&](V c, V first) { return Ops::Select(usable, Ops::Mul(c, inverse), first); };
  q.x = pick(q.x, a.x);
  q.y = pick(q.y, a.y);
  q.z = pick(q.z, a.z);
  q.w = pick(q.w, a.w);
  return q;
}

#ifdef WALKER_ROTATION_LANES_SSE2
struct Sse2Ops {
  using V = __m128;
  static V Zero() { return _mm_setzero_ps(); }
  static V Set1(float f) { return _mm_set1_ps(f); }
  static V Add(V a, V b) { return _mm_add_ps(a, b); }
  static V Sub(V a, V b) { return _mm_sub_ps(a, b); }
  static V Mul(V a, V b) { return _mm_mul_ps(a, b); }
  static V Div(V a, V b) { return _mm_div_ps(a, b); }
  static V Sqrt(V a) { return _mm_sqrt_ps(a); }
  static V Max(V a, V b) { return _mm_max_ps(a, b); }
  static V And(V a, V b) { return _mm_and_ps(a, b); }
  static V Xor(V a, V b) { return _mm_xor_ps(a, b); }
  static V Less(V a, V b) { return _mm_cmplt_ps(a, b); }
  static V LessEqual(V a, V b) { return _mm_cmple_ps(a, b); }
  static V Greater(V a, V b) { return _mm_cmpgt_ps(a, b); }
  static V Equal(V a, V b) { return _mm_cmpeq_ps(a, b); }
  static V Or(V a, V b) { return _mm_or_ps(a, b); }
  // mask ? a : b, lane by lane (mask lanes all ones or all zeros).
  static V Select(V mask, V a, V b) {
    return _mm_or_ps(_mm_and_ps(mask, a), _mm_andnot_ps(mask, b));
  }
};
#endif

}  // namespace engine
