#pragma once
// StagedFile: a text file written through stdio into a temporary beside its target, and moved over
// the target only by Close(), so a run cut short never leaves a half-written file in its place.
//
// Layout: the stdio stream plus the target and temporary paths. Writing through Stream() goes into
// stdio's buffer and does not allocate, so per-step writers (traces, input records) can use it.

#include <cstdio>
#include <string>

namespace engine {

class StagedFile {
 public:
  StagedFile() = default;
  StagedFile(const StagedFile&) = delete;
  StagedFile& operator=(const StagedFile&) = delete;
  // Not closed means the run failed: the temporary is removed and the target is left as it was.
  ~StagedFile();

  // Throws std::runtime_error "PATH: cannot write the WHAT: reason" when it cannot be created.
  void Open(const std::string& path, const char* what);
  bool IsOpen() const { return file_ != nullptr; }
  std::FILE* Stream() const { return file_; }
  const std::string& Path() const { return path_; }
  // Finishes the file and moves it into place; throws as Open() does on a write error.
  void Close();

 private:
  std::FILE* file_ = nullptr;
  std::string path_, temporary_;
  const char* what_ = "file";
};

}  // namespace engine
