#include "engine/animation/track_lanes.h"

#include "engine/content/rotation_lanes.h"

namespace engine {

#ifdef WALKER_ROTATION_LANES_SSE2
void BlendGroups4(const TrackLaneGroup* groups, int count, bool rotation, float time,
                  TrackLaneValues* out) {
  using Ops = Sse2Ops;
  const __m128 now = _mm_set1_ps(time);
  const __m128 zero = _mm_setzero_ps();
  for (int g = 0; g < count; ++g) {
    const TrackLaneGroup& group = groups[g];
    const __m128 keyTime = _mm_load_ps(group.keyTime);
    const __m128 interval = _mm_load_ps(group.interval);
    // The scalar path's fraction and its rule for holding key a: at or before its time, or once
    // the last key is reached (interval 0).
    const __m128 t =
        _mm_and_ps(_mm_cmpgt_ps(interval, zero), _mm_div_ps(_mm_sub_ps(now, keyTime), interval));
    const __m128 hold = _mm_or_ps(_mm_cmple_ps(now, keyTime), _mm_cmpeq_ps(interval, zero));
    if (rotation) {
      const QuatLanesT<Ops> a = {_mm_load_ps(group.a[0]), _mm_load_ps(group.a[1]),
                                 _mm_load_ps(group.a[2]), _mm_load_ps(group.a[3])};
      const QuatLanesT<Ops> b = {_mm_load_ps(group.b[0]), _mm_load_ps(group.b[1]),
                                 _mm_load_ps(group.b[2]), _mm_load_ps(group.b[3])};
      const QuatLanesT<Ops> q = BlendRotationLanesT<Ops>(a, b, t);
      _mm_store_ps(out[g].v[0], Ops::Select(hold, a.x, q.x));
      _mm_store_ps(out[g].v[1], Ops::Select(hold, a.y, q.y));
      _mm_store_ps(out[g].v[2], Ops::Select(hold, a.z, q.z));
      _mm_store_ps(out[g].v[3], Ops::Select(hold, a.w, q.w));
    } else {
      for (int c = 0; c < 3; ++c) {
        const __m128 a = _mm_load_ps(group.a[c]), b = _mm_load_ps(group.b[c]);
        const __m128 v = _mm_add_ps(a, _mm_mul_ps(_mm_sub_ps(b, a), t));
        _mm_store_ps(out[g].v[c], Ops::Select(hold, a, v));
      }
    }
  }
}
#else
void BlendGroups4(const TrackLaneGroup*, int, bool, float, TrackLaneValues*) {}
#endif

bool Avx2Available() {
#if defined(WALKER_HAVE_AVX2_LANES)
  static const bool available = __builtin_cpu_supports("avx2");
  return available;
#else
  return false;
#endif
}

}  // namespace engine
