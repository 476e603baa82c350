#include "tools/pipeline/influence_reduction.h"

#include <algorithm>
#include <cmath>

namespace pipeline {

ReducedInfluences ReduceInfluences(std::vector<std::pair<float, uint32_t>>& influences) {
  ReducedInfluences reduced;
  std::stable_sort(influences.begin(), influences.end(),
                   [](const auto& a, const auto& b) { return a.first > b.first; });
  if (influences.size() > kMaxInfluences) {
    reduced.truncated = true;
    influences.resize(kMaxInfluences);
  }
  float sum = 0.0f;
  for (const auto& influence : influences) sum += influence.first;
  if (std::isinf(sum)) {
    // Weights near the float limit (or merged into one past it) overflow the sum. Dividing by the
    // largest first keeps their proportions; an infinite weight shares the vertex with its equals.
    const float largest = influences[0].first;
    sum = 0.0f;
    for (auto& influence : influences) {
      influence.first =
          std::isinf(largest) ? float(std::isinf(influence.first)) : influence.first / largest;
      sum += influence.first;
    }
  }
  if (!(sum > 0.0f)) return reduced;
  reduced.count = influences.size();
  for (size_t k = 0; k < reduced.count; ++k) {
    reduced.joints[int(k)] = influences[k].second;
    reduced.weights[int(k)] = influences[k].first / sum;
  }
  return reduced;
}

}  // namespace pipeline
