#pragma once
// MeshReader: the type reader of a model file's mesh section, the runtime half of a pair whose
// offline half is pipeline::MeshWriter (tools/pipeline/mesh_writer.h). Both name the section by
// content_format::kMeshSection and the layout by kMeshVersion, as the chapter's ContentTypeWriter
// names the ContentTypeReader that reads what it wrote.
//
// Layout: the bounds, the vertex records (content_format::kVertexRecordSize each), the indices,
// the parts (index and vertex ranges, material) and the named meshes (runs of parts). Read after
// the skeleton and materials, so joint and material indices are checked.

#include <cstdint>

#include "engine/content/byte_reader.h"
#include "engine/content/content_format.h"
#include "engine/content/model_data.h"

namespace engine {

struct MeshReader {
  static constexpr uint32_t kSection = content_format::kMeshSection;
  static constexpr uint16_t kVersion = content_format::kMeshVersion;
  // Fills the vertices, indices, parts, meshes and bounds of `into`.
  static void Read(ByteReader& in, ModelData& into);
};

}  // namespace engine
