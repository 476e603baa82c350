#include "engine/content/texture_codec.h"

#include <climits>
#include <cstring>

#include <stb/stb_image.h>

#include "engine/content/content_format.h"
#include "engine/content/png_fast_path.h"

namespace engine {

namespace cf = content_format;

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
  if (width == 0 || height == 0 || width > cf::kMaxTextureSize || height > cf::kMaxTextureSize ||
      uint64_t(width) * height > cf::kMaxTexturePixels) {
    return "bad size " + std::to_string(width) + "x" + std::to_string(height);
  }
  int w = 0, h = 0, channels = 0;
  if (!stbi_info_from_memory(bytes, int(size), &w, &h, &channels))
    return std::string("image header cannot be read: ") + stbi_failure_reason();
  if (uint32_t(w) != width || uint32_t(h) != height) {
    return "image is " + std::to_string(w) + "x" + std::to_string(h) + ", the section says " +
           std::to_string(width) + "x" + std::to_string(height);
  }
  // A PNG the fast path refuses goes to stb_image as well, which decides as it did before the fast
  // path: a file that it can read (one with stray bytes after the image data, say) still loads.
  std::string fastPathProblem;
  if (ImageEncodingOf(bytes, size) == cf::kPngEncoding &&
      DecodePngFastPath(bytes, size, width, height, rgba, fastPathProblem) ==
          PngFastPathResult::kDecoded)
    return std::string();
  rgba.clear();
  stbi_uc* pixels = stbi_load_from_memory(bytes, int(size), &w, &h, &channels, 4);
  if (!pixels) {
    const bool png = ImageEncodingOf(bytes, size) == cf::kPngEncoding;
    return std::string(png ? "PNG" : "JPEG") +
           " data is damaged (stb_image: " + stbi_failure_reason() + ")";
  }
  if (uint32_t(w) == width && uint32_t(h) == height)
    rgba.assign(pixels, pixels + size_t(width) * height * 4);
  stbi_image_free(pixels);
  if (rgba.empty()) return "image decoded to another size";
  return std::string();
}

}  // namespace engine
