#include "tools/pipeline/mesh_writer.h"

#include <meshoptimizer.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

#include "engine/content/vertex_quantization.h"

namespace pipeline {

namespace cf = engine::content_format;
namespace vq = engine::vertex_quantization;

namespace {

bool Finite(const engine::SkinnedVertex& v) {
  for (int c = 0; c < 3; ++c) {
    if (!std::isfinite(v.position[c]) || !std::isfinite(v.normal[c])) return false;
  }
  for (int c = 0; c < 4; ++c) {
    if (!std::isfinite(v.weights[c]) || (c < 2 && !std::isfinite(v.uv[c]))) return false;
  }
  return true;
}

// The largest distance, in texels of the largest texture at the largest UV tile, that quantising
// the UVs moves one.
float UvErrorTexels(const engine::ModelData& model, const glm::vec2& min, const glm::vec2& step) {
  float texels = 0.0f;
  for (const engine::TextureData& texture : model.textures)
    texels = std::max({texels, float(texture.width), float(texture.height)});
  float tile = 1.0f;
  for (const engine::MaterialData& material : model.materials)
    tile = std::max({tile, std::abs(material.uvTile.x), std::abs(material.uvTile.y)});
  float error = 0.0f;
  for (const engine::SkinnedVertex& v : model.vertices) {
    for (int c = 0; c < 2; ++c) {
      const float decoded = vq::Decode(vq::Encode(v.uv[c], min[c], step[c]), min[c], step[c]);
      error = std::max(error, std::abs(decoded - v.uv[c]));
    }
  }
  return error * texels * tile;
}

void Put16(uint8_t*& p, uint16_t v) {
  p[0] = uint8_t(v), p[1] = uint8_t(v >> 8);
  p += 2;
}

void PutF32(uint8_t*& p, float v) {
  uint32_t bits;
  std::memcpy(&bits, &v, 4);
  for (int i = 0; i < 4; ++i) p[i] = uint8_t(bits >> (8 * i));
  p += 4;
}

// The ranges the quantised positions and texture coordinates cover.
struct VertexRanges {
  glm::vec3 positionMin{0.0f}, positionMax{0.0f};
  glm::vec2 uvMin{0.0f}, uvMax{0.0f};
};

VertexRanges RangesOf(const std::vector<engine::SkinnedVertex>& vertices) {
  VertexRanges r;
  for (size_t i = 0; i < vertices.size(); ++i) {
    const engine::SkinnedVertex& v = vertices[i];
    r.positionMin = i == 0 ? v.position : glm::min(r.positionMin, v.position);
    r.positionMax = i == 0 ? v.position : glm::max(r.positionMax, v.position);
    r.uvMin = i == 0 ? v.uv : glm::min(r.uvMin, v.uv);
    r.uvMax = i == 0 ? v.uv : glm::max(r.uvMax, v.uv);
  }
  return r;
}

void WriteVertices(ByteWriter& out, const engine::ModelData& model, bool codecs) {
  const std::vector<engine::SkinnedVertex>& vertices = model.vertices;
  const std::string unwritable = MeshWriter::Unwritable(model);
  if (!unwritable.empty()) throw std::invalid_argument(unwritable);
  const VertexRanges ranges = RangesOf(vertices);
  const glm::vec3 &positionMin = ranges.positionMin, &positionMax = ranges.positionMax;
  const glm::vec2 &uvMin = ranges.uvMin, &uvMax = ranges.uvMax;
  bool wideJoints = model.skeleton.BoneCount() > 256;
  for (const engine::SkinnedVertex& v : vertices) {
    for (uint16_t joint : v.joints) wideJoints = wideJoints || joint > 255;
  }
  const glm::vec3 positionStep = vq::StepOf(positionMin, positionMax);
  const glm::vec2 uvStep = vq::StepOf(uvMin, uvMax);
  const bool floatUvs = UvErrorTexels(model, uvMin, uvStep) > vq::kMaxUvErrorTexels;
  const size_t recordSize = vq::RecordSize(floatUvs, wideJoints);

  std::vector<uint8_t> records(vertices.size() * recordSize);
  uint8_t* p = records.data();
  for (const engine::SkinnedVertex& v : vertices) {
    for (int c = 0; c < 3; ++c)
      Put16(p, vq::Encode(v.position[c], positionMin[c], positionStep[c]));
    int16_t normal[2];
    vq::EncodeOctahedral(v.normal, normal);
    Put16(p, uint16_t(normal[0]));
    Put16(p, uint16_t(normal[1]));
    for (int c = 0; c < 2; ++c) {
      if (floatUvs) {
        PutF32(p, v.uv[c]);
      } else {
        Put16(p, vq::Encode(v.uv[c], uvMin[c], uvStep[c]));
      }
    }
    for (uint16_t joint : v.joints) {
      if (wideJoints) {
        Put16(p, joint);
      } else {
        *p++ = uint8_t(joint);
      }
    }
    uint16_t weights[3];
    vq::EncodeWeights(v.weights, weights);
    for (uint16_t w : weights) Put16(p, w);
  }

  // The codec is kept only where it is smaller than the records themselves.
  std::vector<uint8_t> encoded;
  if (codecs && !vertices.empty()) {
    encoded.resize(meshopt_encodeVertexBufferBound(vertices.size(), recordSize));
    encoded.resize(meshopt_encodeVertexBuffer(encoded.data(), encoded.size(), records.data(),
                                              vertices.size(), recordSize));
  }
  const bool useCodec = codecs && !vertices.empty() && encoded.size() < records.size();

  out.U32(uint32_t(vertices.size()));
  out.U8(floatUvs ? vq::kUvFloat : vq::kUvQuantized);
  out.U8(wideJoints ? 2 : 1);
  out.U8(useCodec ? cf::kMeshoptVertices : cf::kRawVertices);
  out.U8(0);
  out.Vec(positionMin);
  out.Vec(positionMax);
  out.Vec(uvMin);
  out.Vec(uvMax);
  const std::vector<uint8_t>& stream = useCodec ? encoded : records;
  out.U32(uint32_t(stream.size()));
  out.Bytes(stream.data(), stream.size());
}

void WriteIndices(ByteWriter& out, const engine::ModelData& model, bool codecs) {
  const std::vector<uint32_t>& indices = model.indices;
  const bool narrow =
      std::all_of(indices.begin(), indices.end(), [](uint32_t i) { return i <= 0xFFFF; });
  std::vector<uint8_t> plain;
  for (uint32_t index : indices) {
    plain.push_back(uint8_t(index));
    plain.push_back(uint8_t(index >> 8));
    if (!narrow) plain.push_back(uint8_t(index >> 16)), plain.push_back(uint8_t(index >> 24));
  }
  // The index codec takes whole triangles, so every part must be triangles.
  bool triangles = codecs && !indices.empty();
  for (const engine::MeshPart& part : model.parts)
    triangles = triangles && part.indexCount % 3 == 0;
  triangles = triangles && indices.size() % 3 == 0;
  std::vector<uint8_t> encoded;
  if (triangles) {
    const uint32_t vertexCount =
        std::max<uint32_t>(1, *std::max_element(indices.begin(), indices.end()) + 1);
    encoded.resize(meshopt_encodeIndexBufferBound(indices.size(), vertexCount));
    encoded.resize(
        meshopt_encodeIndexBuffer(encoded.data(), encoded.size(), indices.data(), indices.size()));
  }
  const bool useCodec = triangles && encoded.size() < plain.size();
  out.U32(uint32_t(indices.size()));
  out.U8(useCodec ? cf::kMeshoptIndices : narrow ? cf::kIndices16 : cf::kIndices32);
  for (int i = 0; i < 3; ++i) out.U8(0);
  const std::vector<uint8_t>& stream = useCodec ? encoded : plain;
  out.U32(uint32_t(stream.size()));
  out.Bytes(stream.data(), stream.size());
}

}  // namespace

std::string MeshWriter::Unwritable(const engine::ModelData& model) {
  for (size_t i = 0; i < model.vertices.size(); ++i) {
    if (!Finite(model.vertices[i])) return "vertex " + std::to_string(i) + " is not finite";
  }
  const VertexRanges r = RangesOf(model.vertices);
  const glm::vec3 positionStep = vq::StepOf(r.positionMin, r.positionMax);
  const glm::vec2 uvStep = vq::StepOf(r.uvMin, r.uvMax);
  if (!std::isfinite(positionStep.x + positionStep.y + positionStep.z))
    return "vertex positions span more than a float can hold";
  if (!std::isfinite(uvStep.x + uvStep.y))
    return "texture coordinates span more than a float can hold";
  return "";
}

void MeshWriter::Write(ByteWriter& out, const engine::ModelData& model, const MeshCodecs& codecs) {
  out.Vec(model.boundsMin);
  out.Vec(model.boundsMax);
  WriteVertices(out, model, codecs.vertex);
  WriteIndices(out, model, codecs.index);
  out.U32(uint32_t(model.parts.size()));
  for (const engine::MeshPart& part : model.parts) {
    out.U32(part.firstIndex);
    out.U32(part.indexCount);
    out.U32(part.firstVertex);
    out.U32(part.vertexCount);
    out.U32(part.material);
    out.U32(0);  // extra index sets (levels of detail): none yet
  }
  out.U32(uint32_t(model.meshes.size()));
  for (const engine::MeshData& mesh : model.meshes) {
    out.String(mesh.name);
    out.U32(mesh.firstPart);
    out.U32(mesh.partCount);
  }
}

}  // namespace pipeline
