#pragma once
// Vertex quantisation: how the mesh section (v2) stores a SkinnedVertex in a few integers, and how
// the reader turns them back into the float layout the GPU side uses. The one implementation of
// each encoding: the writer quantises with it and the reader dequantises with it, so both agree
// bit for bit.
//
// A record (little-endian, interleaved, RecordSize() bytes, always a multiple of 4 so that
// meshoptimizer's vertex codec takes it):
//   u16 x3 position, 0..65535 across the section's position range (min + code * step per axis);
//   i16 x2 normal, octahedral, snorm (any code decodes to a unit vector);
//   uv: u16 x2 across the section's UV range, or f32 x2 when that would lose too much (see
//       kMaxUvErrorTexels);
//   joints: u8 x4 for skeletons of up to 256 bones, else u16 x4;
//   u16 x3 weights w0..w2 in 1/65535 steps; w3 is what is left of 65535, so the four codes always
//       sum to 65535 (a record whose three codes sum past it is refused).

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <glm/glm.hpp>

#if defined(__SSE2__) || defined(_M_X64)
#include <emmintrin.h>
#define WALKER_VERTEX_QUANTIZATION_SSE2 1
#endif

namespace engine::vertex_quantization {

constexpr float kUnitCodes = 65535.0f;  // u16 codes per range, and per weight unit
constexpr float kSnormCodes = 32767.0f;
// UVs are stored as floats when 16 bits across their range would move a texel of the largest
// texture (times the largest UV tile) by more than this.
constexpr float kMaxUvErrorTexels = 0.05f;

enum UvEncoding : uint8_t { kUvQuantized = 0, kUvFloat = 1 };

constexpr size_t RecordSize(bool floatUvs, bool wideJoints) {
  return 6 + 4 + (floatUvs ? 8 : 4) + (wideJoints ? 8 : 4) + 6;
}

// The step between codes of a range; 0 for an empty axis, whose codes all decode to its min.
inline glm::vec3 StepOf(const glm::vec3& min, const glm::vec3& max) {
  return (max - min) / kUnitCodes;
}
inline glm::vec2 StepOf(const glm::vec2& min, const glm::vec2& max) {
  return (max - min) / kUnitCodes;
}

inline float Decode(uint16_t code, float min, float step) {
  return min + float(code) * step;
}

// The code whose decoded value is nearest `value` (clamped to the range).
inline uint16_t Encode(float value, float min, float step) {
  if (!(step > 0.0f)) return 0;
  float code = std::round((value - min) / step);
  code = std::clamp(code, 0.0f, kUnitCodes);
  // Rounding of the division can be one code off: take the neighbour that decodes closer.
  uint16_t best = uint16_t(code);
  float bestError = std::abs(Decode(best, min, step) - value);
  for (int d : {-1, 1}) {
    int c = int(best) + d;
    if (c < 0 || c > 65535) continue;
    float error = std::abs(Decode(uint16_t(c), min, step) - value);
    if (error < bestError) best = uint16_t(c), bestError = error;
  }
  return best;
}

inline glm::vec3 DecodeOctahedral(int16_t x, int16_t y) {
  // Multiplications by reciprocals: the reader decodes every vertex, and divisions are slow.
  constexpr float kPerCode = 1.0f / kSnormCodes;
  glm::vec3 n(std::max(float(x) * kPerCode, -1.0f), std::max(float(y) * kPerCode, -1.0f), 0.0f);
  n.z = 1.0f - std::abs(n.x) - std::abs(n.y);
  // The lower half folds back over the diagonals: x becomes sign(x) (1 - |y|), y likewise. Written
  // without a branch, as the sign of z varies from vertex to vertex and would be mispredicted.
  const float t = std::max(-n.z, 0.0f);
  n.x += n.x >= 0.0f ? -t : t;
  n.y += n.y >= 0.0f ? -t : t;
  return n * (1.0f / std::sqrt(glm::dot(n, n)));  // |n| >= 1/sqrt(3): never a division by zero
}

// Four normals at once, lane by lane the operations of DecodeOctahedral (so the same bits): the
// reader decodes a mesh's normals in fours, as the square root and division dominate a vertex.
inline void DecodeOctahedral4(const int16_t x[4], const int16_t y[4], glm::vec3 out[4]) {
#ifdef WALKER_VERTEX_QUANTIZATION_SSE2
  // _mm_max_ps(b, a) is std::max(a, b), down to which of two equal zeros comes back.
  const __m128 sign = _mm_set1_ps(-0.0f), zero = _mm_setzero_ps();
  const __m128 perCode = _mm_set1_ps(1.0f / kSnormCodes), minusOne = _mm_set1_ps(-1.0f);
  // The codes sign-extended to 32-bit lanes: each 16-bit code doubled, then shifted down.
  const __m128i xCodes = _mm_loadl_epi64(reinterpret_cast<const __m128i*>(x));
  const __m128i yCodes = _mm_loadl_epi64(reinterpret_cast<const __m128i*>(y));
  const __m128 xs = _mm_cvtepi32_ps(_mm_srai_epi32(_mm_unpacklo_epi16(xCodes, xCodes), 16));
  const __m128 ys = _mm_cvtepi32_ps(_mm_srai_epi32(_mm_unpacklo_epi16(yCodes, yCodes), 16));
  __m128 nx = _mm_max_ps(minusOne, _mm_mul_ps(xs, perCode));
  __m128 ny = _mm_max_ps(minusOne, _mm_mul_ps(ys, perCode));
  __m128 nz =
      _mm_sub_ps(_mm_sub_ps(_mm_set1_ps(1.0f), _mm_andnot_ps(sign, nx)), _mm_andnot_ps(sign, ny));
  const __m128 t = _mm_max_ps(zero, _mm_xor_ps(nz, sign));
  nx = _mm_add_ps(nx, _mm_xor_ps(t, _mm_and_ps(_mm_cmpge_ps(nx, zero), sign)));
  ny = _mm_add_ps(ny, _mm_xor_ps(t, _mm_and_ps(_mm_cmpge_ps(ny, zero), sign)));
  const __m128 dot =
      _mm_add_ps(_mm_add_ps(_mm_mul_ps(nx, nx), _mm_mul_ps(ny, ny)), _mm_mul_ps(nz, nz));
  const __m128 scale = _mm_div_ps(_mm_set1_ps(1.0f), _mm_sqrt_ps(dot));
  alignas(16) float lanes[3][4];
  _mm_store_ps(lanes[0], _mm_mul_ps(nx, scale));
  _mm_store_ps(lanes[1], _mm_mul_ps(ny, scale));
  _mm_store_ps(lanes[2], _mm_mul_ps(nz, scale));
  for (int i = 0; i < 4; ++i) out[i] = glm::vec3(lanes[0][i], lanes[1][i], lanes[2][i]);
#else
  for (int i = 0; i < 4; ++i) out[i] = DecodeOctahedral(x[i], y[i]);
#endif
}

// The octahedral code of a unit normal: of the four codes around the exact projection, the one
// that decodes closest (plain rounding loses about twice the angle).
inline void EncodeOctahedral(const glm::vec3& normal, int16_t out[2]) {
  out[0] = out[1] = 0;  // a zero normal (no direction) stores +z
  const float l1 = std::abs(normal.x) + std::abs(normal.y) + std::abs(normal.z);
  if (!(l1 > 0.0f)) return;
  glm::vec3 n = normal / l1;
  glm::vec2 p(n.x, n.y);
  if (n.z < 0.0f) {
    p = glm::vec2((1.0f - std::abs(n.y)) * (n.x >= 0.0f ? 1.0f : -1.0f),
                  (1.0f - std::abs(n.x)) * (n.y >= 0.0f ? 1.0f : -1.0f));
  }
  const glm::vec3 unit = glm::normalize(normal);
  float best = -2.0f;
  for (int i = 0; i < 4; ++i) {
    const float cx = (i & 1) ? std::ceil(p.x * kSnormCodes) : std::floor(p.x * kSnormCodes);
    const float cy = (i & 2) ? std::ceil(p.y * kSnormCodes) : std::floor(p.y * kSnormCodes);
    const int16_t qx = int16_t(std::clamp(cx, -kSnormCodes, kSnormCodes));
    const int16_t qy = int16_t(std::clamp(cy, -kSnormCodes, kSnormCodes));
    const float cosine = glm::dot(DecodeOctahedral(qx, qy), unit);
    if (cosine > best) best = cosine, out[0] = qx, out[1] = qy;
  }
}

// Codes of w0..w2 such that all four codes sum to 65535, each within one code of weight x 65535
// (largest remainders round up), so the decoded weights sum to 1.
inline void EncodeWeights(const glm::vec4& weights, uint16_t out[3]) {
  const float sum = weights.x + weights.y + weights.z + weights.w;
  float scaled[4];
  int codes[4];
  int total = 0;
  for (int i = 0; i < 4; ++i) {
    scaled[i] = sum > 0.0f ? std::max(weights[i], 0.0f) / sum * kUnitCodes : (i == 0 ? 65535 : 0);
    codes[i] = int(std::floor(scaled[i]));
    total += codes[i];
  }
  while (total < 65535) {
    int most = 0;
    for (int i = 1; i < 4; ++i) {
      if (scaled[i] - float(codes[i]) > scaled[most] - float(codes[most])) most = i;
    }
    ++codes[most];
    scaled[most] = float(codes[most]);  // its remainder is used up
    ++total;
  }
  for (int i = 0; i < 3; ++i) out[i] = uint16_t(codes[i]);
}

// False when the three codes sum past 65535 (no weight is left for w3).
inline bool DecodeWeights(const uint16_t codes[3], glm::vec4& weights) {
  const int rest = 65535 - int(codes[0]) - int(codes[1]) - int(codes[2]);
  if (rest < 0) return false;
  weights = glm::vec4(float(codes[0]), float(codes[1]), float(codes[2]), float(rest)) *
            (1.0f / kUnitCodes);
  return true;
}

}  // namespace engine::vertex_quantization
