#pragma once
// Influence reduction: one vertex's bone influences cut down to what a SkinnedVertex holds, the
// kMaxInfluences largest weights, scaled to sum to 1. Both importers' weights pass through it, so
// every source format keeps the same influences of a vertex with more than four.
//
// Input: (weight, joint) pairs, weights above 0, in the source's order; a weight may be as large
// as a float holds, or infinite where merging a joint's weights overflowed. Equal weights
// keep that order (a stable sort), so the result does not depend on the sort's implementation.

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

namespace pipeline {

constexpr size_t kMaxInfluences = 4;

struct ReducedInfluences {
  glm::uvec4 joints{0};     // the input's joint values, largest weight first
  glm::vec4 weights{0.0f};  // summing to 1 over the first `count`
  size_t count = 0;         // 0: nothing weighted the vertex (no pairs, or a zero sum)
  bool truncated = false;   // more than kMaxInfluences pairs came in
};

// Reorders `influences` (largest weight first) and drops all but the kMaxInfluences largest.
ReducedInfluences ReduceInfluences(std::vector<std::pair<float, uint32_t>>& influences);

}  // namespace pipeline
