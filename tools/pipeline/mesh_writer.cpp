#include "tools/pipeline/mesh_writer.h"

namespace pipeline {

void MeshWriter::Write(ByteWriter& out, const engine::ModelData& model) {
  out.Vec(model.boundsMin);
  out.Vec(model.boundsMax);
  out.U32(uint32_t(model.vertices.size()));
  for (const engine::SkinnedVertex& v : model.vertices) {
    out.Vec(v.position);
    out.Vec(v.normal);
    out.Vec(v.uv);
    for (uint16_t joint : v.joints) out.U16(joint);
    out.Vec(v.weights);
  }
  out.U32(uint32_t(model.indices.size()));
  for (uint32_t index : model.indices) out.U32(index);
  out.U32(uint32_t(model.parts.size()));
  for (const engine::MeshPart& part : model.parts) {
    out.U32(part.firstIndex);
    out.U32(part.indexCount);
    out.U32(part.firstVertex);
    out.U32(part.vertexCount);
    out.U32(part.material);
  }
  out.U32(uint32_t(model.meshes.size()));
  for (const engine::MeshData& mesh : model.meshes) {
    out.String(mesh.name);
    out.U32(mesh.firstPart);
    out.U32(mesh.partCount);
  }
}

}  // namespace pipeline
