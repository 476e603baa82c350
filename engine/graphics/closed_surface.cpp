#include "engine/graphics/closed_surface.h"

#include <algorithm>
#include <cmath>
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

// The directed edges of welded corners that break a closed surface (see CountOpenEdges).
size_t CountOpenEdges(const std::vector<uint32_t>& corners) {
  std::vector<uint64_t> edges;
  edges.reserve(corners.size());
  size_t open = 0;
  for (size_t t = 0; t + 2 < corners.size(); t += 3) {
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

// The welded vertex number of each of the `count` corners; returns how many welded vertices.
uint32_t WeldCorners(const SkinnedVertex* vertices, const uint32_t* indices, size_t count,
                     std::vector<uint32_t>& corners) {
  std::map<PositionKey, uint32_t> welded;
  corners.resize(count);
  for (size_t i = 0; i < count; ++i) {
    PositionKey key;
    std::memcpy(key.bits, &vertices[indices[i]].position, sizeof(key.bits));
    corners[i] = welded.emplace(key, static_cast<uint32_t>(welded.size())).first->second;
  }
  return static_cast<uint32_t>(welded.size());
}

// Whether no shell (triangles joined through shared welded vertices) encloses a negative volume,
// i.e. faces inward: the sum over its triangles of p0 . (p1 x p2) is six times it. A shell the
// simplifier flattened (two triangles back to back) encloses none, and culling shows one of them
// from either side, so it passes; the tolerance is relative to the sum's terms.
bool ShellsFaceOutward(const SkinnedVertex* vertices, const uint32_t* indices, size_t count,
                       const std::vector<uint32_t>& corners, uint32_t welded) {
  std::vector<uint32_t> parent(welded);
  for (uint32_t v = 0; v < welded; ++v) parent[v] = v;
  const auto root = [&parent](uint32_t v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  for (size_t t = 0; t < count; t += 3) {
    parent[root(corners[t + 1])] = root(corners[t]);
    parent[root(corners[t + 2])] = root(corners[t]);
  }
  std::vector<double> volume(welded, 0.0), magnitude(welded, 0.0);
  for (size_t t = 0; t < count; t += 3) {
    const glm::dvec3 p0(vertices[indices[t]].position);
    const glm::dvec3 p1(vertices[indices[t + 1]].position);
    const glm::dvec3 p2(vertices[indices[t + 2]].position);
    const double term = glm::dot(p0, glm::cross(p1, p2));
    const uint32_t shell = root(corners[t]);
    volume[shell] += term;
    magnitude[shell] += std::abs(term);
  }
  for (uint32_t v = 0; v < welded; ++v) {
    if (root(v) == v && volume[v] < -1e-6 * magnitude[v]) return false;
  }
  return true;
}

}  // namespace

size_t CountOpenEdges(const ModelData& model, uint32_t firstVertex, const uint32_t* indices,
                      size_t count) {
  count -= count % 3;
  std::vector<uint32_t> corners;
  WeldCorners(model.vertices.data() + firstVertex, indices, count, corners);
  return CountOpenEdges(corners);
}

bool IsClosedSurface(const SkinnedVertex* vertices, const uint32_t* indices, size_t count) {
  if (count < 3 || count % 3 != 0) return false;
  std::vector<uint32_t> corners;
  const uint32_t welded = WeldCorners(vertices, indices, count, corners);
  return CountOpenEdges(corners) == 0 &&
         ShellsFaceOutward(vertices, indices, count, corners, welded);
}

bool IsClosedSurface(const ModelData& model, uint32_t firstVertex, const uint32_t* indices,
                     size_t count) {
  return IsClosedSurface(model.vertices.data() + firstVertex, indices, count);
}

}  // namespace engine
