// The vertex encodings of the mesh section (vertex_quantization.h) on their own: each within the
// bound the format promises, over many random values, and the edge cases.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <random>

#include "content_test_model.h"
#include "engine/content/vertex_quantization.h"

namespace {

namespace vq = engine::vertex_quantization;

TEST(VertexQuantization, OctahedralNormalsStayWithinTheirAngle) {
  std::mt19937 random(17);
  std::normal_distribution<float> normal;
  float worst = 0.0f;
  for (int i = 0; i < 200000; ++i) {
    const glm::vec3 n = glm::normalize(glm::vec3(normal(random), normal(random), normal(random)));
    int16_t code[2];
    vq::EncodeOctahedral(n, code);
    worst = std::max(worst, content_test::NormalAngle(n, vq::DecodeOctahedral(code[0], code[1])));
  }
  // The axes and the octahedron's edges, where the fold changes sides.
  for (const glm::vec3& n : {glm::vec3(0, 0, 1), glm::vec3(0, 0, -1), glm::vec3(1, 0, 0),
                             glm::vec3(-1, 0, 0), glm::vec3(0, -1, 0), glm::vec3(1, 1, 0)}) {
    int16_t code[2];
    vq::EncodeOctahedral(n, code);
    EXPECT_LE(content_test::NormalAngle(n, vq::DecodeOctahedral(code[0], code[1])),
              content_test::kNormalAngleBound);
  }
  EXPECT_LE(worst, content_test::kNormalAngleBound);
  std::printf("worst normal angle over 200000 random normals: %.5f degrees\n", worst * 57.29578f);
  // Every code decodes to a unit vector, the extremes included; a zero normal stores +z.
  for (int16_t x : {int16_t(-32768), int16_t(-32767), int16_t(0), int16_t(32767)}) {
    for (int16_t y : {int16_t(-32768), int16_t(0), int16_t(32767)}) {
      EXPECT_NEAR(glm::length(vq::DecodeOctahedral(x, y)), 1.0f, 1e-6f);
    }
  }
  int16_t code[2];
  vq::EncodeOctahedral(glm::vec3(0.0f), code);
  EXPECT_EQ(vq::DecodeOctahedral(code[0], code[1]), glm::vec3(0, 0, 1));
}

// The reader decodes normals in fours: every lane gives DecodeOctahedral's bits, for codes over
// the whole square (its edges, the axes and the folded lower half included).
TEST(VertexQuantization, FourNormalsDecodeToTheBitsOfOne) {
  std::vector<int16_t> codes = {-32768, -32767, -32766, -1, 0, 1, 16383, 16384, 32766, 32767};
  for (int c = -32768; c <= 32767; c += 97) codes.push_back(int16_t(c));
  std::mt19937 random(7);
  size_t checked = 0;
  for (size_t a = 0; a < codes.size(); ++a) {
    for (size_t b = 0; b < codes.size(); b += 4) {
      int16_t x[4], y[4];
      for (int k = 0; k < 4; ++k) {
        x[k] = codes[a];
        y[k] = k == 0 ? codes[b] : int16_t(random());
      }
      glm::vec3 four[4];
      engine::vertex_quantization::DecodeOctahedral4(x, y, four);
      for (int k = 0; k < 4; ++k) {
        const glm::vec3 one = engine::vertex_quantization::DecodeOctahedral(x[k], y[k]);
        ASSERT_EQ(std::memcmp(&one, &four[k], sizeof(one)), 0)
            << x[k] << ", " << y[k] << ": " << one.x << " " << one.y << " " << one.z << " against "
            << four[k].x << " " << four[k].y << " " << four[k].z;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 100000u);
}

TEST(VertexQuantization, WeightsSumToOneWithinACode) {
  std::mt19937 random(5);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  for (int i = 0; i < 100000; ++i) {
    glm::vec4 w(unit(random), unit(random), i % 3 ? unit(random) : 0.0f, i % 2 ? unit(random) : 0);
    w /= w.x + w.y + w.z + w.w;
    uint16_t codes[3];
    vq::EncodeWeights(w, codes);
    glm::vec4 back;
    ASSERT_TRUE(vq::DecodeWeights(codes, back));
    EXPECT_NEAR(back.x + back.y + back.z + back.w, 1.0f, 2e-7f);
    for (int c = 0; c < 4; ++c) ASSERT_LE(std::abs(back[c] - w[c]), content_test::kWeightBound);
  }
  // A single bone keeps weight 1 exactly; codes that sum past 65535 are refused.
  uint16_t codes[3];
  vq::EncodeWeights(glm::vec4(1, 0, 0, 0), codes);
  glm::vec4 back;
  ASSERT_TRUE(vq::DecodeWeights(codes, back));
  EXPECT_EQ(back, glm::vec4(1, 0, 0, 0));
  const uint16_t over[3] = {40000, 20000, 6000};
  EXPECT_FALSE(vq::DecodeWeights(over, back));
}

TEST(VertexQuantization, RangesKeepHalfAStep) {
  const float min = -2.5f, max = 7.25f;
  const float step = (max - min) / vq::kUnitCodes;
  std::mt19937 random(3);
  std::uniform_real_distribution<float> value(min, max);
  for (int i = 0; i < 100000; ++i) {
    const float v = value(random);
    EXPECT_LE(std::abs(vq::Decode(vq::Encode(v, min, step), min, step) - v), 0.5f * step + 1e-6f);
  }
  EXPECT_EQ(vq::Encode(min, min, step), 0);
  EXPECT_EQ(vq::Encode(max, min, step), 65535);
  EXPECT_EQ(vq::Encode(3.0f, 3.0f, 0.0f), 0);  // an empty axis
  EXPECT_EQ(vq::Decode(0, 3.0f, 0.0f), 3.0f);
}

}  // namespace
