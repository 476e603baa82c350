#pragma once
// MeshBuffer: a vertex array object holding SkinnedVertex data and 32-bit indices on the GPU.
//
// Static and skinned meshes share the one vertex layout of engine/content/model_data.h, so any
// effect can draw any mesh: attribute 0 position, 1 normal, 2 uv0, 3 bone indices (integers),
// 4 bone weights. Static effects simply ignore attributes 3 and 4.

#include <cstdint>
#include <vector>

#include "engine/content/model_data.h"

namespace engine {

namespace vertex_attribute {
constexpr unsigned kPosition = 0;
constexpr unsigned kNormal = 1;
constexpr unsigned kUv0 = 2;
constexpr unsigned kBoneIndices = 3;
constexpr unsigned kBoneWeights = 4;
}  // namespace vertex_attribute

class MeshBuffer {
 public:
  MeshBuffer(const std::vector<SkinnedVertex>& vertices, const std::vector<uint32_t>& indices);
  ~MeshBuffer();
  MeshBuffer(const MeshBuffer&) = delete;
  MeshBuffer& operator=(const MeshBuffer&) = delete;

  void Bind() const;
  // Draws `indexCount` indices from `firstIndex`, offset by `baseVertex` (a MeshPart's range).
  void DrawRange(uint32_t firstIndex, uint32_t indexCount, uint32_t baseVertex) const;
  void DrawAll() const { DrawRange(0, indexCount_, 0); }
  uint32_t IndexCount() const { return indexCount_; }
  unsigned VertexArray() const { return vao_; }

 private:
  unsigned vao_ = 0;
  unsigned vertexBuffer_ = 0;
  unsigned indexBuffer_ = 0;
  uint32_t indexCount_ = 0;
};

}  // namespace engine
