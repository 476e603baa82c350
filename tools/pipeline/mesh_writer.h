#pragma once
// MeshWriter: the type writer of a model file's mesh section, the offline half of the pair whose
// runtime half, engine::MeshReader (engine/content/mesh_reader.h), documents the layout. The writer
// names its reader (RuntimeReader), as the chapter's ContentTypeWriter names its ContentTypeReader,
// and the section is written under that reader's tag and version.

#include <string>

#include "engine/content/mesh_reader.h"
#include "engine/content/model_data.h"
#include "tools/pipeline/byte_writer.h"

namespace pipeline {

// Which streams meshoptimizer's codecs may compress; each is kept only where it is smaller, else
// the stream is stored raw. Both are off by default: they save a further 10-40% of the mesh, but
// decoding costs 10-20% of an untextured model's load (docs/content-pipeline.md).
struct MeshCodecs {
  bool vertex = false;
  bool index = false;
};

struct MeshWriter {
  using RuntimeReader = engine::MeshReader;
  // Why the vertices cannot be quantised (a value that is not finite, or positions or texture
  // coordinates spread wider than a float holds), or "" when they can. The processor asks first,
  // so a source that gets here reaches its user as a ContentError naming the file.
  static std::string Unwritable(const engine::ModelData& model);
  // Quantises the vertices (engine/content/vertex_quantization.h) and writes the section. Throws
  // std::invalid_argument with Unwritable's answer when that is not empty.
  static void Write(ByteWriter& out, const engine::ModelData& model, const MeshCodecs& codecs = {});
};

}  // namespace pipeline
