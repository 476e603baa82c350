#include "engine/content/png_fast_path.h"

#include <cstdlib>
#include <cstring>
#include <memory>

#include <libdeflate.h>
#include <zlib.h>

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

// What the chunk walk found: the header's fields and the image data's zlib stream (pointing into
// the file when there is one IDAT chunk, as is usual, else into `joined`).
struct PngLayout {
  uint8_t depth = 0, colour = 0, interlace = 0;
  size_t samples = 0;     // per pixel: 1 grey or palette index, 2 grey and alpha, 3 RGB, 4 RGBA
  bool fastKind = false;  // 8-bit RGB or RGBA, not interlaced, no critical chunk beyond the usual
  const uint8_t* stream = nullptr;
  size_t streamSize = 0;
  std::vector<uint8_t> joined;
};

PngFastPathResult Damaged(std::string& problem, const std::string& what) {
  problem = "PNG data is damaged (" + what + ")";
  return PngFastPathResult::kDamaged;
}

size_t SamplesOfColourType(uint8_t colour) {
  switch (colour) {
    case 0:
      return 1;
    case 2:
      return 3;
    case 3:
      return 1;
    case 4:
      return 2;
    case 6:
      return 4;
    default:
      return 0;
  }
}

// Reads IHDR's fields, refusing those stb_image refuses as well.
PngFastPathResult ReadHeader(const uint8_t* data, uint32_t width, uint32_t height,
                             PngLayout& layout, std::string& problem) {
  if (LoadBigEndian32(data) != width || LoadBigEndian32(data + 4) != height)
    return Damaged(problem, "the IHDR size is not the texture's");
  layout.depth = data[8];
  layout.colour = data[9];
  layout.interlace = data[12];
  if (data[10] != 0 || data[11] != 0) return Damaged(problem, "unknown compression or filter");
  layout.samples = SamplesOfColourType(layout.colour);
  if (layout.samples == 0)
    return Damaged(problem, "unknown colour type " + std::to_string(layout.colour));
  const uint8_t depth = layout.depth;
  if ((depth != 1 && depth != 2 && depth != 4 && depth != 8 && depth != 16) ||
      (layout.colour == 3 && depth == 16)) {
    return Damaged(problem, "bit depth " + std::to_string(depth) + " with colour type " +
                                std::to_string(layout.colour));
  }
  if (layout.interlace > 1)
    return Damaged(problem, "unknown interlace method " + std::to_string(layout.interlace));
  layout.fastKind =
      depth == 8 && (layout.colour == 2 || layout.colour == 6) && layout.interlace == 0;
  return PngFastPathResult::kDecoded;
}

// Walks every chunk from IHDR to IEND, checking that each lies inside the file and the header
// against the expected size, and keeps the image data.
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
      if (std::memcmp(type, "CgBI", 4) == 0)
        return Damaged(problem, "an Apple CgBI file, not a standard PNG");
      if (std::memcmp(type, "IHDR", 4) != 0 || length != 13)
        return Damaged(problem, "no IHDR chunk first");
      sawHeader = true;
      const PngFastPathResult header = ReadHeader(data, width, height, layout, problem);
      if (header != PngFastPathResult::kDecoded) return header;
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
      layout.fastKind = false;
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

// Bytes of `rows` rows of `pixels` pixels each, every row led by its filter byte.
uint64_t FilteredRowsBytes(uint64_t pixels, uint64_t rows, uint64_t bitsPerPixel) {
  if (pixels == 0 || rows == 0) return 0;
  return rows * (1 + (pixels * bitsPerPixel + 7) / 8);
}

