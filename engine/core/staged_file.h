#pragma once
// Staged files: everything the engine and its tools write (compiled content, screenshots, stats,
// traces, input records) goes into a temporary beside its target and is renamed over it only when
// complete, so a failed or interrupted write never leaves a half-written file and never destroys an
// earlier good one.
//
// WriteFileAtomically writes a buffer that is ready in memory in one go. StagedFile is the streamed
// form: the stdio stream plus the target and temporary paths; writing through Stream() goes into
// stdio's buffer and does not allocate, so per-step writers (traces, input records) can use it.

#include <cstddef>
#include <cstdio>
#include <string>

namespace engine {

// Writes `size` bytes to `path` through a temporary in the same folder (flushed to disk before the
// rename). The folder must exist. Throws std::runtime_error "PATH: problem: reason".
void WriteFileAtomically(const std::string& path, const void* bytes, size_t size);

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
