#pragma once
// MaterialReader: the type reader of a model file's materials section, the runtime half of a pair
// whose offline half is pipeline::MaterialWriter (tools/pipeline/material_writer.h). Both name the
// section by content_format::kMaterialSection and the layout by kMaterialVersion, as the chapter's
// ContentTypeWriter names the ContentTypeReader that reads what it wrote.
//
// Layout: u32 count, then per material its name, diffuse RGBA, specular RGB and power, texture
// index (-1 for none) and UV tiling. Read after the textures, so each texture index is checked.

#include <cstdint>

#include "engine/content/byte_reader.h"
#include "engine/content/content_format.h"
#include "engine/content/model_data.h"

namespace engine {

struct MaterialReader {
  static constexpr uint32_t kSection = content_format::kMaterialSection;
  static constexpr uint16_t kVersion = content_format::kMaterialVersion;
  // Fills into.materials; needs into.textures read.
  static void Read(ByteReader& in, ModelData& into);
};

}  // namespace engine
