#pragma once
// Key quantisation: a track's key values as 16-bit words within the track's own ranges, the form
// compiled files and loaded clips keep; the sampler decodes a key when its cursor reaches it,
// and nothing holds a float copy of the clip. The encoder is the pipeline's
// (tools/pipeline/key_quantiser.h).
//
// Layout of a quantised track (KeyEncoding::kQuantised), per key in glTF order:
//   Step and Linear:  value
//   CubicSpline:      in-tangent, value, out-tangent
// A rotation value is smallest-three in 3 words (48 bits, little-endian word order): bit 47 the
// sign of the dropped component, bits 45-46 its index (the largest component), then the three
// kept components in increasing component order, 15 bits each (bits 30-44, 15-29, 0-14). A kept
// component is min + q * step with the track's per-component range, so a track that turns little
// keeps fine steps; the dropped one is sqrt(1 - sum of the kept squared), with its sign.
// Translation and scale values are 3 words, one per component, min + q * step. Tangents are not
// unit quaternions, so they are plain words too: 4 for a rotation tangent, 3 for a translation or
// scale tangent, with a range of their own shared by in- and out-tangents.
// The track's ranges are vec4 pairs (min, step; w = 0 for translation and scale): the values'
// pair, then for CubicSpline the tangents' pair.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>

#include <glm/glm.hpp>

#if defined(__SSE2__) || defined(_M_X64)
#include <emmintrin.h>
#define WALKER_KEY_QUANTISATION_SSE2 1
#endif

#include "engine/content/animation_track.h"

