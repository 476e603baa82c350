#pragma once
// AffineTransform: a 3x4 affine matrix, the runtime's form of bone matrices. An affine transform's
// last row is always (0, 0, 0, 1), so only the top three rows are stored, as three vec4 rows:
// rows[r] = (m[0][r], m[1][r], m[2][r], m[3][r]) in glm's column-major indexing, the layout the
// skinning shaders read (affine_rows.h), so an array of them is the palette texels as they are.
//
// A product needs 36 multiply-adds instead of a 4x4's 64, and rows suit SIMD: row r of a * b is
// a.x * b.row0 + a.y * b.row1 + a.z * b.row2 + (0, 0, 0, a.w). With SSE2 (every x86-64 CPU) that is
// three broadcasts, multiplies and adds per row; other targets use the same arithmetic in scalars.

#include <cstddef>

#include <glm/glm.hpp>

#if defined(__SSE2__) || defined(_M_X64)
#include <emmintrin.h>
#define WALKER_AFFINE_SSE2 1
#endif

#include "engine/content/bone_transform.h"

namespace engine {

struct alignas(16) AffineTransform {
  glm::vec4 rows[3];
};
static_assert(sizeof(AffineTransform) == 3 * sizeof(glm::vec4),
              "an array of AffineTransform is an array of palette rows");

// The rows of `count` consecutive transforms, kAffineRowsPerMatrix each, for an upload.
inline const glm::vec4* RowsOf(const AffineTransform* transforms) {
  return reinterpret_cast<const glm::vec4*>(transforms);
}

inline AffineTransform AffineIdentity() {
  return {{glm::vec4(1, 0, 0, 0), glm::vec4(0, 1, 0, 0), glm::vec4(0, 0, 1, 0)}};
}

// The top three rows of `m` (a projective last row is dropped).
inline AffineTransform ToAffine(const glm::mat4& m) {
  return {{glm::vec4(m[0][0], m[1][0], m[2][0], m[3][0]),
           glm::vec4(m[0][1], m[1][1], m[2][1], m[3][1]),
           glm::vec4(m[0][2], m[1][2], m[2][2], m[3][2])}};
}

inline glm::mat4 ToMat4(const AffineTransform& a) {
#ifdef WALKER_AFFINE_SSE2
  // The rows and (0, 0, 0, 1), transposed into glm's columns.
  __m128 c0 = _mm_load_ps(&a.rows[0].x), c1 = _mm_load_ps(&a.rows[1].x);
  __m128 c2 = _mm_load_ps(&a.rows[2].x), c3 = _mm_setr_ps(0.0f, 0.0f, 0.0f, 1.0f);
  _MM_TRANSPOSE4_PS(c0, c1, c2, c3);
  glm::mat4 m;
  _mm_storeu_ps(&m[0].x, c0);
  _mm_storeu_ps(&m[1].x, c1);
  _mm_storeu_ps(&m[2].x, c2);
  _mm_storeu_ps(&m[3].x, c3);
  return m;
#else
  const glm::vec4* r = a.rows;
  return glm::mat4(r[0].x, r[1].x, r[2].x, 0.0f, r[0].y, r[1].y, r[2].y, 0.0f, r[0].z, r[1].z,
                   r[2].z, 0.0f, r[0].w, r[1].w, r[2].w, 1.0f);
#endif
}

// T * R * S, the same products as BoneTransform::ToMatrix() (and glm::mat4_cast) in the same order.
inline AffineTransform ToAffine(const BoneTransform& pose) {
  const glm::vec4& q = pose.rotation;  // x, y, z, w
  const float xx = q.x * q.x, yy = q.y * q.y, zz = q.z * q.z;
  const float xy = q.x * q.y, xz = q.x * q.z, yz = q.y * q.z;
  const float wx = q.w * q.x, wy = q.w * q.y, wz = q.w * q.z;
  const glm::vec3& s = pose.scale;
  const glm::vec3& t = pose.translation;
  return {{glm::vec4((1.0f - 2.0f * (yy + zz)) * s.x, (2.0f * (xy - wz)) * s.y,
                     (2.0f * (xz + wy)) * s.z, t.x),
           glm::vec4((2.0f * (xy + wz)) * s.x, (1.0f - 2.0f * (xx + zz)) * s.y,
                     (2.0f * (yz - wx)) * s.z, t.y),
           glm::vec4((2.0f * (xz - wy)) * s.x, (2.0f * (yz + wx)) * s.y,
                     (1.0f - 2.0f * (xx + yy)) * s.z, t.z)}};
}

#ifdef WALKER_AFFINE_SSE2
namespace affine_detail {
inline __m128 Load(const glm::vec4& v) {
  return _mm_load_ps(&v.x);
}
// Row r of a * b, with a's row in `a` and b's rows in b0..b2.
inline __m128 Row(__m128 a, __m128 b0, __m128 b1, __m128 b2) {
  const __m128 w = _mm_and_ps(a, _mm_castsi128_ps(_mm_set_epi32(-1, 0, 0, 0)));
  const __m128 x = _mm_mul_ps(_mm_shuffle_ps(a, a, _MM_SHUFFLE(0, 0, 0, 0)), b0);
  const __m128 y = _mm_mul_ps(_mm_shuffle_ps(a, a, _MM_SHUFFLE(1, 1, 1, 1)), b1);
  const __m128 z = _mm_mul_ps(_mm_shuffle_ps(a, a, _MM_SHUFFLE(2, 2, 2, 2)), b2);
  return _mm_add_ps(_mm_add_ps(x, y), _mm_add_ps(z, w));
}
}  // namespace affine_detail
#endif

#ifdef WALKER_AFFINE_SSE2
// A transform's rows in registers, for passes that keep a result for the next product (a parent's
// model-space matrix for its first child) instead of reading it back from memory.
struct AffineRegisters {
  __m128 row[3];
};

inline AffineRegisters LoadRegisters(const AffineTransform& a) {
  return {{affine_detail::Load(a.rows[0]), affine_detail::Load(a.rows[1]),
           affine_detail::Load(a.rows[2])}};
}

inline void Store(const AffineRegisters& a, AffineTransform* out) {
  _mm_store_ps(&out->rows[0].x, a.row[0]);
  _mm_store_ps(&out->rows[1].x, a.row[1]);
  _mm_store_ps(&out->rows[2].x, a.row[2]);
}

// a * b, the same operations as Multiply.
inline AffineRegisters Multiply(const AffineRegisters& a, const AffineRegisters& b) {
  using affine_detail::Row;
  return {{Row(a.row[0], b.row[0], b.row[1], b.row[2]), Row(a.row[1], b.row[0], b.row[1], b.row[2]),
           Row(a.row[2], b.row[0], b.row[1], b.row[2])}};
}
#endif

// a * b in column-vector order: b applies first. `out` may alias a or b.
inline void Multiply(const AffineTransform& a, const AffineTransform& b, AffineTransform* out) {
#ifdef WALKER_AFFINE_SSE2
  Store(Multiply(LoadRegisters(a), LoadRegisters(b)), out);
#else
  AffineTransform result;
  for (int r = 0; r < 3; ++r) {
    const glm::vec4& row = a.rows[r];
    result.rows[r] = row.x * b.rows[0] + row.y * b.rows[1] + row.z * b.rows[2] +
                     glm::vec4(0.0f, 0.0f, 0.0f, row.w);
  }
  *out = result;
#endif
}

inline AffineTransform operator*(const AffineTransform& a, const AffineTransform& b) {
  AffineTransform out;
  Multiply(a, b, &out);
  return out;
}

// Writes the 4x4 form of `count` transforms (last rows 0, 0, 0, 1).
void ToMat4(const AffineTransform* affine, size_t count, glm::mat4* out);

}  // namespace engine
