#include "engine/content/image.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include <unistd.h>

#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

namespace engine {
namespace {

void AppendBytes(void* context, void* data, int size) {
  auto* out = static_cast<std::vector<uint8_t>*>(context);
  const auto* bytes = static_cast<const uint8_t*>(data);
  out->insert(out->end(), bytes, bytes + size);
}

}  // namespace

void WriteFileAtomically(const std::string& path, const void* bytes, size_t size) {
  const std::string temporary = path + ".tmp" + std::to_string(::getpid());
  FILE* file = std::fopen(temporary.c_str(), "wb");
  if (!file) {
    throw std::runtime_error(path + ": cannot create file: " + std::strerror(errno));
  }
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

std::vector<uint8_t> EncodePng(int width, int height, const uint8_t* rgba) {
  std::vector<uint8_t> encoded;
  if (width <= 0 || height <= 0 ||
      !stbi_write_png_to_func(AppendBytes, &encoded, width, height, 4, rgba, width * 4)) {
    encoded.clear();
  }
  return encoded;
}

void SavePng(const Image& image, const std::string& path) {
  if (image.Empty() || image.rgba.size() != static_cast<size_t>(image.width) * image.height * 4) {
    throw std::runtime_error(path + ": refusing to write an empty or inconsistent image");
  }
  const std::vector<uint8_t> encoded = EncodePng(image.width, image.height, image.rgba.data());
  if (encoded.empty()) throw std::runtime_error(path + ": PNG encoding failed");
  WriteFileAtomically(path, encoded.data(), encoded.size());
}

Image LoadPng(const std::string& path) {
  int width = 0, height = 0, channels = 0;
  stbi_uc* pixels = stbi_load(path.c_str(), &width, &height, &channels, 4);
  if (!pixels) {
    throw std::runtime_error(path + ": cannot read image: " + stbi_failure_reason());
  }
  Image image;
  image.width = width;
  image.height = height;
  image.rgba.assign(pixels, pixels + static_cast<size_t>(width) * height * 4);
  stbi_image_free(pixels);
  return image;
}

}  // namespace engine
