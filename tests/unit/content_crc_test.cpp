// The fast section checksum gives exactly zlib's crc32 for every length and alignment.
#include <gtest/gtest.h>
#include <zlib.h>

#include <random>
#include <vector>

#include "engine/content/crc32.h"

namespace {

TEST(ContentCrc, MatchesZlibForAllLengthsAndAlignments) {
  std::mt19937 random(1234);
  std::vector<uint8_t> bytes(70000);
  for (uint8_t& b : bytes) b = uint8_t(random());
  for (size_t offset = 0; offset < 16; ++offset) {
    for (size_t size = 0; size < 1200; size += (size < 300 ? 1 : 37)) {
      ASSERT_EQ(engine::Crc32(bytes.data() + offset, size),
                uint32_t(crc32(0L, bytes.data() + offset, uInt(size))))
          << "offset " << offset << " size " << size;
    }
  }
  EXPECT_EQ(engine::Crc32(bytes.data() + 3, 69990), uint32_t(crc32(0L, bytes.data() + 3, 69990)));
}

TEST(ContentCrc, KnownValue) {
  const char* text = "123456789";
  EXPECT_EQ(engine::Crc32(reinterpret_cast<const uint8_t*>(text), 9), 0xCBF43926u);
  std::vector<uint8_t> zeros(4096, 0);
  EXPECT_EQ(engine::Crc32(zeros.data(), zeros.size()), uint32_t(crc32(0L, zeros.data(), 4096)));
}

}  // namespace
