// The pipeline's one influence reduction: the four largest weights of a vertex, in order, scaled to
// sum to 1, whichever importer produced them.
#include <gtest/gtest.h>

#include <limits>
#include <utility>
#include <vector>

#include "tools/pipeline/influence_reduction.h"

namespace {

using Influences = std::vector<std::pair<float, uint32_t>>;

TEST(InfluenceReduction, KeepsTheFourLargestLargestFirstAndNormalises) {
  Influences influences = {{0.05f, 7}, {0.4f, 1}, {0.1f, 3}, {0.2f, 2}, {0.15f, 9}, {0.1f, 4}};
  const pipeline::ReducedInfluences reduced = pipeline::ReduceInfluences(influences);
  EXPECT_TRUE(reduced.truncated);
  ASSERT_EQ(reduced.count, 4u);
  // 0.1 (joint 3) comes before 0.1 (joint 4) in the source, so it is the one kept.
  EXPECT_EQ(reduced.joints, glm::uvec4(1, 2, 9, 3));
  const float sum = 0.4f + 0.2f + 0.15f + 0.1f;
  EXPECT_FLOAT_EQ(reduced.weights[0], 0.4f / sum);
  EXPECT_FLOAT_EQ(reduced.weights[1], 0.2f / sum);
  EXPECT_FLOAT_EQ(reduced.weights[2], 0.15f / sum);
  EXPECT_FLOAT_EQ(reduced.weights[3], 0.1f / sum);
  EXPECT_NEAR(reduced.weights[0] + reduced.weights[1] + reduced.weights[2] + reduced.weights[3],
              1.0f, 1e-6f);
}

TEST(InfluenceReduction, FewerThanFourAreKeptWhole) {
  Influences influences = {{1.0f, 5}, {3.0f, 6}};
  const pipeline::ReducedInfluences reduced = pipeline::ReduceInfluences(influences);
  EXPECT_FALSE(reduced.truncated);
  ASSERT_EQ(reduced.count, 2u);
  EXPECT_EQ(reduced.joints, glm::uvec4(6, 5, 0, 0));
  EXPECT_EQ(reduced.weights, glm::vec4(0.75f, 0.25f, 0.0f, 0.0f));
}

TEST(InfluenceReduction, NothingWeightedGivesNoInfluences) {
  Influences none;
  EXPECT_EQ(pipeline::ReduceInfluences(none).count, 0u);
  Influences zero = {{0.0f, 2}};
  const pipeline::ReducedInfluences reduced = pipeline::ReduceInfluences(zero);
  EXPECT_EQ(reduced.count, 0u);
  EXPECT_EQ(reduced.weights, glm::vec4(0.0f));
}

TEST(InfluenceReduction, WeightsWhoseSumOverflowsKeepTheirProportions) {
  Influences huge = {{3e38f, 1}, {1.5e38f, 2}, {3e38f, 3}};
  const pipeline::ReducedInfluences reduced = pipeline::ReduceInfluences(huge);
  ASSERT_EQ(reduced.count, 3u);
  EXPECT_EQ(reduced.joints, glm::uvec4(1, 3, 2, 0));
  EXPECT_FLOAT_EQ(reduced.weights[0], 0.4f);
  EXPECT_FLOAT_EQ(reduced.weights[1], 0.4f);
  EXPECT_FLOAT_EQ(reduced.weights[2], 0.2f);
  // A joint whose merged weights overflowed to infinity shares the vertex with its equals only.
  const float inf = std::numeric_limits<float>::infinity();
  Influences merged = {{2.0f, 4}, {inf, 5}, {inf, 6}};
  const pipeline::ReducedInfluences split = pipeline::ReduceInfluences(merged);
  ASSERT_EQ(split.count, 3u);
  EXPECT_EQ(split.joints, glm::uvec4(5, 6, 4, 0));
  EXPECT_EQ(split.weights, glm::vec4(0.5f, 0.5f, 0.0f, 0.0f));
}

}  // namespace
