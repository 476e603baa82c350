#include "engine/content/mesh_reader.h"

#include <cstring>

namespace engine {

namespace cf = content_format;

void MeshReader::Read(ByteReader& in, ModelData& model) {
  const uint32_t boneCount = uint32_t(model.skeleton.BoneCount());
  model.boundsMin = in.FiniteVec3("bounds");
  model.boundsMax = in.FiniteVec3("bounds");

  uint32_t vertexCount = in.Count("vertex count", cf::kMaxVertices, cf::kVertexRecordSize);
  uint64_t verticesAt = in.Offset();
  const uint8_t* records = in.Take(size_t(vertexCount) * cf::kVertexRecordSize, "vertices");
  model.vertices.resize(vertexCount);
  if (vertexCount == 0) {
    // nothing to copy (and data() may be null)
  } else if (kHostLittleEndian && sizeof(SkinnedVertex) == cf::kVertexRecordSize) {
    std::memcpy(model.vertices.data(), records, size_t(vertexCount) * cf::kVertexRecordSize);
  } else {
    for (uint32_t i = 0; i < vertexCount; ++i) {
      const uint8_t* p = records + size_t(i) * cf::kVertexRecordSize;
      SkinnedVertex& v = model.vertices[i];
      CopyWords(&v.position.x, p, 3);
      CopyWords(&v.normal.x, p + 12, 3);
      CopyWords(&v.uv.x, p + 24, 2);
      for (int c = 0; c < 4; ++c) v.joints[c] = LoadU16(p + 32 + 2 * c);
      CopyWords(&v.weights.x, p + 40, 4);
    }
  }
  for (uint32_t i = 0; i < vertexCount; ++i) {
    const SkinnedVertex& v = model.vertices[i];
    const uint64_t at = verticesAt + uint64_t(i) * cf::kVertexRecordSize;
    if (!AllFinite(&v.position.x, 3) || !AllFinite(&v.normal.x, 3) || !AllFinite(&v.uv.x, 2) ||
        !AllFinite(&v.weights.x, 4)) {
      in.FailAt(at, "vertex " + std::to_string(i) + " is not finite");
    }
    for (int c = 0; c < 4; ++c) {
      if (v.joints[c] >= boneCount) {
        in.FailAt(at + 32 + 2 * c, "vertex " + std::to_string(i) + " joint index " +
                                       std::to_string(v.joints[c]) + " is out of range (" +
                                       std::to_string(boneCount) + " bones)");
      }
      if (v.weights[c] < 0.0f)
        in.FailAt(at + 40, "vertex " + std::to_string(i) + " has a negative weight");
    }
  }

  uint32_t indexCount = in.Count("index count", cf::kMaxIndices, 4);
  const uint64_t indicesAt = in.Offset();
  const uint8_t* indexBytes = in.Take(size_t(indexCount) * 4, "indices");
  model.indices.resize(indexCount);
  for (uint32_t i = 0; i < indexCount; ++i) model.indices[i] = LoadU32(indexBytes + 4 * size_t(i));

  uint32_t partCount = in.Count("part count", cf::kMaxParts, cf::kPartRecordSize);
  model.parts.resize(partCount);
  for (MeshPart& part : model.parts) {
    uint64_t at = in.Offset();
    part.firstIndex = in.U32("part first index");
    part.indexCount = in.U32("part index count");
    part.firstVertex = in.U32("part first vertex");
    part.vertexCount = in.U32("part vertex count");
    part.material = in.U32("part material");
    if (uint64_t(part.firstIndex) + part.indexCount > indexCount) {
      in.FailAt(at, "part index range runs past the index buffer");
    }
    if (uint64_t(part.firstVertex) + part.vertexCount > vertexCount) {
      in.FailAt(at + 8, "part vertex range runs past the vertex buffer");
    }
    if (part.material >= model.materials.size()) {
      in.FailAt(at + 16, "part material " + std::to_string(part.material) + " is out of range");
    }
    for (uint32_t i = part.firstIndex; i < part.firstIndex + part.indexCount; ++i) {
      if (model.indices[i] >= part.vertexCount) {
        in.FailAt(indicesAt + 4 * uint64_t(i), "index " + std::to_string(model.indices[i]) +
                                                   " is past its part's " +
                                                   std::to_string(part.vertexCount) + " vertices");
      }
    }
  }

  uint32_t meshCount = in.Count("mesh count", cf::kMaxMeshes, 12);
  model.meshes.resize(meshCount);
  for (MeshData& mesh : model.meshes) {
    mesh.name = in.String("mesh name");
    uint64_t at = in.Offset();
    mesh.firstPart = in.U32("mesh first part");
    mesh.partCount = in.U32("mesh part count");
    if (uint64_t(mesh.firstPart) + mesh.partCount > partCount) {
      in.FailAt(at, "mesh '" + mesh.name + "' part range runs past the part list");
    }
  }
  in.ExpectEnd("the mesh section");
}

}  // namespace engine
