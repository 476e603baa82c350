#include "engine/core/staged_file.h"

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include <unistd.h>

namespace engine {

void WriteFileAtomically(const std::string& path, const void* bytes, size_t size) {
  // The process id keeps two writers of one target (parallel tests, two tools) off each other's
  // temporary.
  const std::string temporary = path + ".tmp" + std::to_string(::getpid());
  std::FILE* file = std::fopen(temporary.c_str(), "wb");
  if (!file) throw std::runtime_error(path + ": cannot create file: " + std::strerror(errno));
  const bool written = std::fwrite(bytes, 1, size, file) == size;
  const bool flushed = std::fflush(file) == 0 && ::fsync(::fileno(file)) == 0;
  const bool closed = std::fclose(file) == 0;
  if (!written || !flushed || !closed) {
    const int error = errno;
    std::remove(temporary.c_str());
    throw std::runtime_error(path + ": write failed: " + std::strerror(error));
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    const int error = errno;
    std::remove(temporary.c_str());
    throw std::runtime_error(path + ": cannot replace file: " + std::strerror(error));
  }
}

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
