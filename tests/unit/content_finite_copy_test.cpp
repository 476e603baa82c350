// The fused copy-and-check helpers: exact copies, and every non-finite word found wherever it sits
// in the run (vector body or tail).
#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <vector>

#include "engine/content/finite_copy.h"

namespace {

std::vector<uint8_t> Bytes(const std::vector<float>& floats) {
  std::vector<uint8_t> bytes(floats.size() * 4);
  if (!floats.empty()) std::memcpy(bytes.data(), floats.data(), bytes.size());
  return bytes;
}

TEST(FiniteCopy, CopiesWordsAndFindsEveryBadPosition) {
  const float bad[] = {std::numeric_limits<float>::quiet_NaN(),
                       std::numeric_limits<float>::infinity(),
                       -std::numeric_limits<float>::infinity()};
  for (size_t count = 1; count < 40; ++count) {
    std::vector<float> floats(count);
    for (size_t i = 0; i < count; ++i) floats[i] = 0.5f * float(i) - 3.0f;
    std::vector<float> out(count, 7.0f);
    ASSERT_TRUE(engine::CopyFiniteWords(out.data(), Bytes(floats).data(), count));
    EXPECT_EQ(out, floats);
    for (size_t at = 0; at < count; ++at) {
      for (float b : bad) {
        std::vector<float> poisoned = floats;
        poisoned[at] = b;
        EXPECT_FALSE(engine::CopyFiniteWords(out.data(), Bytes(poisoned).data(), count))
            << "count " << count << " at " << at;
      }
    }
  }
  EXPECT_TRUE(engine::CopyFiniteWords(nullptr, nullptr, 0));
}

TEST(FiniteCopy, Vec3sWidenWithZeroWAndFindBadComponents) {
  for (size_t count = 1; count < 20; ++count) {
    std::vector<float> floats(count * 3);
    for (size_t i = 0; i < floats.size(); ++i) floats[i] = float(i) + 0.25f;
    std::vector<glm::vec4> out(count, glm::vec4(9.0f));
    ASSERT_TRUE(engine::CopyFiniteVec3s(out.data(), Bytes(floats).data(), count));
    for (size_t v = 0; v < count; ++v) {
      EXPECT_EQ(out[v], glm::vec4(floats[3 * v], floats[3 * v + 1], floats[3 * v + 2], 0.0f));
    }
    for (size_t at = 0; at < floats.size(); ++at) {
      std::vector<float> poisoned = floats;
      poisoned[at] = std::numeric_limits<float>::quiet_NaN();
      EXPECT_FALSE(engine::CopyFiniteVec3s(out.data(), Bytes(poisoned).data(), count))
          << "count " << count << " at " << at;
    }
  }
}

}  // namespace
