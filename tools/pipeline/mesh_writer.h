#pragma once
// MeshWriter: the type writer of a model file's mesh section, the offline half of the pair whose
// runtime half, engine::MeshReader (engine/content/mesh_reader.h), documents the layout. The writer
// names its reader (RuntimeReader), as the chapter's ContentTypeWriter names its ContentTypeReader,
// and the section is written under that reader's tag and version.

#include "engine/content/mesh_reader.h"
#include "engine/content/model_data.h"
#include "tools/pipeline/byte_writer.h"

namespace pipeline {

struct MeshWriter {
  using RuntimeReader = engine::MeshReader;
  // Quantises the vertices; `codecs` lets meshoptimizer's codecs compress the streams where that
  // is smaller.
  static void Write(ByteWriter& out, const engine::ModelData& model, bool codecs = true);
};

}  // namespace pipeline
