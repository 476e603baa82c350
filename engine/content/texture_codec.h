#pragma once
// TextureCodec: the image files a texture section may hold (PNG and JPEG, content_format.h),
// recognised by their signature bytes, and their checked decoding to RGBA8: 8-bit RGB and RGBA PNGs
// through png_fast_path.h; everything else, and what the fast path leaves to it, with stb_image.
// The importers decode the image files of the models they read through here too, which may also be
// any other kind stb_image reads (TGA, BMP, ...).
//
// Decoding checks the size the image declares (against the size the section declares, when there
// is one) and the texture limits before any pixel memory is allocated, and a PNG's chunks and
// image data before stb_image sees it; a hostile or corrupt image is reported as a problem string,
// never a crash or a run on memory.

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

// Decodes any image file stb_image reads, of whatever size its header gives within the texture
// limits, into `rgba` and sets `width` and `height`. Returns an empty string on success, otherwise
// the problem in words (and leaves `rgba` empty and the sizes 0).
std::string DecodeImageFile(const uint8_t* bytes, size_t size, uint32_t& width, uint32_t& height,
                            std::vector<uint8_t>& rgba);

}  // namespace engine
