// Type reader for the mesh section: vertices, indices, parts and meshes.
#include <cmath>

#include "engine/content/content_format.h"
#include "engine/content/type_readers.h"

namespace engine {

namespace cf = content_format;

namespace {

bool Finite(const float* v, int n) {
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(v[i])) return false;
  }
  return true;
}

}  // namespace

void ReadMeshes(ByteReader& in, ModelData& model) {
  const uint32_t boneCount = uint32_t(model.skeleton.BoneCount());
  model.boundsMin = in.FiniteVec3("bounds");
  model.boundsMax = in.FiniteVec3("bounds");

  uint32_t vertexCount = in.Count("vertex count", cf::kMaxVertices, cf::kVertexRecordSize);
  uint64_t verticesAt = in.Offset();
  const uint8_t* records = in.Take(size_t(vertexCount) * cf::kVertexRecordSize, "vertices");
  model.vertices.resize(vertexCount);
  for (uint32_t i = 0; i < vertexCount; ++i) {
    const uint8_t* p = records + size_t(i) * cf::kVertexRecordSize;
    uint64_t at = verticesAt + uint64_t(i) * cf::kVertexRecordSize;
    SkinnedVertex& v = model.vertices[i];
    float f[8];
    for (int c = 0; c < 8; ++c) f[c] = LoadF32(p + 4 * c);
    float w[4];
    for (int c = 0; c < 4; ++c) w[c] = LoadF32(p + 40 + 4 * c);
    if (!Finite(f, 8) || !Finite(w, 4)) {
      in.FailAt(at, "vertex " + std::to_string(i) + " is not finite");
    }
    v.position = glm::vec3(f[0], f[1], f[2]);
    v.normal = glm::vec3(f[3], f[4], f[5]);
    v.uv = glm::vec2(f[6], f[7]);
    for (int c = 0; c < 4; ++c) {
      v.joints[c] = LoadU16(p + 32 + 2 * c);
      if (v.joints[c] >= boneCount) {
        in.FailAt(at + 32 + 2 * c, "vertex " + std::to_string(i) + " joint index " +
                                       std::to_string(v.joints[c]) + " is out of range (" +
                                       std::to_string(boneCount) + " bones)");
      }
      if (w[c] < 0.0f) in.FailAt(at + 40, "vertex " + std::to_string(i) + " has a negative weight");
    }
    v.weights = glm::vec4(w[0], w[1], w[2], w[3]);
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
