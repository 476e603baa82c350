#pragma once
// TextureWriter: the type writer of a model file's texture section, the offline half of the pair
// whose runtime half, engine::TextureReader (engine/content/texture_reader.h), documents the
// layout. The writer names its reader (RuntimeReader), as the chapter's ContentTypeWriter names its
// ContentTypeReader, and the section is written under that reader's tag and version.
//
// A texture keeps the image file it came with; one built in memory (pixels only) is PNG-encoded
// here. Throws std::invalid_argument for pixels that do not match the texture's size.

#include "engine/content/model_data.h"
#include "engine/content/texture_reader.h"
#include "tools/pipeline/byte_writer.h"

namespace pipeline {

struct TextureWriter {
  using RuntimeReader = engine::TextureReader;
  static void Write(ByteWriter& out, const engine::ModelData& model);
};

}  // namespace pipeline
