#include "engine/content/image.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

#include "engine/core/staged_file.h"

namespace engine {
namespace {

void AppendBytes(void* context, void* data, int size) {
  auto* out = static_cast<std::vector<uint8_t>*>(context);
  const auto* bytes = static_cast<const uint8_t*>(data);
  out->insert(out->end(), bytes, bytes + size);
}

}  // namespace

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
