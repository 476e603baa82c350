#include "engine/graphics/mesh_lod.h"

#include <algorithm>

#include <meshoptimizer.h>

namespace engine {

std::vector<int> TriangleRegions(const ModelData& model, const MeshPart& part) {
  std::vector<int> regions(part.indexCount / 3, 0);
  // Summed weights per bone over a triangle's three corners; few bones touch one triangle.
  std::pair<int, float> sums[12];
  for (size_t t = 0; t < regions.size(); ++t) {
    int used = 0;
    for (int corner = 0; corner < 3; ++corner) {
      const uint32_t local = model.indices[part.firstIndex + 3 * t + corner];
      const SkinnedVertex& vertex = model.vertices[part.firstVertex + local];
      for (int i = 0; i < 4; ++i) {
        if (!(vertex.weights[i] > 0.0f)) continue;
        int slot = 0;
        while (slot < used && sums[slot].first != vertex.joints[i]) ++slot;
        if (slot == used) sums[used++] = {vertex.joints[i], 0.0f};
        sums[slot].second += vertex.weights[i];
      }
    }
    int best = 0;
    for (int slot = 1; slot < used; ++slot) {
      // Ties go to the lower bone index, so the split does not depend on corner order.
      if (sums[slot].second > sums[best].second ||
          (sums[slot].second == sums[best].second && sums[slot].first < sums[best].first)) {
        best = slot;
      }
    }
    regions[t] = used > 0 ? sums[best].first : -1;
  }
  return regions;
}

std::map<int, std::vector<uint32_t>> IndicesByRegion(const ModelData& model, const MeshPart& part) {
  const std::vector<int> regions = TriangleRegions(model, part);
  const uint32_t* partIndices = model.indices.data() + part.firstIndex;
  std::map<int, std::vector<uint32_t>> regionIndices;
  for (size_t t = 0; t < regions.size(); ++t) {
    std::vector<uint32_t>& list = regionIndices[regions[t]];
    list.insert(list.end(), partIndices + 3 * t, partIndices + 3 * t + 3);
  }
  return regionIndices;
}

std::vector<uint32_t> SimplifyPart(const ModelData& model, const MeshPart& part,
                                   float triangleRatio, bool boneRegions, float maxError) {
  const uint32_t* partIndices = model.indices.data() + part.firstIndex;
  if (triangleRatio >= 1.0f || part.indexCount < 3 || part.vertexCount == 0) {
    return std::vector<uint32_t>(partIndices, partIndices + part.indexCount);
  }
  const std::map<int, std::vector<uint32_t>> regionIndices =
      boneRegions
          ? IndicesByRegion(model, part)
          : std::map<int, std::vector<uint32_t>>{
                {0, std::vector<uint32_t>(partIndices, partIndices + part.indexCount / 3 * 3)}};
  const float* positions = &model.vertices[part.firstVertex].position.x;
  std::vector<uint32_t> result, simplified;
  for (const auto& [region, indices] : regionIndices) {
    const size_t target = static_cast<size_t>(indices.size() / 3 * triangleRatio) * 3;
    simplified.resize(indices.size());
    const size_t count =
        meshopt_simplify(simplified.data(), indices.data(), indices.size(), positions,
                         part.vertexCount, sizeof(SkinnedVertex), std::max<size_t>(target, 3),
                         maxError, meshopt_SimplifyLockBorder, nullptr);
    result.insert(result.end(), simplified.begin(), simplified.begin() + count);
  }
  // Reorder for the post-transform vertex cache: a software renderer shades a vertex again on
  // every cache miss.
  meshopt_optimizeVertexCache(result.data(), result.data(), result.size(), part.vertexCount);
  return result;
}

bool PartInRange(const ModelData& model, const MeshPart& part) {
  if (static_cast<size_t>(part.firstIndex) + part.indexCount > model.indices.size()) return false;
  if (static_cast<size_t>(part.firstVertex) + part.vertexCount > model.vertices.size())
    return false;
  for (uint32_t i = 0; i < part.indexCount; ++i) {
    if (model.indices[part.firstIndex + i] >= part.vertexCount) return false;
  }
  return true;
}

std::vector<uint32_t> PartAtLod(const ModelData& model, const MeshPart& part, int level) {
  level = level < 0 ? 0 : (level >= kLodLevels ? kLodLevels - 1 : level);
  return SimplifyPart(model, part, kLodTriangleRatio[level], kLodKeepsBoneRegions[level]);
}

}  // namespace engine
