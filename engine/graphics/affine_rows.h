#pragma once
// Affine rows: the GPU layout of a bone palette (and of the crowd's world matrices). An affine
// transform's last row is always (0, 0, 0, 1), so only its top three rows go to the GPU, as three
// RGBA32F texels per matrix: texel 3 * i + r is row r of matrix i, (m[0][r], m[1][r], m[2][r],
// m[3][r]) in glm's column-major indexing. A skinning vertex stage then fetches three texels per
// bone instead of four and transforms a point p with three dot products, row . (p, 1).
//
// The conversion is a plain loop over caller-owned arrays, so an effect can run it once per upload
// into a buffer it allocated up front. A projective last row would be dropped: palettes and worlds
// passed to the skinning effects must be affine, which every TRS-built transform is.

#include <cstddef>

#include <glm/glm.hpp>

namespace engine {

constexpr size_t kAffineRowsPerMatrix = 3;

// Writes kAffineRowsPerMatrix * count rows of `matrices` to `rows`.
inline void ToAffineRows(const glm::mat4* matrices, size_t count, glm::vec4* rows) {
  for (size_t i = 0; i < count; ++i) {
    const glm::mat4& m = matrices[i];
    glm::vec4* out = rows + kAffineRowsPerMatrix * i;
    out[0] = glm::vec4(m[0][0], m[1][0], m[2][0], m[3][0]);
    out[1] = glm::vec4(m[0][1], m[1][1], m[2][1], m[3][1]);
    out[2] = glm::vec4(m[0][2], m[1][2], m[2][2], m[3][2]);
  }
}

}  // namespace engine
