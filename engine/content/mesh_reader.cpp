#include "engine/content/mesh_reader.h"

#include <meshoptimizer.h>

#include <cmath>
#include <string>
#include <vector>

#include "engine/content/vertex_quantization.h"

namespace engine {

namespace cf = content_format;
namespace vq = vertex_quantization;

namespace {

// meshoptimizer's codecs cannot shrink data past these ratios (the vertex codec spends at least 2
// bits per byte column per 16 vertices, the index codec a byte per triangle); a shorter stream
// claiming more is refused before anything is allocated.
constexpr uint64_t kMaxVertexCodecRatio = 64;
constexpr uint64_t kMinIndexCodecBytesPerTriangle = 1;

void ExpectZero(ByteReader& in, const char* what) {
  const uint64_t at = in.Offset();
  if (in.U8(what) != 0) in.FailAt(at, std::string(what) + " is not 0");
}

// A range stored as min then max: finite, min <= max, and a finite extent.
template <typename Vec>
void ReadRange(ByteReader& in, const char* what, Vec& min, Vec& max) {
  const uint64_t at = in.Offset();
  for (int i = 0; i < Vec::length(); ++i) min[i] = in.FiniteF32(what);
  for (int i = 0; i < Vec::length(); ++i) max[i] = in.FiniteF32(what);
  for (int i = 0; i < Vec::length(); ++i) {
    if (!(min[i] <= max[i]) || !std::isfinite(max[i] - min[i])) {
      in.FailAt(at, std::string(what) + " is inverted or too wide on axis " + std::to_string(i));
    }
  }
}

struct QuantisedStream {
  const uint8_t* records;
  uint64_t at;       // the stream's offset in the file
  bool fileOffsets;  // raw records: a record's error names its own offset, else the stream's
  glm::vec3 positionMin, positionStep;
  glm::vec2 uvMin, uvStep;
};

// The records' values, without checks (any code decodes to a finite value but float UVs), into
// `vertices`; returns false when a check below would fail, which then finds the vertex.
template <bool kFloatUvs, bool kWideJoints>
bool DecodeRecords(const QuantisedStream& s, uint32_t boneCount,
                   std::vector<SkinnedVertex>& vertices) {
  constexpr size_t kRecordSize = vq::RecordSize(kFloatUvs, kWideJoints);
  uint32_t bad = 0;
  glm::vec3 normals[4];
  for (size_t i = 0; i < vertices.size(); ++i) {
    const uint8_t* p = s.records + i * kRecordSize;
    SkinnedVertex& v = vertices[i];
    for (int c = 0; c < 3; ++c)
      v.position[c] = vq::Decode(LoadU16(p + 2 * c), s.positionMin[c], s.positionStep[c]);
    // Normals four at a time where four are left, else one by one.
    if (i % 4 == 0 && i + 4 <= vertices.size()) {
      int16_t x[4], y[4];
      for (size_t k = 0; k < 4; ++k) {
        x[k] = int16_t(LoadU16(p + k * kRecordSize + 6));
        y[k] = int16_t(LoadU16(p + k * kRecordSize + 8));
      }
      vq::DecodeOctahedral4(x, y, normals);
    }
    v.normal = i + 4 - i % 4 <= vertices.size()
                   ? normals[i % 4]
                   : vq::DecodeOctahedral(int16_t(LoadU16(p + 6)), int16_t(LoadU16(p + 8)));
    p += 10;
    if constexpr (kFloatUvs) {
      v.uv = glm::vec2(LoadF32(p), LoadF32(p + 4));
      bad |= uint32_t(!AllFinite(&v.uv.x, 2));
      p += 8;
    } else {
      for (int c = 0; c < 2; ++c) v.uv[c] = vq::Decode(LoadU16(p + 2 * c), s.uvMin[c], s.uvStep[c]);
      p += 4;
    }
    for (int c = 0; c < 4; ++c) {
      v.joints[c] = kWideJoints ? LoadU16(p + 2 * c) : p[c];
      bad |= uint32_t(v.joints[c] >= boneCount);
    }
    p += kWideJoints ? 8 : 4;
    const uint16_t weightCodes[3] = {LoadU16(p), LoadU16(p + 2), LoadU16(p + 4)};
    bad |= uint32_t(!vq::DecodeWeights(weightCodes, v.weights));
  }
  return bad == 0;
}

// Names the first vertex that failed a check of DecodeRecords.
[[noreturn]] void FailVertex(ByteReader& in, const QuantisedStream& s, size_t recordSize,
                             bool floatUvs, uint32_t boneCount,
                             const std::vector<SkinnedVertex>& vertices) {
  for (size_t i = 0; i < vertices.size(); ++i) {
    const SkinnedVertex& v = vertices[i];
    const uint64_t at = s.fileOffsets ? s.at + i * recordSize : s.at;
    if (floatUvs && !AllFinite(&v.uv.x, 2))
      in.FailAt(at, "vertex " + std::to_string(i) + " uv is not finite");
    for (uint16_t joint : v.joints) {
      if (joint >= boneCount) {
        in.FailAt(at, "vertex " + std::to_string(i) + " joint index " + std::to_string(joint) +
                          " is out of range (" + std::to_string(boneCount) + " bones)");
      }
    }
    const uint8_t* weights = s.records + i * recordSize + recordSize - 6;
    const uint16_t weightCodes[3] = {LoadU16(weights), LoadU16(weights + 2), LoadU16(weights + 4)};
    glm::vec4 unused;
    if (!vq::DecodeWeights(weightCodes, unused))
      in.FailAt(at, "vertex " + std::to_string(i) + " weights sum past 1");
  }
  in.FailAt(s.at, "a vertex failed a check");  // not reached: DecodeRecords found one
}

void DecodeVertices(ByteReader& in, const QuantisedStream& s, bool floatUvs, bool wideJoints,
                    uint32_t boneCount, std::vector<SkinnedVertex>& vertices) {
  const bool good = floatUvs ? (wideJoints ? DecodeRecords<true, true>(s, boneCount, vertices)
                                           : DecodeRecords<true, false>(s, boneCount, vertices))
                             : (wideJoints ? DecodeRecords<false, true>(s, boneCount, vertices)
                                           : DecodeRecords<false, false>(s, boneCount, vertices));
  if (!good) FailVertex(in, s, vq::RecordSize(floatUvs, wideJoints), floatUvs, boneCount, vertices);
}

}  // namespace

void MeshReader::Read(ByteReader& in, ModelData& model) {
  const uint32_t boneCount = uint32_t(model.skeleton.BoneCount());
  model.boundsMin = in.FiniteVec3("bounds");
  model.boundsMax = in.FiniteVec3("bounds");

  const uint64_t countAt = in.Offset();
  const uint32_t vertexCount = in.Count("vertex count", cf::kMaxVertices, 0);
  uint64_t at = in.Offset();
  const uint8_t uvEncoding = in.U8("uv encoding");
  if (uvEncoding != vq::kUvQuantized && uvEncoding != vq::kUvFloat) {
    in.FailAt(at, "unknown uv encoding " + std::to_string(uvEncoding));
  }
  at = in.Offset();
  const uint8_t jointBytes = in.U8("joint width");
  if (jointBytes != 1 && jointBytes != 2) {
    in.FailAt(at, "joint width " + std::to_string(jointBytes) + " is not 1 or 2 bytes");
  }
  at = in.Offset();
  const uint8_t vertexEncoding = in.U8("vertex encoding");
  if (vertexEncoding != cf::kRawVertices && vertexEncoding != cf::kMeshoptVertices) {
    in.FailAt(at, "unknown vertex encoding " + std::to_string(vertexEncoding));
  }
  ExpectZero(in, "mesh reserved byte");
  glm::vec3 positionMin, positionMax;
  ReadRange(in, "position range", positionMin, positionMax);
  glm::vec2 uvMin, uvMax;
  ReadRange(in, "uv range", uvMin, uvMax);
  const bool floatUvs = uvEncoding == vq::kUvFloat, wideJoints = jointBytes == 2;
  const size_t recordSize = vq::RecordSize(floatUvs, wideJoints);
  const uint64_t rawBytes = uint64_t(vertexCount) * recordSize;

  const uint32_t vertexBytes = in.U32("vertex stream length");
  if (vertexEncoding == cf::kRawVertices ? vertexBytes != rawBytes
                                         : vertexBytes < rawBytes / kMaxVertexCodecRatio) {
    in.FailAt(countAt, "vertex count " + std::to_string(vertexCount) +
                           " does not fit the vertex stream's " + std::to_string(vertexBytes) +
                           " bytes");
  }
  const uint64_t streamAt = in.Offset();
  const uint8_t* stream = in.Take(vertexBytes, "vertex stream");
  std::vector<uint8_t> decoded;
  const uint8_t* records = stream;
  if (vertexEncoding == cf::kMeshoptVertices) {
    decoded.resize(size_t(rawBytes));
    if (meshopt_decodeVertexBuffer(decoded.data(), vertexCount, recordSize, stream, vertexBytes) !=
        0) {
      in.FailAt(streamAt, "vertex stream does not decode (meshoptimizer codec)");
    }
    records = decoded.data();
  }
  model.vertices.resize(vertexCount);
  const QuantisedStream quantised{records,
                                  streamAt,
                                  vertexEncoding == cf::kRawVertices,
                                  positionMin,
                                  vq::StepOf(positionMin, positionMax),
                                  uvMin,
                                  vq::StepOf(uvMin, uvMax)};
  DecodeVertices(in, quantised, floatUvs, wideJoints, boneCount, model.vertices);

  const uint64_t indexCountAt = in.Offset();
  const uint32_t indexCount = in.Count("index count", cf::kMaxIndices, 0);
  at = in.Offset();
  const uint8_t indexEncoding = in.U8("index encoding");
  for (int i = 0; i < 3; ++i) ExpectZero(in, "mesh reserved byte");
  const uint32_t indexBytes = in.U32("index stream length");
  if (indexEncoding > cf::kMeshoptIndices) {
    in.FailAt(at, "unknown index encoding " + std::to_string(indexEncoding));
  }
  if (indexEncoding == cf::kMeshoptIndices && indexCount % 3 != 0) {
    in.FailAt(at, "index count " + std::to_string(indexCount) +
                      " is not whole triangles, which the index codec needs");
  }
  const uint64_t expected = uint64_t(indexCount) * (indexEncoding == cf::kIndices16 ? 2 : 4);
  if (indexEncoding == cf::kMeshoptIndices
          ? indexBytes < indexCount / 3 * kMinIndexCodecBytesPerTriangle
          : indexBytes != expected) {
    in.FailAt(indexCountAt, "index count " + std::to_string(indexCount) +
                                " does not fit the index stream's " + std::to_string(indexBytes) +
                                " bytes");
  }
  const uint64_t indicesAt = in.Offset();
  const uint8_t* indexStream = in.Take(indexBytes, "index stream");
  model.indices.resize(indexCount);
  if (indexEncoding == cf::kMeshoptIndices) {
    if (indexCount != 0 && meshopt_decodeIndexBuffer(model.indices.data(), indexCount, 4,
                                                     indexStream, indexBytes) != 0) {
      in.FailAt(indicesAt, "index stream does not decode (meshoptimizer codec)");
    }
  } else if (indexEncoding == cf::kIndices16) {
    for (uint32_t i = 0; i < indexCount; ++i) model.indices[i] = LoadU16(indexStream + 2 * i);
  } else {
    CopyWords(model.indices.data(), indexStream, indexCount);
  }
  // Where an index's error points: its own bytes when stored plain, else the stream's start.
  const uint64_t indexWidth = indexEncoding == cf::kIndices16 ? 2 : 4;
  auto indexAt = [&](uint32_t i) {
    return indexEncoding == cf::kMeshoptIndices ? indicesAt : indicesAt + indexWidth * i;
  };

  const uint32_t partCount = in.Count("part count", cf::kMaxParts, cf::kPartRecordSize);
  model.parts.resize(partCount);
  for (uint32_t p = 0; p < partCount; ++p) {
    MeshPart& part = model.parts[p];
    at = in.Offset();
    part.firstIndex = in.U32("part first index");
    part.indexCount = in.U32("part index count");
    part.firstVertex = in.U32("part first vertex");
    part.vertexCount = in.U32("part vertex count");
    part.material = in.U32("part material");
    const uint32_t extraIndexSets = in.U32("part extra index sets");
    if (uint64_t(part.firstIndex) + part.indexCount > indexCount) {
      in.FailAt(at, "part index range runs past the index buffer");
    }
    if (uint64_t(part.firstVertex) + part.vertexCount > vertexCount) {
      in.FailAt(at + 8, "part vertex range runs past the vertex buffer");
    }
    if (part.material >= model.materials.size()) {
      in.FailAt(at + 16, "part material " + std::to_string(part.material) + " is out of range");
    }
    if (extraIndexSets != 0) {
      in.FailAt(at + 20, "part " + std::to_string(p) + " has " + std::to_string(extraIndexSets) +
                             " extra index sets (this build reads none)");
    }
    for (uint32_t i = part.firstIndex; i < part.firstIndex + part.indexCount; ++i) {
      if (model.indices[i] >= part.vertexCount) {
        in.FailAt(indexAt(i), "index " + std::to_string(model.indices[i]) + " is past its part's " +
                                  std::to_string(part.vertexCount) + " vertices");
      }
    }
  }

  const uint32_t meshCount = in.Count("mesh count", cf::kMaxMeshes, 12);
  model.meshes.resize(meshCount);
  for (MeshData& mesh : model.meshes) {
    mesh.name = in.String("mesh name");
    at = in.Offset();
    mesh.firstPart = in.U32("mesh first part");
    mesh.partCount = in.U32("mesh part count");
    if (uint64_t(mesh.firstPart) + mesh.partCount > partCount) {
      in.FailAt(at, "mesh '" + mesh.name + "' part range runs past the part list");
    }
  }
  in.ExpectEnd("the mesh section");
}

}  // namespace engine
