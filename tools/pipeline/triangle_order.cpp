#include "tools/pipeline/triangle_order.h"

#include <meshoptimizer.h>

namespace pipeline {

void OptimizeTriangleOrder(engine::ModelData& model, const engine::MeshPart& part) {
  if (part.indexCount < 3 || part.vertexCount == 0) return;
  unsigned int* indices = model.indices.data() + part.firstIndex;
  meshopt_optimizeVertexCache(indices, indices, part.indexCount, part.vertexCount);
}

}  // namespace pipeline
