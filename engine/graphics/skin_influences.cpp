#include "engine/graphics/skin_influences.h"

namespace engine {

int VertexInfluences(const SkinnedVertex& vertex) {
  const glm::vec4& w = vertex.weights;
  // Evaluated in the shaders' order, so a fourth weight the GPU sees as non-zero counts here too.
  const float fourth = 1.0f - w.x - w.y - w.z;
  if (fourth != 0.0f) return 4;
  if (w.z != 0.0f) return 3;
  if (w.y != 0.0f) return 2;
  return 1;
}

int PartSkinVariant(const ModelData& model, const MeshPart& part) {
  // The vertices a draw of the part reads are the ones its indices name, relative to firstVertex.
  const uint64_t indexEnd = uint64_t(part.firstIndex) + part.indexCount;
  if (indexEnd > model.indices.size()) return 4;
  int widest = 1;
  for (uint64_t i = part.firstIndex; i < indexEnd && widest < 4; ++i) {
    const uint64_t vertex = uint64_t(part.firstVertex) + model.indices[i];
    if (vertex >= model.vertices.size()) return 4;
    const int influences = VertexInfluences(model.vertices[vertex]);
    if (influences > widest) widest = influences;
  }
  for (int variant : kSkinVariants) {
    if (variant >= widest) return variant;
  }
  return 4;
}

}  // namespace engine
