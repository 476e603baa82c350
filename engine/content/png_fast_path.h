#pragma once
// PngFastPath: a checked decoder for the kind of PNG that textures almost always are, 8-bit RGB
// or RGBA without interlacing, that inflates with libdeflate and undoes the row filters itself,
// and the gate every other PNG passes before stb_image sees it. stb_image's own inflate is most of
// a texture's load time, and libdeflate's is several times faster; the pixels are the same bytes
// (png_fast_path_test compares the two on every shared texture). Any other PNG (palette, grey,
// 16-bit, interlaced) is left to stb_image, but only once its chunks are known to lie inside the
// file and its image data to inflate to no more than twice its rows: stb_image grows its buffers
// to whatever a chunk header or a zlib stream claims, so a few bytes could otherwise take
// gigabytes.
//
// Layout of what it reads: the 8-byte signature, then chunks (a 4-byte big-endian length, a 4-byte
// type, the data, a 4-byte CRC, which is not checked, as stb_image does not check it) up to IEND.
// IHDR comes first; the IDAT chunks, joined, are one zlib stream of filtered rows: `height` rows
// of a filter byte and ceil(width * bits per pixel / 8) bytes, or with Adam7 interlacing the rows
// of each of the seven passes in turn.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace engine {

enum class PngFastPathResult {
  kDecoded,     // `rgba` holds width x height RGBA8 pixels, top row first
  kNotHandled,  // sound chunks and bounded image data, of a kind (or with a flaw, such as a wrong
                // Adler-32, which stb_image does not check) this path leaves to stb_image
  kDamaged,     // the file is corrupt in a way stb_image refuses too, or would find only after
                // taking memory without bound; `problem` says how, and stb_image is not to be asked
};

// Decodes `bytes` (a PNG file whose signature the caller has checked) that must be `width` x
// `height`, sizes the caller has checked against the texture limits.
PngFastPathResult DecodePngFastPath(const uint8_t* bytes, size_t size, uint32_t width,
                                    uint32_t height, std::vector<uint8_t>& rgba,
                                    std::string& problem);

}  // namespace engine
