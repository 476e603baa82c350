#include "engine/animation/track_sampler.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "engine/content/track_channel.h"

#if defined(__SSE2__) || defined(_M_X64)
#include <emmintrin.h>
#define WALKER_SAMPLER_SSE2 1
#endif

namespace engine {

namespace {

// A linear blend waiting for three more of its kind to go through LerpRotations4 or LerpVectors4:
// the two keys, the time since the first and the interval (divided four at a time), and where the
// result goes (four floats for a rotation, three for a translation or scale).
struct PendingBlend {
  const glm::vec4* a;
  const glm::vec4* b;
  float offset;
  float interval;
  float* out;

  float T() const { return interval > 0.0f ? offset / interval : 0.0f; }
};

// How far a cursor walks forward before a binary search is cheaper.
constexpr uint32_t kMaxForwardSteps = 4;

glm::vec4 Hermite(const glm::vec4& v0, const glm::vec4& out0, const glm::vec4& in1,
                  const glm::vec4& v1, float interval, float t) {
  const float t2 = t * t;
  const float t3 = t2 * t;
  const float h00 = 2.0f * t3 - 3.0f * t2 + 1.0f;
  const float h10 = t3 - 2.0f * t2 + t;
  const float h01 = -2.0f * t3 + 3.0f * t2;
  const float h11 = t3 - t2;
  return h00 * v0 + (h10 * interval) * out0 + h01 * v1 + (h11 * interval) * in1;
}

glm::vec4 Normalized(const glm::vec4& q) {
  const float length2 = glm::dot(q, q);
  return length2 > 0.0f ? q * (1.0f / std::sqrt(length2)) : glm::vec4(0, 0, 0, 1);
}

#ifdef WALKER_SAMPLER_SSE2
// LerpKeys for four rotations at once, with the same operations in the same order (so the same
// bits): the quaternions are transposed into x, y, z and w lanes, blended, and transposed back.
// The blend fractions, offset / interval, are divided four at a time too.
__m128 BlendFractions(const PendingBlend* pending) {
  const __m128 offset =
      _mm_setr_ps(pending[0].offset, pending[1].offset, pending[2].offset, pending[3].offset);
  const __m128 interval = _mm_setr_ps(pending[0].interval, pending[1].interval, pending[2].interval,
                                      pending[3].interval);
  return _mm_and_ps(_mm_cmpgt_ps(interval, _mm_setzero_ps()), _mm_div_ps(offset, interval));
}

// LerpKeys for four translations or scales: a + (b - a) * t, three lanes stored.
void LerpVectors4(const PendingBlend* pending) {
  const __m128 t = BlendFractions(pending);
  const __m128 lanes[4] = {
      _mm_shuffle_ps(t, t, _MM_SHUFFLE(0, 0, 0, 0)), _mm_shuffle_ps(t, t, _MM_SHUFFLE(1, 1, 1, 1)),
      _mm_shuffle_ps(t, t, _MM_SHUFFLE(2, 2, 2, 2)), _mm_shuffle_ps(t, t, _MM_SHUFFLE(3, 3, 3, 3))};
  for (int i = 0; i < 4; ++i) {
    const __m128 a = _mm_loadu_ps(&pending[i].a->x), b = _mm_loadu_ps(&pending[i].b->x);
    const __m128 v = _mm_add_ps(a, _mm_mul_ps(_mm_sub_ps(b, a), lanes[i]));
    _mm_storel_pi(reinterpret_cast<__m64*>(pending[i].out), v);
    _mm_store_ss(pending[i].out + 2, _mm_movehl_ps(v, v));
  }
}

void LerpRotations4(const PendingBlend* pending) {
  __m128 ax = _mm_loadu_ps(&pending[0].a->x), ay = _mm_loadu_ps(&pending[1].a->x);
  __m128 az = _mm_loadu_ps(&pending[2].a->x), aw = _mm_loadu_ps(&pending[3].a->x);
  __m128 bx = _mm_loadu_ps(&pending[0].b->x), by = _mm_loadu_ps(&pending[1].b->x);
  __m128 bz = _mm_loadu_ps(&pending[2].b->x), bw = _mm_loadu_ps(&pending[3].b->x);
  _MM_TRANSPOSE4_PS(ax, ay, az, aw);
  _MM_TRANSPOSE4_PS(bx, by, bz, bw);
  const __m128 t = BlendFractions(pending);
  const __m128 zero = _mm_setzero_ps();
  const __m128 dot = _mm_add_ps(_mm_add_ps(_mm_mul_ps(ax, bx), _mm_mul_ps(ay, by)),
                                _mm_add_ps(_mm_mul_ps(az, bz), _mm_mul_ps(aw, bw)));
  const __m128 flip = _mm_and_ps(_mm_cmplt_ps(dot, zero), _mm_set1_ps(-0.0f));  // shorter arc
  bx = _mm_xor_ps(bx, flip);
  by = _mm_xor_ps(by, flip);
  bz = _mm_xor_ps(bz, flip);
  bw = _mm_xor_ps(bw, flip);
  __m128 qx = _mm_add_ps(ax, _mm_mul_ps(_mm_sub_ps(bx, ax), t));
  __m128 qy = _mm_add_ps(ay, _mm_mul_ps(_mm_sub_ps(by, ay), t));
  __m128 qz = _mm_add_ps(az, _mm_mul_ps(_mm_sub_ps(bz, az), t));
  __m128 qw = _mm_add_ps(aw, _mm_mul_ps(_mm_sub_ps(bw, aw), t));
  const __m128 length2 = _mm_add_ps(_mm_add_ps(_mm_mul_ps(qx, qx), _mm_mul_ps(qy, qy)),
                                    _mm_add_ps(_mm_mul_ps(qz, qz), _mm_mul_ps(qw, qw)));
  const __m128 inverse = _mm_div_ps(_mm_set1_ps(1.0f), _mm_sqrt_ps(length2));
  const __m128 usable = _mm_cmpgt_ps(length2, zero);  // else the first key, as LerpKeys does
  auto pick = [&](__m128 q, __m128 a) {
    return _mm_or_ps(_mm_and_ps(usable, _mm_mul_ps(q, inverse)), _mm_andnot_ps(usable, a));
  };
  qx = pick(qx, ax);
  qy = pick(qy, ay);
  qz = pick(qz, az);
  qw = pick(qw, aw);
  _MM_TRANSPOSE4_PS(qx, qy, qz, qw);
  _mm_storeu_ps(pending[0].out, qx);
  _mm_storeu_ps(pending[1].out, qy);
  _mm_storeu_ps(pending[2].out, qz);
  _mm_storeu_ps(pending[3].out, qw);
}
#endif

}  // namespace

bool TrackSampler::SimdAvailable() {
#ifdef WALKER_SAMPLER_SSE2
  return true;
#else
  return false;
#endif
}

uint32_t FindKey(const float* times, uint32_t count, float time, uint32_t hint) {
  if (count == 0 || time <= times[0]) return 0;
  if (hint >= count) hint = count - 1;
  if (times[hint] <= time) {
    // Forward playback: a few steps cover every ordinary frame.
    for (uint32_t step = 0; step < kMaxForwardSteps; ++step) {
      if (hint + 1 >= count || time < times[hint + 1]) return hint;
      ++hint;
    }
  }
  // Seek, backwards or wrap: the last key whose time is <= time.
  const float* upper = std::upper_bound(times, times + count, time);
  return static_cast<uint32_t>(upper - times) - 1;
}

void TrackSampler::Bind(const AnimationData* clip) {
  clip_ = clip;
  cursors_.assign(clip ? clip->tracks.size() : 0, 0u);
}

void TrackSampler::Sample(float time, BoneTransform* pose, size_t boneCount) {
  if (clip_ == nullptr) return;
  const std::vector<AnimationTrack>& tracks = clip_->tracks;
#ifdef WALKER_SAMPLER_SSE2
  const bool batch = simd_;
#else
  const bool batch = false;
  static_cast<void>(batch);
#endif
  PendingBlend rotations[4], vectors[4];
  int rotationCount = 0, vectorCount = 0;
  for (size_t i = 0; i < tracks.size(); ++i) {
    const AnimationTrack& track = tracks[i];
    const uint32_t count = track.keyCount;
    if (count == 0 || track.bone >= boneCount) continue;
    const float* times = clip_->Times(track);
    const glm::vec4* values = clip_->Values(track);

    // The common case, inline: time is still inside the cursor's key interval.
    uint32_t key = cursors_[i];
    if (key >= count || time < times[key] || (key + 1 < count && time >= times[key + 1])) {
      key = FindKey(times, count, time, key);
      cursors_[i] = key;
    }

    glm::vec4 value;
    const bool cubic = track.interpolation == Interpolation::kCubicSpline;
    const uint32_t stride = cubic ? 3 : 1;
    const uint32_t valueOffset = cubic ? 1 : 0;  // skip the in-tangent
    if (key + 1 >= count || time <= times[key] || track.interpolation == Interpolation::kStep) {
      value = values[key * stride + valueOffset];
    } else {
      const float interval = times[key + 1] - times[key];
      const float offset = time - times[key];
#ifdef WALKER_SAMPLER_SSE2
      if (batch && !cubic) {
        BoneTransform& bone = pose[track.bone];
        if (track.target == TrackTarget::kRotation) {
          rotations[rotationCount++] = {&values[key], &values[key + 1], offset, interval,
                                        &bone.rotation.x};
          if (rotationCount == 4) {
            LerpRotations4(rotations);
            rotationCount = 0;
          }
        } else {
          float* out =
              track.target == TrackTarget::kTranslation ? &bone.translation.x : &bone.scale.x;
          vectors[vectorCount++] = {&values[key], &values[key + 1], offset, interval, out};
          if (vectorCount == 4) {
            LerpVectors4(vectors);
            vectorCount = 0;
          }
        }
        continue;
      }
#endif
      const float t = interval > 0.0f ? offset / interval : 0.0f;
      if (cubic) {
        value = Hermite(values[key * 3 + 1], values[key * 3 + 2], values[(key + 1) * 3],
                        values[(key + 1) * 3 + 1], interval, t);
        if (track.target == TrackTarget::kRotation) value = Normalized(value);
      } else {
        value = LerpKeys(track.target, values[key], values[key + 1], t);
      }
    }

    SetChannel(pose[track.bone], track.target, value);
  }
  // What is left over from the groups of four, one at a time.
  for (int i = 0; i < rotationCount; ++i) {
    const glm::vec4 q =
        LerpKeys(TrackTarget::kRotation, *rotations[i].a, *rotations[i].b, rotations[i].T());
    std::memcpy(rotations[i].out, &q, sizeof(q));
  }
  for (int i = 0; i < vectorCount; ++i) {
    const glm::vec4 v =
        LerpKeys(TrackTarget::kTranslation, *vectors[i].a, *vectors[i].b, vectors[i].T());
    std::memcpy(vectors[i].out, &v, 3 * sizeof(float));
  }
}

}  // namespace engine
