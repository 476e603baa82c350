#pragma once
// MeshReader: the type reader of a model file's mesh section, the runtime half of a pair whose
// offline half is pipeline::MeshWriter (tools/pipeline/mesh_writer.h). Both name the section by
// content_format::kMeshSection and the layout by kMeshVersion, as the chapter's ContentTypeWriter
// names the ContentTypeReader that reads what it wrote.
//
// Layout (v2; every vertex quantised as vertex_quantization.h describes):
//   f32 x6 bounds (bind pose, model space: ModelData::boundsMin/Max)
//   u32 vertex count | u8 uv encoding (0 16-bit, 1 f32) | u8 joint width (1 or 2 bytes)
//   | u8 vertex encoding (0 raw records, 1 meshoptimizer's vertex codec) | u8 0
//   f32 x6 position range (min, max: the quantisation box of the stored positions, which are not
//   skinned and so need not lie in the bounds) | f32 x4 uv range (min, max)
//   u32 vertex stream length | the stream (raw: vertex count x RecordSize() bytes)
//   u32 index count | u8 index encoding (0 u16, 1 u32, 2 meshoptimizer's index codec) | u8 0 x3
//   u32 index stream length | the stream
//   u32 part count | per part: first index, index count, first vertex, vertex count, material,
//   extra index sets (u32 each; the last is room for levels of detail and must be 0 for now)
//   u32 mesh count | per mesh: name, first part, part count
// Read after the skeleton and materials, so joint and material indices are checked; every index
// is checked against its part after decoding.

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