namespace engine {

constexpr uint32_t kRotationQuantumMax = 0x7FFF;  // 15-bit kept components
constexpr uint32_t kVectorQuantumMax = 0xFFFF;    // 16-bit components and tangents

constexpr size_t kValueWords = 3;
constexpr size_t TangentWords(TrackTarget target) {
  return target == TrackTarget::kRotation ? 4 : 3;
}
constexpr size_t QuantisedWordsPerKey(TrackTarget target, Interpolation interpolation) {
  return interpolation == Interpolation::kCubicSpline ? kValueWords + 2 * TangentWords(target)
                                                      : kValueWords;
}
constexpr size_t QuantisedRangeCount(Interpolation interpolation) {
  return interpolation == Interpolation::kCubicSpline ? 4 : 2;
}
// Components stored per range (rotation 4, translation and scale 3).
constexpr size_t RangeComponents(TrackTarget target) {
  return target == TrackTarget::kRotation ? 4 : 3;
}

// The kept components of a smallest-three rotation, per dropped index.
constexpr uint8_t kKeptComponents[4][3] = {{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}};

// The smallest-three layout's fields of one rotation value.
struct SmallestThree {
  uint32_t dropped;  // 0-3
  bool negative;     // the dropped component's sign
  uint32_t kept[3];  // 15-bit quanta
};
inline SmallestThree UnpackSmallestThree(const uint16_t* words) {
  const uint64_t bits = uint64_t(words[0]) | uint64_t(words[1]) << 16 | uint64_t(words[2]) << 32;
  return {uint32_t(bits >> 45) & 3u,
          (bits >> 47) != 0,
          {uint32_t(bits >> 30) & kRotationQuantumMax, uint32_t(bits >> 15) & kRotationQuantumMax,
           uint32_t(bits) & kRotationQuantumMax}};
}

// One rotation value; `range` is the track's values pair (min, step). Branch-free: the three
// quanta are spread over four lanes round the dropped one (which gets 0), each lane becomes
// min + q * step, and the dropped lane is rebuilt from the others' squares, summed pairwise. The
// scalar form, for builds without SSE2, does the same operations in the same order.
inline glm::vec4 DecodeRotation(const uint16_t* words, const glm::vec4* range) {
  const SmallestThree fields = UnpackSmallestThree(words);
  const uint32_t d = fields.dropped, k0 = fields.kept[0], k1 = fields.kept[1], k2 = fields.kept[2];
  const bool negative = fields.negative;
#ifdef WALKER_KEY_QUANTISATION_SSE2
  const __m128i kept = _mm_setr_epi32(int(k0), int(k1), int(k2), 0);
  const __m128i shifted = _mm_slli_si128(kept, 4);  // 0, k0, k1, k2
  const __m128i lanes = _mm_setr_epi32(0, 1, 2, 3);
  const __m128i dropped = _mm_set1_epi32(int(d));
  const __m128i q = _mm_or_si128(_mm_and_si128(_mm_cmpgt_epi32(dropped, lanes), kept),
                                 _mm_and_si128(_mm_cmplt_epi32(dropped, lanes), shifted));
  const __m128 isDropped = _mm_castsi128_ps(_mm_cmpeq_epi32(dropped, lanes));
  const __m128 v = _mm_andnot_ps(
      isDropped, _mm_add_ps(_mm_loadu_ps(&range[0].x),
                            _mm_mul_ps(_mm_cvtepi32_ps(q), _mm_loadu_ps(&range[1].x))));
  const __m128 squares = _mm_mul_ps(v, v);
  const __m128 pairs =
      _mm_add_ps(squares, _mm_shuffle_ps(squares, squares, _MM_SHUFFLE(2, 3, 0, 1)));
  const __m128 sum = _mm_add_ps(pairs, _mm_shuffle_ps(pairs, pairs, _MM_SHUFFLE(1, 0, 3, 2)));
  const __m128 rest = _mm_max_ps(_mm_sub_ps(_mm_set1_ps(1.0f), sum), _mm_setzero_ps());
  const __m128 rebuilt = _mm_xor_ps(_mm_sqrt_ps(rest), _mm_set1_ps(negative ? -0.0f : 0.0f));
  glm::vec4 out;
  _mm_storeu_ps(&out.x, _mm_or_ps(v, _mm_and_ps(isDropped, rebuilt)));
  return out;
#else
  const uint32_t spread[4] = {d == 0 ? 0 : k0, d == 1 ? 0 : (d == 0 ? k0 : k1),
                              d == 2 ? 0 : (d <= 1 ? k1 : k2), d == 3 ? 0 : k2};
  glm::vec4 v;
  for (int c = 0; c < 4; ++c)
    v[c] = uint32_t(c) == d ? 0.0f : range[0][c] + float(spread[c]) * range[1][c];
  const float sum = (v.x * v.x + v.y * v.y) + (v.z * v.z + v.w * v.w);
  const float rest = 1.0f - sum > 0.0f ? 1.0f - sum : 0.0f;
  const float rebuilt = std::sqrt(rest);
  v[int(d)] = negative ? -rebuilt : rebuilt;
  return v;
#endif
}

// One value of `components` plain words (a translation, scale or tangent); w = 0 unless 4.
inline glm::vec4 DecodeWords(const uint16_t* words, const glm::vec4* range, size_t components) {
#ifdef WALKER_KEY_QUANTISATION_SSE2
  if (components == 3) {
    // The three words widened to lanes (the fourth 0, and w's range is 0 too), lane by lane the
    // same min + q * step as below.
    uint32_t first;
    std::memcpy(&first, words, sizeof(first));
    const __m128i packed = _mm_insert_epi16(_mm_cvtsi32_si128(int(first)), words[2], 2);
    const __m128 q = _mm_cvtepi32_ps(_mm_unpacklo_epi16(packed, _mm_setzero_si128()));
    glm::vec4 out;
    _mm_storeu_ps(&out.x,
                  _mm_add_ps(_mm_loadu_ps(&range[0].x), _mm_mul_ps(q, _mm_loadu_ps(&range[1].x))));
    out.w = 0.0f;
    return out;
  }
#endif
  glm::vec4 v(range[0].x + float(words[0]) * range[1].x, range[0].y + float(words[1]) * range[1].y,
              range[0].z + float(words[2]) * range[1].z, 0.0f);
  if (components == 4) v.w = range[0].w + float(words[3]) * range[1].w;
  return v;
}

// Value `index` of a quantised track (the track's ValueCount() order); `words` and `ranges` are
// the track's own.
inline glm::vec4 DecodeQuantisedValue(const AnimationTrack& track, const uint16_t* words,
                                      const glm::vec4* ranges, size_t index) {
  if (track.interpolation != Interpolation::kCubicSpline) {
    return track.target == TrackTarget::kRotation ? DecodeRotation(words + index * 3, ranges)
                                                  : DecodeWords(words + index * 3, ranges, 3);
  }
  const size_t tangent = TangentWords(track.target);
  const size_t slot = index % 3;
  const uint16_t* key = words + (index / 3) * (kValueWords + 2 * tangent);
  if (slot == 1) {
    return track.target == TrackTarget::kRotation ? DecodeRotation(key + tangent, ranges)
                                                  : DecodeWords(key + tangent, ranges, 3);
  }
  return DecodeWords(key + (slot == 0 ? 0 : tangent + kValueWords), ranges + 2, tangent);
}

}  // namespace engine
