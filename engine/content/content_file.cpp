#include "engine/content/content_file.h"

#include <cstdio>
#include <memory>

#if defined(__unix__) || defined(__APPLE__)
#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>
#define WALKER_HAVE_MMAP 1
#endif

#include "engine/content/crc32.h"

#include "engine/content/content_format.h"

namespace engine {

namespace cf = content_format;

std::string TagName(uint32_t tag) {
  std::string name;
  for (int i = 0; i < 4; ++i) {
    char c = char((tag >> (8 * i)) & 0xFF);
    name += (c >= 32 && c < 127) ? c : '?';
  }
  return name;
}

ContentFile OpenContentFile(const uint8_t* data, size_t size, const std::string& file,
                            uint32_t expectedType, uint16_t expectedVersion) {
  ByteReader reader(data, size, file);
  if (size < cf::kHeaderSize) {
    reader.Fail("truncated: " + std::to_string(size) + " bytes is smaller than the file header");
  }
  if (reader.U32("magic") != cf::kMagic)
    reader.FailAt(0, "not a compiled content file (bad magic)");
  uint16_t formatVersion = reader.U16("format version");
  if (formatVersion != cf::kFormatVersion) {
    reader.FailAt(4, "unsupported format version " + std::to_string(formatVersion) +
                         " (this build reads " + std::to_string(cf::kFormatVersion) + ")");
  }
  if (reader.U16("byte order mark") != cf::kByteOrderMark) {
    reader.FailAt(6, "wrong byte order mark (file written with another byte order)");
  }
  ContentFile result;
  result.file = &file;
  result.contentType = reader.U32("content type");
  result.contentVersion = reader.U16("content version");
  if (result.contentType != expectedType) {
    reader.FailAt(8, "holds content type '" + TagName(result.contentType) + "', expected '" +
                         TagName(expectedType) + "'");
  }
  if (result.contentVersion != expectedVersion) {
    reader.FailAt(12, "unsupported " + TagName(expectedType) + " version " +
                          std::to_string(result.contentVersion) + " (this build reads " +
                          std::to_string(expectedVersion) + ")");
  }
  uint16_t sectionCount = reader.U16("section count");
  if (sectionCount > cf::kMaxSections) {
    reader.FailAt(14, "section count " + std::to_string(sectionCount) + " is over the limit");
  }
  result.sections.reserve(sectionCount);
  for (uint16_t i = 0; i < sectionCount; ++i) {
    uint64_t headerAt = reader.Offset();
    ContentSection section;
    section.tag = reader.U32("section tag");
    section.version = reader.U16("section version");
    if (reader.U16("section reserved field") != 0) {
      reader.FailAt(headerAt + 6, "section reserved field is not 0");
    }
    uint32_t length = reader.U32("section length");
    uint32_t crc = reader.U32("section checksum");
    if (length > reader.Remaining()) {
      reader.FailAt(headerAt + 8, "section '" + TagName(section.tag) + "' length " +
                                      std::to_string(length) + " runs past the end of the file");
    }
    section.offset = reader.Offset();
    section.size = length;
    section.data = reader.Take(length, "section payload");
    uint32_t actual = Crc32(section.data, length);
    if (actual != crc) {
      reader.FailAt(section.offset,
                    "checksum mismatch in section '" + TagName(section.tag) + "' (file corrupt)");
    }
    for (const ContentSection& earlier : result.sections) {
      if (earlier.tag == section.tag) {
        reader.FailAt(headerAt, "duplicate section '" + TagName(section.tag) + "'");
      }
    }
    result.sections.push_back(section);
  }
  reader.ExpectEnd("the file");
  return result;
}

ByteReader ContentFile::Section(uint32_t tag, uint16_t version) const {
  for (const ContentSection& section : sections) {
    if (section.tag != tag) continue;
    if (section.version != version) {
      throw ContentError(*file,
                         "unsupported '" + TagName(tag) + "' section version " +
                             std::to_string(section.version) + " (this build reads " +
                             std::to_string(version) + ")",
                         section.offset);
    }
    return ByteReader(section.data, section.size, *file, section.offset);
  }
  throw ContentError(*file, "missing section '" + TagName(tag) + "'");
}

std::vector<uint8_t> ReadFileBytes(const std::string& path) {
  std::unique_ptr<FILE, int (*)(FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!f) throw ContentError(path, "cannot open the file");
  if (std::fseek(f.get(), 0, SEEK_END) != 0) throw ContentError(path, "cannot seek in the file");
  long size = std::ftell(f.get());
  if (size < 0) throw ContentError(path, "cannot tell the file's size");
  if (uint64_t(size) > cf::kMaxFileSize) throw ContentError(path, "the file is too large");
  std::fseek(f.get(), 0, SEEK_SET);
  std::vector<uint8_t> bytes(static_cast<size_t>(size));
  if (size > 0 && std::fread(bytes.data(), 1, bytes.size(), f.get()) != bytes.size()) {
    throw ContentError(path, "cannot read the file");
  }
  return bytes;
}

FileView::FileView(const std::string& path) {
#ifdef WALKER_HAVE_MMAP
  int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw ContentError(path, "cannot open the file");
  struct stat info;
  if (::fstat(fd, &info) != 0 || !S_ISREG(info.st_mode)) {
    ::close(fd);
    throw ContentError(path, "not a regular file");
  }
  if (uint64_t(info.st_size) > cf::kMaxFileSize) {
    ::close(fd);
    throw ContentError(path, "the file is too large");
  }
  size_ = size_t(info.st_size);
  if (size_ > 0) {
    void* p = ::mmap(nullptr, size_, PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
    if (p != MAP_FAILED) {
      data_ = static_cast<const uint8_t*>(p);
      mapped_ = true;
    }
  }
  ::close(fd);
  if (mapped_ || size_ == 0) return;
#endif
  fallback_ = ReadFileBytes(path);
  data_ = fallback_.data();
  size_ = fallback_.size();
}

FileView::~FileView() {
#ifdef WALKER_HAVE_MMAP
  if (mapped_) ::munmap(const_cast<uint8_t*>(data_), size_);
#endif
}

}  // namespace engine
