#include "tools/pipeline/mesh_order.h"

#include <cstdint>
#include <vector>

#include <meshoptimizer.h>

namespace pipeline {

void OptimizePartOrder(engine::ModelData& model, const engine::MeshPart& part, VertexOrder order) {
  if (part.indexCount < 3 || part.vertexCount == 0) return;
  unsigned int* indices = model.indices.data() + part.firstIndex;
  meshopt_optimizeVertexCache(indices, indices, part.indexCount, part.vertexCount);
  if (order == VertexOrder::kSource) return;

  // remap[old] = new, in first-use order; unused vertices get ~0u and go after the used ones, so
  // the part keeps its vertex count.
  std::vector<unsigned int> remap(part.vertexCount);
  unsigned int next = static_cast<unsigned int>(
      meshopt_optimizeVertexFetchRemap(remap.data(), indices, part.indexCount, part.vertexCount));
  for (unsigned int& target : remap) {
    if (target == ~0u) target = next++;
  }
  engine::SkinnedVertex* vertices = model.vertices.data() + part.firstVertex;
  const std::vector<engine::SkinnedVertex> source(vertices, vertices + part.vertexCount);
  for (uint32_t v = 0; v < part.vertexCount; ++v) vertices[remap[v]] = source[v];
  for (uint32_t i = 0; i < part.indexCount; ++i) indices[i] = remap[indices[i]];
}

}  // namespace pipeline
