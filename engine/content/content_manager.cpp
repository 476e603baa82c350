#include "engine/content/content_manager.h"

#include <vector>

namespace engine {

ContentManager::ContentManager(std::string rootDirectory) : root_(std::move(rootDirectory)) {
  while (root_.size() > 1 && (root_.back() == '/' || root_.back() == '\\')) root_.pop_back();
}

std::string ContentManager::NormalizeName(std::string_view name, std::string_view extension) {
  std::string slashed(name);
  for (char& c : slashed) {
    if (c == '\\') c = '/';
  }
  // Rebuild from segments, dropping empty and "." segments.
  std::string result;
  size_t start = 0;
  while (start <= slashed.size()) {
    size_t end = slashed.find('/', start);
    if (end == std::string::npos) end = slashed.size();
    std::string_view segment(slashed.data() + start, end - start);
    if (!segment.empty() && segment != ".") {
      if (!result.empty()) result += '/';
      result += segment;
    }
    start = end + 1;
  }
  if (result.size() > extension.size() &&
      result.compare(result.size() - extension.size(), extension.size(), extension) == 0) {
    result.resize(result.size() - extension.size());
  }
  if (result.empty()) throw ContentError(std::string(name), "empty content name");
  return result;
}

std::string ContentManager::PathOf(const std::string& key, const char* extension) const {
  if (root_.empty()) return key + extension;
  return root_ + "/" + key + extension;
}

}  // namespace engine
