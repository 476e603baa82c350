#pragma once
// PngFastPath: a checked decoder for the kind of PNG that textures almost always are, 8-bit RGB
// or RGBA without interlacing, that inflates with libdeflate and undoes the row filters itself.
// stb_image's own inflate is most of a texture's load time, and libdeflate's is several times
// faster; the pixels are the same bytes (texture_codec_test compares the two on every shared
// texture). Any other PNG (palette, grey, 16-bit, interlaced) is left to stb_image.
//
// Layout of what it reads: the 8-byte signature, then chunks (a 4-byte big-endian length, a 4-byte
// type, the data, a 4-byte CRC, which is not checked, as stb_image does not check it). IHDR comes
// first; the IDAT chunks, joined, are one zlib stream of `height` rows, each a filter byte (0-4)
// and width * channels bytes.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace engine {

enum class PngFastPathResult {
  kDecoded,     // `rgba` holds width x height RGBA8 pixels, top row first
  kNotHandled,  // a valid-looking PNG of another kind: decode it some other way
  kDamaged,     // the file is corrupt; `problem` says how
};

// Decodes `bytes` (a PNG file whose signature the caller has checked) that must be `width` x
// `height`, sizes the caller has checked against the texture limits.
PngFastPathResult DecodePngFastPath(const uint8_t* bytes, size_t size, uint32_t width,
                                    uint32_t height, std::vector<uint8_t>& rgba,
                                    std::string& problem);

}  // namespace engine
