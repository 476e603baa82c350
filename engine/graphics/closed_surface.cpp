#include "engine/graphics/closed_surface.h"

#include <algorithm>
#include <cstring>
#include <map>
#include <vector>

namespace engine {

namespace {

// A position's bits, so that welding compares exactly what the file holds.
struct PositionKey {
  uint32_t bits[3];
  bool operator<(const PositionKey& other) const {
    return std::memcmp(bits, other.bits, sizeof(bits)) < 0;
  }
};

}  // namespace

size_t CountOpenEdges(const ModelData& model, uint32_t firstVertex, const uint32_t* indices,
                      size_t count) {
  count -= count % 3;
  // Welded vertex number of each index.
  std::map<PositionKey, uint32_t> welded;
  std::vector<uint32_t> corners(count);
  for (size_t i = 0; i < count; ++i) {
    PositionKey key;
    std::memcpy(key.bits, &model.vertices[firstVertex + indices[i]].position, sizeof(key.bits));
    corners[i] = welded.emplace(key, static_cast<uint32_t>(welded.size())).first->second;
  }
  std::vector<uint64_t> edges;
  edges.reserve(count);
  size_t open = 0;
  for (size_t t = 0; t < count; t += 3) {
    for (int k = 0; k < 3; ++k) {
      const uint32_t from = corners[t + k], to = corners[t + (k + 1) % 3];
      if (from == to)
        ++open;  // a triangle the weld collapses has no inside
      else
        edges.push_back(uint64_t(from) << 32 | to);
    }
  }
  std::sort(edges.begin(), edges.end());
  for (size_t i = 0; i < edges.size(); ++i) {
    const bool repeated =
        (i > 0 && edges[i - 1] == edges[i]) || (i + 1 < edges.size() && edges[i + 1] == edges[i]);
    const uint64_t reverse = edges[i] << 32 | edges[i] >> 32;
    const auto range = std::equal_range(edges.begin(), edges.end(), reverse);
    if (repeated || range.second - range.first != 1) ++open;
  }
  return open;
}

bool IsClosedSurface(const ModelData& model, uint32_t firstVertex, const uint32_t* indices,
                     size_t count) {
  return count >= 3 && CountOpenEdges(model, firstVertex, indices, count) == 0;
}

}  // namespace engine
