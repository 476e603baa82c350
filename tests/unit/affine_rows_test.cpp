// Affine rows (engine/graphics/affine_rows.h): the three texels per matrix that the skinning
// shaders read transform points and directions exactly as the full matrix does, and the
// conversion writes exactly 3 * count rows.

#include <gtest/gtest.h>

#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "engine/graphics/affine_rows.h"

namespace {

// Varied TRS transforms: non-uniform scale, rotation about a tilted axis, translation.
std::vector<glm::mat4> TrsMatrices(size_t count) {
  std::vector<glm::mat4> matrices;
  for (size_t i = 0; i < count; ++i) {
    const float t = static_cast<float>(i);
    const glm::quat rotation =
        glm::angleAxis(0.7f * t - 1.3f, glm::normalize(glm::vec3(0.3f + t, 1.0f, -0.5f * t)));
    glm::mat4 m = glm::translate(glm::mat4(1.0f), glm::vec3(t, -2.0f * t, 0.5f + t));
    m = m * glm::mat4_cast(rotation);
    m = glm::scale(m, glm::vec3(1.0f + 0.1f * t, 0.5f + 0.2f * t, 2.0f - 0.15f * t));
    matrices.push_back(m);
  }
  return matrices;
}

TEST(AffineRows, RowsTransformLikeTheMatrix) {
  const std::vector<glm::mat4> matrices = TrsMatrices(9);
  std::vector<glm::vec4> rows(engine::kAffineRowsPerMatrix * matrices.size());
  engine::ToAffineRows(matrices.data(), matrices.size(), rows.data());
  const glm::vec3 point(0.4f, -1.7f, 2.3f), direction(-0.6f, 0.2f, 0.9f);
  for (size_t i = 0; i < matrices.size(); ++i) {
    const glm::vec4* r = rows.data() + engine::kAffineRowsPerMatrix * i;
    const glm::vec4 expectedPoint = matrices[i] * glm::vec4(point, 1.0f);
    const glm::vec3 expectedDirection = glm::mat3(matrices[i]) * direction;
    for (int axis = 0; axis < 3; ++axis) {
      EXPECT_NEAR(glm::dot(r[axis], glm::vec4(point, 1.0f)), expectedPoint[axis], 1e-4f)
          << "matrix " << i << " axis " << axis;
      EXPECT_NEAR(glm::dot(glm::vec3(r[axis]), direction), expectedDirection[axis], 1e-4f)
          << "matrix " << i << " axis " << axis;
    }
  }
}

TEST(AffineRows, RowsAreTheTopThreeRowsInOrder) {
  glm::mat4 m(0.0f);
  for (int column = 0; column < 4; ++column) {
    for (int row = 0; row < 4; ++row) m[column][row] = 10.0f * row + column;
  }
  glm::vec4 rows[3];
  engine::ToAffineRows(&m, 1, rows);
  for (int row = 0; row < 3; ++row) {
    EXPECT_EQ(rows[row], glm::vec4(10.0f * row, 10.0f * row + 1, 10.0f * row + 2, 10.0f * row + 3));
  }
}

TEST(AffineRows, WritesExactlyThreeRowsPerMatrix) {
  const std::vector<glm::mat4> matrices = TrsMatrices(4);
  const glm::vec4 sentinel(-123.0f);
  std::vector<glm::vec4> rows(engine::kAffineRowsPerMatrix * matrices.size() + 2, sentinel);
  engine::ToAffineRows(matrices.data(), matrices.size(), rows.data() + 1);
  EXPECT_EQ(rows.front(), sentinel);
  EXPECT_EQ(rows.back(), sentinel);
  for (size_t i = 1; i + 1 < rows.size(); ++i) EXPECT_NE(rows[i], sentinel) << "row " << i;
  engine::ToAffineRows(matrices.data(), 0, rows.data());  // nothing to write
  EXPECT_EQ(rows.front(), sentinel);
}

}  // namespace