// What the image data inflates to: the filtered rows of the image, or of Adam7's seven passes,
// each of which takes every (xStep, yStep)th pixel from (x0, y0).
uint64_t InflatedImageBytes(uint32_t width, uint32_t height, const PngLayout& layout) {
  const uint64_t bitsPerPixel = uint64_t(layout.samples) * layout.depth;
  if (layout.interlace == 0) return FilteredRowsBytes(width, height, bitsPerPixel);
  static const uint32_t kPasses[7][4] = {{0, 0, 8, 8}, {4, 0, 8, 8}, {0, 4, 4, 8}, {2, 0, 4, 4},
                                         {0, 2, 2, 4}, {1, 0, 2, 2}, {0, 1, 1, 2}};
  uint64_t bytes = 0;
  for (const auto& pass : kPasses) {
    const uint64_t columns = width > pass[0] ? (width - pass[0] + pass[2] - 1) / pass[2] : 0;
    const uint64_t rows = height > pass[1] ? (height - pass[1] + pass[3] - 1) / pass[3] : 0;
    bytes += FilteredRowsBytes(columns, rows, bitsPerPixel);
  }
  return bytes;
}

// Whether the zlib stream inflates to no more than `limit` bytes, counted through a small window
// (a stream that breaks off counts what it gave until then).
bool InflatesWithin(const uint8_t* stream, size_t size, uint64_t limit) {
  z_stream z{};
  if (inflateInit(&z) != Z_OK) return false;
  std::vector<uint8_t> window(size_t(1) << 16);
  z.next_in = const_cast<Bytef*>(stream);
  z.avail_in = uInt(size);  // the caller keeps files under 2 GiB
  int status = Z_OK;
  while (status == Z_OK && z.total_out <= limit) {
    z.next_out = window.data();
    z.avail_out = uInt(window.size());
    status = inflate(&z, Z_NO_FLUSH);
  }
  const bool within = z.total_out <= limit;
  inflateEnd(&z);
  return within;
}

}  // namespace

PngFastPathResult DecodePngFastPath(const uint8_t* bytes, size_t size, uint32_t width,
                                    uint32_t height, std::vector<uint8_t>& rgba,
                                    std::string& problem) {
  rgba.clear();
  PngLayout layout;
  const PngFastPathResult chunks = ReadChunks(bytes, size, width, height, layout, problem);
  if (chunks != PngFastPathResult::kDecoded) return chunks;

  // Deflate expands at most about 1032 times, so a stream too short for the rows is refused before
  // their memory is taken.
  const uint64_t rowsSize = InflatedImageBytes(width, height, layout);
  if (rowsSize / 1032 > layout.streamSize + 64)
    return Damaged(problem, "too little image data for its size");
  // stb_image reads the rows and ignores what follows them in the stream, but grows its buffer to
  // hold it all: twice the rows' bytes is as far as it is let go.
  auto leaveToStbImage = [&]() {
    if (!InflatesWithin(layout.stream, layout.streamSize, 2 * rowsSize))
      return Damaged(problem, "its image data inflates to more than twice the " +
                                  std::to_string(rowsSize) + " bytes of its rows");
    return PngFastPathResult::kNotHandled;
  };
  if (!layout.fastKind) return leaveToStbImage();

  std::vector<uint8_t> rows(rowsSize);
  std::unique_ptr<libdeflate_decompressor, DecompressorDeleter> decompressor(
      libdeflate_alloc_decompressor());
  if (!decompressor) {
    problem = "no memory to decode a PNG";
    return PngFastPathResult::kDamaged;
  }
  switch (libdeflate_zlib_decompress(decompressor.get(), layout.stream, layout.streamSize,
                                     rows.data(), rows.size(), nullptr)) {
    case LIBDEFLATE_SUCCESS:
      break;
    case LIBDEFLATE_SHORT_OUTPUT:  // stb_image refuses these too ("not enough pixels")
      return Damaged(problem,
                     "its image data inflates to fewer than " + std::to_string(height) + " rows");
    default:  // bytes after the rows, or a flaw such as a wrong Adler-32
      problem = "PNG data that libdeflate does not inflate to " + std::to_string(height) + " rows";
      return leaveToStbImage();
  }

  const size_t channels = layout.samples;
  const size_t rowBytes = size_t(width) * channels;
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
