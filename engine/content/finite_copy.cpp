#include "engine/content/finite_copy.h"

#include <cstring>

#include "engine/content/byte_reader.h"

namespace engine {

// Where the toolchain can, each function is built twice, plain and for AVX2, and the loader picks
// the one the CPU runs; both loops are plain C++ that the compiler vectorises.
#if defined(__x86_64__) && defined(__GNUC__) && defined(__linux__)
#define WALKER_WIDE_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define WALKER_WIDE_CLONES
#endif

namespace {

constexpr uint32_t kExponent = 0x7F800000u;

WALKER_WIDE_CLONES bool CopyFiniteLittleEndian(uint32_t* out, const uint8_t* src, size_t count) {
  uint32_t bad = 0;
  for (size_t i = 0; i < count; ++i) {
    uint32_t word;
    std::memcpy(&word, src + 4 * i, 4);
    out[i] = word;
    bad |= uint32_t((word & kExponent) == kExponent);
  }
  return bad == 0;
}

WALKER_WIDE_CLONES bool CopyFiniteVec3sLittleEndian(float* out, const uint8_t* src, size_t count) {
  uint32_t bad = 0;
  for (size_t v = 0; v < count; ++v) {
    for (size_t c = 0; c < 3; ++c) {
      uint32_t word;
      std::memcpy(&word, src + 12 * v + 4 * c, 4);
      std::memcpy(&out[4 * v + c], &word, 4);
      bad |= uint32_t((word & kExponent) == kExponent);
    }
    out[4 * v + 3] = 0.0f;
  }
  return bad == 0;
}

}  // namespace

bool CopyFiniteWords(void* dst, const uint8_t* src, size_t count) {
  if (count == 0) return true;  // an empty vector's data() may be null
  if (kHostLittleEndian) return CopyFiniteLittleEndian(static_cast<uint32_t*>(dst), src, count);
  CopyWords(dst, src, count);
  return AllFinite(static_cast<const float*>(dst), count);
}

bool CopyFiniteVec3s(glm::vec4* dst, const uint8_t* src, size_t count) {
  if (count == 0) return true;
  if (kHostLittleEndian) return CopyFiniteVec3sLittleEndian(&dst[0].x, src, count);
  for (size_t v = 0; v < count; ++v) {
    CopyWords(&dst[v].x, src + 12 * v, 3);
    dst[v].w = 0.0f;
  }
  return AllFinite(&dst[0].x, count * 4);
}

}  // namespace engine
