#include "engine/content/byte_reader.h"

#include <cmath>

#include "engine/content/content_format.h"

namespace engine {

const uint8_t* ByteReader::Take(size_t bytes, const char* what) {
  if (bytes > Remaining()) {
    Fail(std::string("truncated: ") + what + " needs " + std::to_string(bytes) + " bytes, " +
         std::to_string(Remaining()) + " left");
  }
  const uint8_t* p = data_ + pos_;
  pos_ += bytes;
  return p;
}

float ByteReader::FiniteF32(const char* what) {
  uint64_t at = Offset();
  float value = F32(what);
  if (!std::isfinite(value)) FailAt(at, std::string(what) + " is not a finite number");
  return value;
}

glm::vec3 ByteReader::FiniteVec3(const char* what) {
  glm::vec3 v;
  for (int i = 0; i < 3; ++i) v[i] = FiniteF32(what);
  return v;
}

glm::vec4 ByteReader::FiniteVec4(const char* what) {
  glm::vec4 v;
  for (int i = 0; i < 4; ++i) v[i] = FiniteF32(what);
  return v;
}

std::string ByteReader::String(const char* what) {
  uint64_t at = Offset();
  uint32_t length = U32(what);
  if (length > content_format::kMaxStringLength) {
    FailAt(at, std::string(what) + " length " + std::to_string(length) + " is over the limit");
  }
  const uint8_t* p = Take(length, what);
  return std::string(reinterpret_cast<const char*>(p), length);
}

uint32_t ByteReader::Count(const char* what, uint32_t limit, size_t minItemBytes) {
  uint64_t at = Offset();
  uint32_t count = U32(what);
  if (count > limit) {
    FailAt(at, std::string(what) + " " + std::to_string(count) + " is over the limit of " +
                   std::to_string(limit));
  }
  if (minItemBytes != 0 && uint64_t(count) * minItemBytes > Remaining()) {
    FailAt(at, std::string(what) + " " + std::to_string(count) + " needs more bytes than the " +
                   std::to_string(Remaining()) + " left");
  }
  return count;
}

void ByteReader::ExpectEnd(const char* what) const {
  if (Remaining() != 0) {
    Fail(std::to_string(Remaining()) + " unexpected bytes at the end of " + what);
  }
}

void ByteReader::FailAt(uint64_t offset, const std::string& problem) const {
  throw ContentError(*file_, problem, offset);
}

}  // namespace engine
