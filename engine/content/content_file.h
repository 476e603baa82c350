#pragma once
// ContentFile: the checked container view of one compiled content file (see content_format.h).
//
// OpenContentFile() validates the header (magic, format version, byte order, content type and
// version) and every section header, length and crc32, and returns views into the caller's bytes:
// the file's bytes must outlive the result. Find() returns the one section with a tag, or fails.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "engine/content/byte_reader.h"

namespace engine {

struct ContentSection {
  uint32_t tag = 0;
  uint16_t version = 0;
  uint64_t offset = 0;  // of the payload, within the file
  const uint8_t* data = nullptr;
  size_t size = 0;
};

struct ContentFile {
  const std::string* file = nullptr;
  uint32_t contentType = 0;
  uint16_t contentVersion = 0;
  std::vector<ContentSection> sections;

  // The section with `tag`; fails if it is missing. `version` must match the reader's.
  ByteReader Section(uint32_t tag, uint16_t version) const;
};

ContentFile OpenContentFile(const uint8_t* data, size_t size, const std::string& file,
                            uint32_t expectedType, uint16_t expectedVersion);

std::string TagName(uint32_t tag);

// Reads a whole file into memory, refusing files over content_format::kMaxFileSize.
std::vector<uint8_t> ReadFileBytes(const std::string& path);

// A read-only view of a whole file: memory-mapped where the platform allows (no copy, no zero
// fill), otherwise read into memory. Same size limit and errors as ReadFileBytes().
class FileView {
 public:
  explicit FileView(const std::string& path);
  ~FileView();
  FileView(const FileView&) = delete;
  FileView& operator=(const FileView&) = delete;

  const uint8_t* Data() const { return data_; }
  size_t Size() const { return size_; }

 private:
  const uint8_t* data_ = nullptr;
  size_t size_ = 0;
  bool mapped_ = false;
  std::vector<uint8_t> fallback_;
};

}  // namespace engine
