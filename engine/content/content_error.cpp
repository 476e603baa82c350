#include "engine/content/content_error.h"

namespace engine {
namespace {

std::string Describe(const std::string& file, const std::string& problem, uint64_t offset) {
  std::string text = file + ": " + problem;
  if (offset != ContentError::kNoOffset) text += " (at byte " + std::to_string(offset) + ")";
  return text;
}

}  // namespace

ContentError::ContentError(std::string file, std::string problem, uint64_t offset)
    : std::runtime_error(Describe(file, problem, offset)),
      file_(std::move(file)),
      problem_(std::move(problem)),
      offset_(offset) {}

}  // namespace engine
