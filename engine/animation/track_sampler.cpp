#include "engine/animation/track_sampler.h"

#include <algorithm>
#include <cstring>

#include "engine/content/key_quantisation.h"
#include "engine/content/track_channel.h"

namespace engine {

namespace {

// A linear blend waiting for three more of its kind to go through BlendRotations4 or LerpVectors4:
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

#ifdef WALKER_TRACK_EVALUATOR_SSE2
// The blend fractions, offset / interval, divided four at a time (the same division as the scalar
// path's, so the same bits).
__m128 BlendFractions(const PendingBlend* pending) {
  const __m128 offset =
      _mm_setr_ps(pending[0].offset, pending[1].offset, pending[2].offset, pending[3].offset);
  const __m128 interval = _mm_setr_ps(pending[0].interval, pending[1].interval, pending[2].interval,
                                      pending[3].interval);
  return _mm_and_ps(_mm_cmpgt_ps(interval, _mm_setzero_ps()), _mm_div_ps(offset, interval));
}

// BlendKeys for four translations or scales: a + (b - a) * t, three lanes stored.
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

// BlendKeys for four rotations: the quaternions are transposed into x, y, z and w lanes, blended
// by BlendRotationLanes, and transposed back.
void BlendRotations4(const PendingBlend* pending) {
  QuatLanes a = {_mm_loadu_ps(&pending[0].a->x), _mm_loadu_ps(&pending[1].a->x),
                 _mm_loadu_ps(&pending[2].a->x), _mm_loadu_ps(&pending[3].a->x)};
  QuatLanes b = {_mm_loadu_ps(&pending[0].b->x), _mm_loadu_ps(&pending[1].b->x),
                 _mm_loadu_ps(&pending[2].b->x), _mm_loadu_ps(&pending[3].b->x)};
  _MM_TRANSPOSE4_PS(a.x, a.y, a.z, a.w);
  _MM_TRANSPOSE4_PS(b.x, b.y, b.z, b.w);
  QuatLanes q = BlendRotationLanes(a, b, BlendFractions(pending));
  _MM_TRANSPOSE4_PS(q.x, q.y, q.z, q.w);
  _mm_storeu_ps(pending[0].out, q.x);
  _mm_storeu_ps(pending[1].out, q.y);
  _mm_storeu_ps(pending[2].out, q.z);
  _mm_storeu_ps(pending[3].out, q.w);
}
#endif

}  // namespace

bool TrackSampler::SimdAvailable() {
#ifdef WALKER_TRACK_EVALUATOR_SSE2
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
  Bind(clip, Span<const uint32_t>());
  everyTrack_ = true;
}

void TrackSampler::Bind(const AnimationData* clip, Span<const uint32_t> tracks) {
  clip_ = clip;
  order_ = tracks;
  everyTrack_ = false;
  cursors_.assign(clip ? clip->tracks.size() : 0, 0u);
  decoded_.assign(clip ? DecodedSlots(*clip) : 0, DecodedKeys{});
}

void TrackSampler::RotationQueue::Push(const uint16_t* w, const glm::vec4* r, glm::vec4* o) {
  words[count] = w;
  ranges[count] = r;
  out[count] = o;
  if (++count == 4) Flush();
}

void TrackSampler::RotationQueue::Flush() {
  if (count == 0) return;
  // A short batch repeats its first key: the same value lands twice in the same place.
  for (int i = count; i < 4; ++i) {
    words[i] = words[0];
    ranges[i] = ranges[0];
    out[i] = out[0];
  }
  DecodeRotations4(words, ranges, out);
  count = 0;
}

void TrackSampler::DecodeCurrentKeys(const AnimationTrack& track, DecodedKeys& d,
                                     uint32_t key) const {
  const uint16_t* words = clip_->Words(track);
  const glm::vec4* ranges = clip_->Ranges(track);
  const uint32_t last = track.keyCount - 1;
  for (uint32_t k = 0; k < 2; ++k) {
    const uint16_t* at = words + size_t(std::min(key + k, last)) * kValueWords;
    d.value[k] = track.target == TrackTarget::kRotation ? DecodeRotation(at, ranges)
                                                        : DecodeWords(at, ranges, 3);
  }
}

void TrackSampler::Sample(float time, BoneTransform* pose, size_t boneCount) {
  if (clip_ == nullptr) return;
  const std::vector<AnimationTrack>& tracks = clip_->tracks;
#ifdef WALKER_TRACK_EVALUATOR_SSE2
  const bool batch = simd_;
#else
  const bool batch = false;
  static_cast<void>(batch);
#endif
  PendingBlend rotations[4], vectors[4];
  int rotationCount = 0, vectorCount = 0;
  RotationQueue decodes;
  const bool everyTrack = everyTrack_;
  const uint32_t* order = order_.data();
  const size_t evaluated = everyTrack ? tracks.size() : order_.size();
  for (size_t n = 0; n < evaluated; ++n) {
    const size_t i = everyTrack ? n : order[n];
    const AnimationTrack& track = tracks[i];
    const uint32_t count = track.keyCount;
    if (count == 0 || track.bone >= boneCount) continue;
    const float* times = clip_->Times(track);

    // The common case, inline: time is still inside the cursor's key interval.
    uint32_t key = cursors_[i];
    if (key + 1 < count && time >= times[key + 1]) {
      // Past the interval: one key forward, the usual move playing forward, is taken here.
      key = key + 2 >= count || time < times[key + 2] ? key + 1 : FindKey(times, count, time, key);
      cursors_[i] = key;
    } else if (key >= count || time < times[key]) {
      key = FindKey(times, count, time, key);
      cursors_[i] = key;
    }

    glm::vec4 value;
    const bool cubic = track.interpolation == Interpolation::kCubicSpline;
    const uint32_t stride = cubic ? 3 : 1;
    const uint32_t valueOffset = cubic ? 1 : 0;  // skip the in-tangent
    // The values from key `key` on: a float track's own, or a quantised Step or Linear track's
    // two current keys, decoded when its cursor moved (then `at` is 0). A quantised cubic track
    // (no shared asset has one) decodes its segment from the clip each time.
    const glm::vec4* values;
    uint32_t at = key;
    if (!track.Quantised()) {
      values = clip_->Values(track);
    } else if (!cubic) {
      DecodedKeys& decoded = decoded_[track.firstRange / 2];
      if (decoded.key != key) {
        if (decoded.key != kNoKey && decoded.key + 1 == key) {
          // Playing forward: the two keys needed now were decoded a move ago.
          decoded.value[0] = decoded.value[1];
          decoded.value[1] = decoded.value[2];
        } else {
          DecodeCurrentKeys(track, decoded, key);
        }
        // The key after them is only needed at the next move, so a rotation waits for three
        // more of its kind.
        const uint16_t* next =
            clip_->Words(track) + size_t(std::min(key + 2, count - 1)) * kValueWords;
        const glm::vec4* ranges = clip_->Ranges(track);
        if (track.target == TrackTarget::kRotation) {
          decodes.Push(next, ranges, &decoded.value[2]);
        } else {
          decoded.value[2] = DecodeWords(next, ranges, 3);
        }
        decoded.key = key;
      }
      values = decoded.value;
      at = 0;
    } else {
      SetChannel(pose[track.bone], track.target,
                 key + 1 >= count || time <= times[key] ? HeldKey(*clip_, track, key)
                                                        : SampleSegment(*clip_, track, key, time));
      continue;
    }
    if (key + 1 >= count || time <= times[key] || track.interpolation == Interpolation::kStep) {
      value = values[at * stride + valueOffset];
    } else {
      const float interval = times[key + 1] - times[key];
      const float offset = time - times[key];
#ifdef WALKER_TRACK_EVALUATOR_SSE2
      if (batch && !cubic) {
        BoneTransform& bone = pose[track.bone];
        if (track.target == TrackTarget::kRotation) {
          rotations[rotationCount++] = {&values[at], &values[at + 1], offset, interval,
                                        &bone.rotation.x};
          if (rotationCount == 4) {
            BlendRotations4(rotations);
            rotationCount = 0;
          }
        } else {
          float* out =
              track.target == TrackTarget::kTranslation ? &bone.translation.x : &bone.scale.x;
          vectors[vectorCount++] = {&values[at], &values[at + 1], offset, interval, out};
          if (vectorCount == 4) {
            LerpVectors4(vectors);
            vectorCount = 0;
          }
        }
        continue;
      }
#endif
      const float t = interval > 0.0f ? offset / interval : 0.0f;
      value = EvaluateSegment(track, values, at, interval, t);
    }

    SetChannel(pose[track.bone], track.target, value);
  }
  decodes.Flush();
  // What is left over from the groups of four, one at a time.
  for (int i = 0; i < rotationCount; ++i) {
    const glm::vec4 q = BlendRotation(*rotations[i].a, *rotations[i].b, rotations[i].T());
    std::memcpy(rotations[i].out, &q, sizeof(q));
  }
  for (int i = 0; i < vectorCount; ++i) {
    const glm::vec4 v =
        BlendKeys(TrackTarget::kTranslation, *vectors[i].a, *vectors[i].b, vectors[i].T());
    std::memcpy(vectors[i].out, &v, 3 * sizeof(float));
  }
}

}  // namespace engine
