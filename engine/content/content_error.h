#pragma once
// ContentError: the one exception type for content that cannot be built or loaded.
//
// It carries the file it is about, the problem in words and, for compiled files, the byte offset
// where the reader found the problem (kNoOffset when the problem has no single position, e.g. a
// missing file or a glTF-level error). what() joins them into one line for users.

#include <cstdint>
#include <stdexcept>
#include <string>

namespace engine {

class ContentError : public std::runtime_error {
 public:
  static constexpr uint64_t kNoOffset = UINT64_MAX;

  ContentError(std::string file, std::string problem, uint64_t offset = kNoOffset);

  const std::string& File() const { return file_; }
  const std::string& Problem() const { return problem_; }
  uint64_t Offset() const { return offset_; }
  bool HasOffset() const { return offset_ != kNoOffset; }

 private:
  std::string file_;
  std::string problem_;
  uint64_t offset_;
};

}  // namespace engine
