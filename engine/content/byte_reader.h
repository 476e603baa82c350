#pragma once
// ByteReader: a bounds-checked little-endian cursor over untrusted bytes.
//
// It holds a pointer/size view of the bytes, the position of that view within its file (so errors
// report absolute byte offsets) and the file name used in errors. Every read checks the remaining
// size first and throws ContentError naming the file, the problem and the offset; it never reads
// past the end. Take() hands out a checked run of bytes so that fixed-size records can be decoded
// in bulk without a check per field.

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

#include <glm/glm.hpp>

#include "engine/content/content_error.h"

namespace engine {

// Little-endian loads from a pointer the caller has already bounds-checked.
inline uint16_t LoadU16(const uint8_t* p) {
  return uint16_t(p[0] | p[1] << 8);
}
inline uint32_t LoadU32(const uint8_t* p) {
  return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;
}
inline float LoadF32(const uint8_t* p) {
  uint32_t bits = LoadU32(p);
  float value;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
constexpr bool kHostLittleEndian = true;
#else
constexpr bool kHostLittleEndian = false;
#endif

// Copies `count` little-endian 4-byte words (floats or u32) into host order.
inline void CopyWords(void* dst, const uint8_t* src, size_t count) {
  if (count == 0) return;  // an empty vector's data() may be null
  if (kHostLittleEndian) {
    std::memcpy(dst, src, count * 4);
  } else {
    uint32_t* out = static_cast<uint32_t*>(dst);
    for (size_t i = 0; i < count; ++i) out[i] = LoadU32(src + 4 * i);
  }
}

// True when none of `count` host-order floats is NaN or infinite (exponent bits all ones).
inline bool AllFinite(const float* values, size_t count) {
  uint32_t bad = 0;
  for (size_t i = 0; i < count; ++i) {
    uint32_t bits;
    std::memcpy(&bits, &values[i], 4);
    bad |= uint32_t((bits & 0x7F800000u) == 0x7F800000u);
  }
  return bad == 0;
}

class ByteReader {
 public:
  ByteReader(const uint8_t* data, size_t size, const std::string& file, uint64_t fileOffset = 0)
      : data_(data), size_(size), file_(&file), base_(fileOffset) {}

  size_t Remaining() const { return size_ - pos_; }
  uint64_t Offset() const { return base_ + pos_; }  // absolute offset within the file
  const std::string& File() const { return *file_; }

  const uint8_t* Take(size_t bytes, const char* what);
  uint8_t U8(const char* what) { return *Take(1, what); }
  uint16_t U16(const char* what) { return LoadU16(Take(2, what)); }
  uint32_t U32(const char* what) { return LoadU32(Take(4, what)); }
  int32_t I32(const char* what) { return int32_t(U32(what)); }
  float F32(const char* what) { return LoadF32(Take(4, what)); }
  float FiniteF32(const char* what);
  glm::vec3 FiniteVec3(const char* what);
  glm::vec4 FiniteVec4(const char* what);
  std::string String(const char* what);

  // Reads a u32 count and checks it against `limit` and against the bytes left, given that each
  // item takes at least `minItemBytes`; so the caller may reserve `count` items safely.
  uint32_t Count(const char* what, uint32_t limit, size_t minItemBytes);

  void ExpectEnd(const char* what) const;
  [[noreturn]] void Fail(const std::string& problem) const { FailAt(Offset(), problem); }
  [[noreturn]] void FailAt(uint64_t offset, const std::string& problem) const;

 private:
  const uint8_t* data_;
  size_t size_;
  size_t pos_ = 0;
  const std::string* file_;
  uint64_t base_;
};

}  // namespace engine
