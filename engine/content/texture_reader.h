#pragma once
// TextureReader: the type reader of a model file's textures section, the runtime half of a pair
// whose offline half is pipeline::TextureWriter (tools/pipeline/texture_writer.h). Both name the
// section by content_format::kTextureSection and the layout by kTextureVersion, as the chapter's
// ContentTypeWriter names the ContentTypeReader that reads what it wrote.
//
// Layout: u32 count, then per texture its name, width, height, encoding tag (PNG or JPEG), byte
// count and the image file. The image is decoded to RGBA8 here, once per load, and must have the
// size and encoding its record states.

#include <cstdint>

#include "engine/content/byte_reader.h"
#include "engine/content/content_format.h"
#include "engine/content/model_data.h"

namespace engine {

struct TextureReader {
  static constexpr uint32_t kSection = content_format::kTextureSection;
  static constexpr uint16_t kVersion = content_format::kTextureVersion;
  // Fills into.textures; every count, size and image is checked before use.
  static void Read(ByteReader& in, ModelData& into);
};

}  // namespace engine
