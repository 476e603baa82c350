#include "engine/content/png_fast_path.h"

#include <cstdlib>
#include <cstring>
#include <memory>

#include <libdeflate.h>

namespace engine {

namespace {

uint32_t LoadBigEndian32(const uint8_t* p) {
  return (uint32_t(p[0]) << 24) | (uint32_t(p[1]) << 16) | (uint32_t(p[2]) << 8) | uint32_t(p[3]);
}

// Undoes one row's filter: `row` holds the filtered bytes and becomes the pixels; `above` is the
// row before, already unfiltered (zeros for the first row). `bpp` is bytes per pixel.
void Unfilter(uint8_t filter, uint8_t* row, const uint8_t* above, size_t length, size_t bpp) {
  switch (filter) {
    case 1:
      for (size_t x = bpp; x < length; ++x) row[x] = uint8_t(row[x] + row[x - bpp]);
      break;
    case 2:
      for (size_t x = 0; x < length; ++x) row[x] = uint8_t(row[x] + above[x]);
      break;
    case 3:
      for (size_t x = 0; x < bpp; ++x) row[x] = uint8_t(row[x] + (above[x] >> 1));
      for (size_t x = bpp; x < length; ++x)
        row[x] = uint8_t(row[x] + ((unsigned(row[x - bpp]) + above[x]) >> 1));
      break;
    case 4:
      for (size_t x = 0; x < bpp; ++x) row[x] = uint8_t(row[x] + above[x]);
      for (size_t x = bpp; x < length; ++x) {
        const int left = row[x - bpp], up = above[x], upLeft = above[x - bpp];
        const int estimate = left + up - upLeft;
        const int toLeft = std::abs(estimate - left), toUp = std::abs(estimate - up),
                  toUpLeft = std::abs(estimate - upLeft);
        const int predictor =
            toLeft <= toUp && toLeft <= toUpLeft ? left : (toUp <= toUpLeft ? up : upLeft);
        row[x] = uint8_t(row[x] + predictor);
      }
      break;
    default:  // 0: the bytes are the pixels
      break;
  }
}

struct DecompressorDeleter {
  void operator()(libdeflate_decompressor* d) const { libdeflate_free_decompressor(d); }
};

// What the chunk walk found: the channels per pixel and the image data's zlib stream (pointing into
// the file when there is one IDAT chunk, as is usual, else into `joined`).
struct PngLayout {
  size_t channels = 0;
  const uint8_t* stream = nullptr;
  size_t streamSize = 0;
  std::vector<uint8_t> joined;
};

PngFastPathResult Damaged(std::string& problem, const std::string& what) {
  problem = "PNG data is damaged (" + what + ")";
  return PngFastPathResult::kDamaged;
}

// Walks the chunks from IHDR to IEND, checking the header against the expected size and keeping
// the image data.
PngFastPathResult ReadChunks(const uint8_t* bytes, size_t size, uint32_t width, uint32_t height,
                             PngLayout& layout, std::string& problem) {
  size_t idatChunks = 0;
  bool sawHeader = false, sawEnd = false;
  for (size_t at = 8; !sawEnd;) {
    if (size - at < 12) return Damaged(problem, "a chunk runs past the end of the file");
    const uint32_t length = LoadBigEndian32(bytes + at);
    if (length > size - at - 12) return Damaged(problem, "a chunk runs past the end of the file");
    const uint8_t* type = bytes + at + 4;
    const uint8_t* data = bytes + at + 8;
    if (!sawHeader) {
      if (std::memcmp(type, "IHDR", 4) != 0 || length != 13)
        return Damaged(problem, "no IHDR chunk first");
      sawHeader = true;
      if (LoadBigEndian32(data) != width || LoadBigEndian32(data + 4) != height)
        return Damaged(problem, "the IHDR size is not the texture's");
      const uint8_t depth = data[8], colour = data[9];
      const uint8_t compression = data[10], filterMethod = data[11], interlace = data[12];
      if (compression != 0 || filterMethod != 0)
        return Damaged(problem, "unknown compression or filter");
      if (depth != 8 || (colour != 2 && colour != 6) || interlace != 0)
        return PngFastPathResult::kNotHandled;
      layout.channels = colour == 2 ? 3 : 4;
    } else if (std::memcmp(type, "IDAT", 4) == 0) {
      if (++idatChunks == 1) {
        layout.stream = data;
        layout.streamSize = length;
      } else {
        if (idatChunks == 2) layout.joined.assign(layout.stream, layout.stream + layout.streamSize);
        layout.joined.insert(layout.joined.end(), data, data + length);
      }
    } else if (std::memcmp(type, "IEND", 4) == 0) {
      sawEnd = true;
    } else if ((type[0] & 0x20) == 0 && std::memcmp(type, "PLTE", 4) != 0) {
      // A critical chunk that this path does not know (a PLTE beside RGB or RGBA is only a
      // suggestion): leave the file to the general decoder.
      return PngFastPathResult::kNotHandled;
    }
    at += 12 + size_t(length);
  }
  if (idatChunks == 0) return Damaged(problem, "no image data");
  if (idatChunks > 1) {
    layout.stream = layout.joined.data();
    layout.streamSize = layout.joined.size();
  }
  return PngFastPathResult::kDecoded;
}

}  // namespace

PngFastPathResult DecodePngFastPath(const uint8_t* bytes, size_t size, uint32_t width,
                                    uint32_t height, std::vector<uint8_t>& rgba,
                                    std::string& problem) {
  rgba.clear();
  PngLayout layout;
  const PngFastPathResult chunks = ReadChunks(bytes, size, width, height, layout, problem);
  if (chunks != PngFastPathResult::kDecoded) return chunks;

  // One zlib stream of exactly `height` filtered rows. Deflate expands at most about 1032 times, so
  // a stream too short for the rows is refused before their memory is taken.
  const size_t channels = layout.channels;
  const size_t rowBytes = size_t(width) * channels;
  const size_t rowsSize = size_t(height) * (rowBytes + 1);
  if (rowsSize / 1032 > layout.streamSize + 64)
    return Damaged(problem, "too little image data for its size");
  std::vector<uint8_t> rows(rowsSize);
  std::unique_ptr<libdeflate_decompressor, DecompressorDeleter> decompressor(
      libdeflate_alloc_decompressor());
  if (!decompressor) {
    problem = "no memory to decode a PNG";
    return PngFastPathResult::kDamaged;
  }
  if (libdeflate_zlib_decompress(decompressor.get(), layout.stream, layout.streamSize, rows.data(),
                                 rows.size(), nullptr) != LIBDEFLATE_SUCCESS)
    return Damaged(problem,
                   "its image data does not inflate to " + std::to_string(height) + " rows");

  rgba.resize(size_t(width) * height * 4);
  const std::vector<uint8_t> zeros(rowBytes, 0);
  const uint8_t* above = zeros.data();
  for (uint32_t y = 0; y < height; ++y) {
    uint8_t* stored = rows.data() + size_t(y) * (rowBytes + 1);
    const uint8_t filter = stored[0];
    if (filter > 4) {
      rgba.clear();
      return Damaged(problem, "row " + std::to_string(y) + " has filter " + std::to_string(filter));
    }
    uint8_t* row = stored + 1;
    Unfilter(filter, row, above, rowBytes, channels);
    above = row;
    uint8_t* out = rgba.data() + size_t(y) * width * 4;
    if (channels == 4) {
      std::memcpy(out, row, rowBytes);
    } else {
      for (uint32_t x = 0; x < width; ++x) {
        out[4 * x] = row[3 * x];
        out[4 * x + 1] = row[3 * x + 1];
        out[4 * x + 2] = row[3 * x + 2];
        out[4 * x + 3] = 255;
      }
    }
  }
  return PngFastPathResult::kDecoded;
}

}  // namespace engine
