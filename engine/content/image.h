#pragma once
// Image: RGBA8 pixels in memory, top row first, and PNG reading and writing.
//
// Layout: width * height * 4 bytes, row-major from the top-left pixel. SavePng writes through
// WriteFileAtomically (engine/core/staged_file.h), so a failed write keeps the earlier PNG.

#include <cstdint>
#include <string>
#include <vector>

namespace engine {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> rgba;

  bool Empty() const { return width <= 0 || height <= 0; }
  const uint8_t* Pixel(int x, int y) const {
    return &rgba[(static_cast<size_t>(y) * width + x) * 4];
  }
};

// The PNG file of `width` x `height` RGBA8 pixels; empty when encoding fails.
std::vector<uint8_t> EncodePng(int width, int height, const uint8_t* rgba);

// Throws std::runtime_error naming the file on failure.
void SavePng(const Image& image, const std::string& path);
Image LoadPng(const std::string& path);

}  // namespace engine
