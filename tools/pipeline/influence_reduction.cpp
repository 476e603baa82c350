#include "tools/pipeline/influence_reduction.h"

#include <algorithm>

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
  if (!(sum > 0.0f)) return reduced;
  reduced.count = influences.size();
  for (size_t k = 0; k < reduced.count; ++k) {
    reduced.joints[int(k)] = influences[k].second;
    reduced.weights[int(k)] = influences[k].first / sum;
  }
  return reduced;
}

}  // namespace pipeline
