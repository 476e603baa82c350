#pragma once
// MaterialWriter: the type writer of a model file's material section, the offline half of the pair
// whose runtime half, engine::MaterialReader (engine/content/material_reader.h), documents the
// layout. The writer names its reader (RuntimeReader), as the chapter's ContentTypeWriter names its
// ContentTypeReader, and the section is written under that reader's tag and version.

#include "engine/content/material_reader.h"
#include "engine/content/model_data.h"
#include "tools/pipeline/byte_writer.h"

namespace pipeline {

struct MaterialWriter {
  using RuntimeReader = engine::MaterialReader;
  static void Write(ByteWriter& out, const engine::ModelData& model);
};

}  // namespace pipeline
