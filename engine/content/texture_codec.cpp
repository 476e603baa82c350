#include "engine/content/texture_codec.h"

#include <climits>
#include <cstring>

#include <stb/stb_image.h>

#include "engine/content/content_format.h"
#include "engine/content/png_fast_path.h"

namespace engine {

namespace cf = content_format;

namespace {

bool WithinTextureLimits(uint64_t width, uint64_t height) {
  return width > 0 && height > 0 && width <= cf::kMaxTextureSize && height <= cf::kMaxTextureSize &&
         width * height <= cf::kMaxTexturePixels;
}

std::string SizeInWords(int64_t width, int64_t height) {
  return std::to_string(width) + "x" + std::to_string(height);
}

// Decodes an image whose header says it is `width` x `height`, a size within the limits.
std::string DecodeCheckedSize(const uint8_t* bytes, size_t size, uint32_t width, uint32_t height,
                              std::vector<uint8_t>& rgba) {
  const bool png = ImageEncodingOf(bytes, size) == cf::kPngEncoding;
  if (png) {
    std::string problem;
    switch (DecodePngFastPath(bytes, size, width, height, rgba, problem)) {
      case PngFastPathResult::kDecoded:
        return std::string();
      case PngFastPathResult::kDamaged:
        rgba.clear();
        return problem;
      case PngFastPathResult::kNotHandled:
        break;  // stb_image decides, as it did before the fast path: a wrong Adler-32 still loads
    }
  }
  rgba.clear();
  int w = 0, h = 0, channels = 0;
  stbi_uc* pixels = stbi_load_from_memory(bytes, int(size), &w, &h, &channels, 4);
  if (!pixels) {
    const uint32_t encoding = ImageEncodingOf(bytes, size);
    const char* kind = png ? "PNG" : encoding == cf::kJpegEncoding ? "JPEG" : "image";
    return std::string(kind) + " data is damaged (stb_image: " + stbi_failure_reason() + ")";
  }
  if (uint32_t(w) == width && uint32_t(h) == height)
    rgba.assign(pixels, pixels + size_t(width) * height * 4);
  stbi_image_free(pixels);
  if (rgba.empty()) return "image decoded to another size";
  return std::string();
}

}  // namespace

uint32_t ImageEncodingOf(const uint8_t* bytes, size_t size) {
  static const uint8_t kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  if (size >= 8 && std::memcmp(bytes, kPng, 8) == 0) return cf::kPngEncoding;
  if (size >= 3 && bytes[0] == 0xFF && bytes[1] == 0xD8 && bytes[2] == 0xFF)
    return cf::kJpegEncoding;
  return 0;
}

std::string DecodeImageRgba(const uint8_t* bytes, size_t size, uint32_t width, uint32_t height,
                            std::vector<uint8_t>& rgba) {
  rgba.clear();
  if (size > size_t(INT_MAX)) return "image file is too large";
  if (ImageEncodingOf(bytes, size) == 0) return "image is neither a PNG nor a JPEG file";
  if (!WithinTextureLimits(width, height)) return "bad size " + SizeInWords(width, height);
  int w = 0, h = 0, channels = 0;
  if (!stbi_info_from_memory(bytes, int(size), &w, &h, &channels))
    return std::string("image header cannot be read: ") + stbi_failure_reason();
  if (uint32_t(w) != width || uint32_t(h) != height) {
    return "image is " + SizeInWords(w, h) + ", the section says " + SizeInWords(width, height);
  }
  return DecodeCheckedSize(bytes, size, width, height, rgba);
}

std::string DecodeImageFile(const uint8_t* bytes, size_t size, uint32_t& width, uint32_t& height,
                            std::vector<uint8_t>& rgba) {
  rgba.clear();
  width = height = 0;
  if (size == 0) return "image file is empty";
  if (size > size_t(INT_MAX)) return "image file is too large";
  int w = 0, h = 0, channels = 0;
  if (!stbi_info_from_memory(bytes, int(size), &w, &h, &channels))
    return std::string("image header cannot be read: ") + stbi_failure_reason();
  if (w <= 0 || h <= 0 || !WithinTextureLimits(uint64_t(w), uint64_t(h))) {
    return "image is " + SizeInWords(w, h) + ", past the texture limits (" +
           std::to_string(cf::kMaxTextureSize) + " a side, " +
           std::to_string(cf::kMaxTexturePixels) + " pixels)";
  }
  const std::string problem = DecodeCheckedSize(bytes, size, uint32_t(w), uint32_t(h), rgba);
  if (problem.empty()) {
    width = uint32_t(w);
    height = uint32_t(h);
  }
  return problem;
}

}  // namespace engine
