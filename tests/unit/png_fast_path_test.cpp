// The PNG fast path (engine/content/png_fast_path.h) against stb_image: the same pixels for every
// filter, both colour types it takes, split image data and every shared texture; the other kinds
// of PNG left to stb_image; and damaged files refused with a reason.
#include <gtest/gtest.h>
#include <zlib.h>

#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

#include "engine/content/content_format.h"
#include "engine/content/model_reader.h"
#include "engine/content/png_fast_path.h"
#include "engine/content/texture_codec.h"
#include "tools/pipeline/pipeline.h"

namespace {

using engine::PngFastPathResult;

void PutBigEndian32(std::vector<uint8_t>& out, uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(uint8_t(v >> shift));
}

void PutChunk(std::vector<uint8_t>& png, const char* type, const std::vector<uint8_t>& data) {
  PutBigEndian32(png, uint32_t(data.size()));
  const size_t start = png.size();
  png.insert(png.end(), type, type + 4);
  png.insert(png.end(), data.begin(), data.end());
  PutBigEndian32(png, uint32_t(crc32(0, png.data() + start, uInt(png.size() - start))));
}

struct PngSpec {
  uint32_t width = 31, height = 40;
  uint8_t depth = 8, colour = 2, interlace = 0;
  size_t idatChunks = 1;
};

std::vector<uint8_t> PngOfRows(const PngSpec& spec, const std::vector<uint8_t>& rows);

// A PNG whose rows are random filtered bytes with filter byte `row % 5` (any bytes are valid
// filtered data), so every filter is undone; its image data split over `idatChunks` chunks.
std::vector<uint8_t> MakePng(const PngSpec& spec, uint32_t seed = 1) {
  const size_t channels = spec.colour == 2 ? 3 : spec.colour == 6 ? 4 : spec.colour == 0 ? 1 : 1;
  const size_t rowBytes = spec.width * channels * (spec.depth / 8);
  std::vector<uint8_t> rows;
  std::mt19937 random(seed);
  for (uint32_t y = 0; y < spec.height; ++y) {
    rows.push_back(uint8_t(y % 5));
    // Every other row mostly zeros (its pixels then repeat their predictor), so that flat runs
    // make Paeth's ties, where the order of its tests matters.
    for (size_t x = 0; x < rowBytes; ++x)
      rows.push_back(uint8_t(y % 2 && random() % 4 != 0 ? 0 : random()));
  }
  return PngOfRows(spec, rows);
}

// A PNG of `spec` whose image data is `rows` (the filtered rows as they inflate), compressed.
std::vector<uint8_t> PngOfRows(const PngSpec& spec, const std::vector<uint8_t>& rows) {
  std::vector<uint8_t> stream(compressBound(uLong(rows.size())));
  uLongf streamSize = uLongf(stream.size());
  EXPECT_EQ(compress2(stream.data(), &streamSize, rows.data(), uLong(rows.size()), 6), Z_OK);
  stream.resize(streamSize);

  std::vector<uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  std::vector<uint8_t> header;
  PutBigEndian32(header, spec.width);
  PutBigEndian32(header, spec.height);
  header.insert(header.end(), {spec.depth, spec.colour, 0, 0, spec.interlace});
  PutChunk(png, "IHDR", header);
  if (spec.colour == 3) PutChunk(png, "PLTE", std::vector<uint8_t>(256 * 3, 128));
  const size_t piece = stream.size() / spec.idatChunks + 1;
  for (size_t at = 0; at < stream.size(); at += piece) {
    const size_t end = std::min(stream.size(), at + piece);
    PutChunk(png, "IDAT",
             std::vector<uint8_t>(stream.begin() + long(at), stream.begin() + long(end)));
  }
  PutChunk(png, "IEND", {});
  return png;
}

std::vector<uint8_t> StbPixels(const std::vector<uint8_t>& png) {
  int w = 0, h = 0, channels = 0;
  stbi_uc* pixels = stbi_load_from_memory(png.data(), int(png.size()), &w, &h, &channels, 4);
  if (!pixels) return {};
  std::vector<uint8_t> rgba(pixels, pixels + size_t(w) * h * 4);
  stbi_image_free(pixels);
  return rgba;
}

PngFastPathResult Fast(const std::vector<uint8_t>& png, uint32_t width, uint32_t height,
                       std::vector<uint8_t>& rgba, std::string& problem) {
  return engine::DecodePngFastPath(png.data(), png.size(), width, height, rgba, problem);
}

TEST(PngFastPath, EveryFilterAndBothColourTypesMatchStbImage) {
  for (uint8_t colour : {uint8_t(2), uint8_t(6)}) {
    for (size_t chunks : {size_t(1), size_t(3)}) {
      PngSpec spec;
      spec.colour = colour;
      spec.idatChunks = chunks;
      const std::vector<uint8_t> png = MakePng(spec, colour + uint32_t(chunks));
      std::vector<uint8_t> rgba;
      std::string problem;
      ASSERT_EQ(Fast(png, spec.width, spec.height, rgba, problem), PngFastPathResult::kDecoded)
          << problem;
      const std::vector<uint8_t> expected = StbPixels(png);
      ASSERT_FALSE(expected.empty()) << stbi_failure_reason();
      EXPECT_EQ(rgba, expected) << "colour type " << int(colour) << ", " << chunks << " IDATs";
    }
  }
}

TEST(PngFastPath, OtherKindsAreLeftToStbImage) {
  PngSpec grey;
  grey.colour = 0;
  PngSpec deep;
  deep.depth = 16;
  PngSpec interlaced;
  interlaced.interlace = 1;
  PngSpec palette;
  palette.colour = 3;
  for (const PngSpec& spec : {grey, deep, interlaced, palette}) {
    const std::vector<uint8_t> png = MakePng(spec);
    std::vector<uint8_t> rgba;
    std::string problem;
    EXPECT_EQ(Fast(png, spec.width, spec.height, rgba, problem), PngFastPathResult::kNotHandled)
        << "depth " << int(spec.depth) << " colour " << int(spec.colour);
    EXPECT_TRUE(rgba.empty());
  }
  // The texture decoder still reads them, through stb_image.
  const std::vector<uint8_t> png = MakePng(deep);
  std::vector<uint8_t> rgba;
  EXPECT_EQ(engine::DecodeImageRgba(png.data(), png.size(), deep.width, deep.height, rgba), "");
  EXPECT_EQ(rgba, StbPixels(png));
}

TEST(PngFastPath, DamagedFilesAreRefusedWithAReason) {
  PngSpec spec;
  const std::vector<uint8_t> good = MakePng(spec);
  std::vector<uint8_t> rgba;
  std::string problem;
  auto expectDamaged = [&](const std::vector<uint8_t>& png, uint32_t width, uint32_t height,
                           const std::string& words) {
    problem.clear();
    EXPECT_EQ(Fast(png, width, height, rgba, problem), PngFastPathResult::kDamaged) << words;
    EXPECT_NE(problem.find(words), std::string::npos) << problem;
    EXPECT_TRUE(rgba.empty());
  };
  expectDamaged(good, spec.width + 1, spec.height, "IHDR size");
  for (size_t cut : {size_t(12), size_t(40), good.size() - 13, good.size() - 1}) {
    expectDamaged(std::vector<uint8_t>(good.begin(), good.begin() + long(cut)), spec.width,
                  spec.height, "");
  }
  // A row filter past 4: rows of stored bytes (filter 0) but one of them 7.
  std::vector<uint8_t> rows;
  for (uint32_t y = 0; y < spec.height; ++y) {
    rows.push_back(y == 3 ? 7 : 0);
    rows.insert(rows.end(), spec.width * 3, uint8_t(y));
  }
  std::vector<uint8_t> stream(compressBound(uLong(rows.size())));
  uLongf streamSize = uLongf(stream.size());
  ASSERT_EQ(compress2(stream.data(), &streamSize, rows.data(), uLong(rows.size()), 6), Z_OK);
  stream.resize(streamSize);
  std::vector<uint8_t> badFilter(good.begin(), good.begin() + 33);  // signature and IHDR
  PutChunk(badFilter, "IDAT", stream);
  PutChunk(badFilter, "IEND", {});
  expectDamaged(badFilter, spec.width, spec.height, "row 3 has filter 7");
  // A huge image declared over a few bytes of data is refused before its rows are allocated.
  PngSpec huge;
  huge.width = huge.height = 8000;
  std::vector<uint8_t> tiny(good.begin(), good.begin() + 8);
  std::vector<uint8_t> header;
  PutBigEndian32(header, huge.width);
  PutBigEndian32(header, huge.height);
  header.insert(header.end(), {8, 2, 0, 0, 0});
  PutChunk(tiny, "IHDR", header);
  PutChunk(tiny, "IDAT", stream);
  PutChunk(tiny, "IEND", {});
  expectDamaged(tiny, huge.width, huge.height, "too little image data");
}

// A PNG that only libdeflate refuses still loads: a wrong Adler-32 at the end of the image data,
// which libdeflate checks and stb_image does not.
TEST(PngFastPath, WhatItRefusesStbImageStillDecides) {
  PngSpec spec;
  std::vector<uint8_t> png = MakePng(spec);
  const size_t adler = png.size() - 12 - 4 - 4;  // IEND's 12 bytes, IDAT's CRC, then the Adler-32
  png[adler] ^= 0x5A;
  std::vector<uint8_t> rgba;
  std::string problem;
  EXPECT_EQ(Fast(png, spec.width, spec.height, rgba, problem), PngFastPathResult::kNotHandled);
  EXPECT_NE(problem.find("libdeflate"), std::string::npos) << problem;
  const std::vector<uint8_t> expected = StbPixels(png);
  ASSERT_FALSE(expected.empty()) << stbi_failure_reason();
  EXPECT_EQ(engine::DecodeImageRgba(png.data(), png.size(), spec.width, spec.height, rgba), "");
  EXPECT_EQ(rgba, expected);
}

// Filtered rows of stored bytes (filter 0) for a `width` x `height` image of `bitsPerPixel`, or
// with `adam7` those of each interlacing pass, counted pixel by pixel.
size_t RowBytesCounted(uint32_t width, uint32_t height, size_t bitsPerPixel, bool adam7) {
  if (!adam7) return height * (1 + (width * bitsPerPixel + 7) / 8);
  const uint32_t passes[7][4] = {{0, 0, 8, 8}, {4, 0, 8, 8}, {0, 4, 4, 8}, {2, 0, 4, 4},
                                 {0, 2, 2, 4}, {1, 0, 2, 2}, {0, 1, 1, 2}};
  size_t bytes = 0;
  for (const auto& pass : passes) {
    size_t columns = 0, rows = 0;
    for (uint32_t x = pass[0]; x < width; x += pass[2]) ++columns;
    for (uint32_t y = pass[1]; y < height; y += pass[3]) ++rows;
    if (columns > 0) bytes += rows * (1 + (columns * bitsPerPixel + 7) / 8);
  }
  return bytes;
}

// A chunk whose length runs past the end of the file is refused before stb_image is asked, which
// would first grow its buffer to the claimed length (two gigabytes here), whatever the kind of PNG.
TEST(PngFastPath, AChunkPastTheEndIsRefusedBeforeStbImageSeesIt) {
  PngSpec rgb, palette;
  palette.colour = 3;
  for (const PngSpec& spec : {rgb, palette}) {
    std::vector<uint8_t> png = MakePng(spec);
    png.resize(png.size() - 12);  // IEND off, then an IDAT that claims 2 GiB less a little
    PutBigEndian32(png, 0x7FFFFF00u);
    png.insert(png.end(), {'I', 'D', 'A', 'T', 0, 0, 0, 0});
    std::vector<uint8_t> rgba;
    std::string problem;
    EXPECT_EQ(Fast(png, spec.width, spec.height, rgba, problem), PngFastPathResult::kDamaged);
    const std::string decoded =
        engine::DecodeImageRgba(png.data(), png.size(), spec.width, spec.height, rgba);
    EXPECT_EQ(decoded, "PNG data is damaged (a chunk runs past the end of the file)")
        << "colour type " << int(spec.colour);
    EXPECT_TRUE(rgba.empty());
  }
}

// Image data that inflates past twice its rows is refused unread by stb_image, which would grow
// its buffer to hold all of it: a megabyte of zeros after the rows of a 16x16 image, here a few
// kilobytes of file. Up to twice, stb_image decides (and reads the rows), for every kind of PNG.
TEST(PngFastPath, ImageDataPastTwiceItsRowsIsRefused) {
  struct Case {
    uint8_t depth, colour, interlace;
  };
  for (const Case c : {Case{8, 2, 0}, Case{8, 6, 0}, Case{8, 3, 0}, Case{1, 0, 0}, Case{16, 6, 0},
                       Case{4, 3, 1}, Case{8, 2, 1}, Case{16, 4, 1}}) {
    PngSpec spec;
    spec.width = 13;
    spec.height = 11;
    spec.depth = c.depth;
    spec.colour = c.colour;
    spec.interlace = c.interlace;
    const size_t samples = c.colour == 2 ? 3 : c.colour == 6 ? 4 : c.colour == 4 ? 2 : 1;
    const size_t rowsSize =
        RowBytesCounted(spec.width, spec.height, samples * c.depth, c.interlace);
    const std::string kind = "depth " + std::to_string(c.depth) + " colour " +
                             std::to_string(c.colour) + " interlace " + std::to_string(c.interlace);
    std::vector<uint8_t> rgba;
    std::string problem;
    for (size_t extra : {size_t(0), rowsSize, rowsSize + 1, size_t(1) << 20}) {
      const std::vector<uint8_t> png = PngOfRows(spec, std::vector<uint8_t>(rowsSize + extra, 0));
      const PngFastPathResult result = Fast(png, spec.width, spec.height, rgba, problem);
      const std::string decoded =
          engine::DecodeImageRgba(png.data(), png.size(), spec.width, spec.height, rgba);
      if (extra > rowsSize) {
        EXPECT_EQ(result, PngFastPathResult::kDamaged) << kind << ", " << extra << " extra bytes";
        EXPECT_NE(decoded.find("inflates to more than twice the " + std::to_string(rowsSize) +
                               " bytes of its rows"),
                  std::string::npos)
            << kind << ": " << decoded;
        continue;
      }
      // All zeros: every pixel is black (or grey 0), alpha 0 where the image has one.
      EXPECT_EQ(decoded, "") << kind << ", " << extra << " extra bytes";
      EXPECT_EQ(rgba, StbPixels(png)) << kind;
      if (extra == 0 && c.depth == 8 && (c.colour == 2 || c.colour == 6) && c.interlace == 0)
        EXPECT_EQ(result, PngFastPathResult::kDecoded) << kind;
      else
        EXPECT_EQ(result, PngFastPathResult::kNotHandled) << kind << ", " << extra;
    }
  }
}

// The importers' decoder takes any kind stb_image reads, at the size its header gives, and refuses
// a header past the texture limits before decoding.
TEST(PngFastPath, ImageFilesOfAnyKindDecodeAtTheirHeadersSize) {
  std::vector<uint8_t> tga;
  const std::vector<uint8_t> texels = {255, 0, 0, 0, 255, 0, 0, 0, 255, 9, 9, 9, 1, 2, 3, 4, 5, 6};
  ASSERT_TRUE(stbi_write_tga_to_func(
      [](void* out, void* data, int size) {
        auto* bytes = static_cast<std::vector<uint8_t>*>(out);
        bytes->insert(bytes->end(), static_cast<uint8_t*>(data),
                      static_cast<uint8_t*>(data) + size);
      },
      &tga, 3, 2, 3, texels.data()));
  uint32_t width = 0, height = 0;
  std::vector<uint8_t> rgba;
  EXPECT_EQ(engine::DecodeImageFile(tga.data(), tga.size(), width, height, rgba), "");
  EXPECT_EQ(width, 3u);
  EXPECT_EQ(height, 2u);
  ASSERT_EQ(rgba.size(), 24u);
  EXPECT_EQ(std::vector<uint8_t>(rgba.begin(), rgba.begin() + 8),
            std::vector<uint8_t>({255, 0, 0, 255, 0, 255, 0, 255}));

  PngSpec wide;
  wide.width = 20000;
  wide.height = 1;
  const std::vector<uint8_t> png = MakePng(wide);
  EXPECT_EQ(engine::DecodeImageFile(png.data(), png.size(), width, height, rgba),
            "image is 20000x1, past the texture limits (16384 a side, 67108864 pixels)");
  EXPECT_TRUE(rgba.empty());
  EXPECT_EQ(width, 0u);
  const std::vector<uint8_t> junk = {1, 2, 3, 4, 5, 6, 7, 8};
  EXPECT_NE(engine::DecodeImageFile(junk.data(), junk.size(), width, height, rgba)
                .find("image header cannot be read"),
            std::string::npos);
}

// Every texture of the shared assets and of the hero decodes to stb_image's pixels.
TEST(PngFastPath, SharedTexturesMatchStbImage) {
  std::vector<engine::ModelData> models;
  const std::filesystem::path assets(WALKER_SHARED_ASSETS);
  if (std::filesystem::exists(assets)) {
    for (const auto& entry : std::filesystem::directory_iterator(assets)) {
      if (entry.path().extension() == ".glb")
        models.push_back(pipeline::CompileModel(entry.path().string()));
    }
  }
  const std::filesystem::path hero = std::filesystem::path(WALKER_CONTENT_DIR) / "hero.model";
  if (std::filesystem::exists(hero)) models.push_back(engine::ReadModelFile(hero.string()));
  size_t checked = 0;
  for (const engine::ModelData& model : models) {
    for (const engine::TextureData& texture : model.textures) {
      if (engine::ImageEncodingOf(texture.encoded.data(), texture.encoded.size()) !=
          engine::content_format::kPngEncoding)
        continue;
      std::vector<uint8_t> rgba;
      std::string problem;
      ASSERT_EQ(Fast(texture.encoded, texture.width, texture.height, rgba, problem),
                PngFastPathResult::kDecoded)
          << texture.name << ": " << problem;
      EXPECT_EQ(rgba, StbPixels(texture.encoded)) << texture.name;
      ++checked;
    }
  }
  if (checked == 0) GTEST_SKIP() << "no shared assets at " << assets << " and no hero.model";
  EXPECT_GE(checked, 5u);  // girl, greenman and its three props, the hero's
}

}  // namespace
