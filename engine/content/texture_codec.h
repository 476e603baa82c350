#pragma once
// TextureCodec: the image files a texture section may hold (PNG and JPEG, content_format.h),
// recognised by their signature bytes, and their checked decoding to RGBA8: 8-bit RGB and RGBA PNGs
// through png_fast_path.h, everything else, and whatever the fast path refuses, with stb_image.
//
// Decoding checks the size the image declares against the size the section declares, and both
// against the texture limits, before any pixel memory is allocated; a hostile or corrupt image is
// reported as a problem string, never a crash.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace engine {

// content_format::kPngEncoding or kJpegEncoding when `bytes` start like such a file, else 0.
uint32_t ImageEncodingOf(const uint8_t* bytes, size_t size);

// Decodes a PNG or JPEG that must be `width` x `height` into `rgba` (top row first). Returns an
// empty string on success, otherwise the problem in words (and leaves `rgba` empty).
std::string DecodeImageRgba(const uint8_t* bytes, size_t size, uint32_t width, uint32_t height,
                            std::vector<uint8_t>& rgba);

}  // namespace engine
