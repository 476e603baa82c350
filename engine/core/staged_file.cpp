#include "engine/core/staged_file.h"

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace engine {

StagedFile::~StagedFile() {
  if (!file_) return;
  std::fclose(file_);
  std::remove(temporary_.c_str());
}

void StagedFile::Open(const std::string& path, const char* what) {
  if (file_) Close();
  path_ = path;
  temporary_ = path + ".tmp";
  what_ = what;
  file_ = std::fopen(temporary_.c_str(), "w");
  if (!file_) {
    throw std::runtime_error(path + ": cannot write the " + what + ": " + std::strerror(errno));
  }
}

void StagedFile::Close() {
  if (!file_) return;
  const bool failed = std::ferror(file_) != 0;
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  if (failed || !closed || std::rename(temporary_.c_str(), path_.c_str()) != 0) {
    const int error = errno;
    std::remove(temporary_.c_str());
    throw std::runtime_error(path_ + ": cannot write the " + what_ + ": " + std::strerror(error));
  }
}

}  // namespace engine
