#include "engine/core/frame_stats.h"

#include <algorithm>
#include <numeric>

namespace engine {

void FrameStats::Record(double milliseconds) {
  if (samples_.size() == samples_.capacity()) {
    samples_.erase(samples_.begin(), samples_.begin() + samples_.size() / 2);
  }
  samples_.push_back(milliseconds);
}

TimingSummary FrameStats::Summary() const {
  TimingSummary summary;
  summary.count = samples_.size();
  if (samples_.empty()) return summary;
  std::vector<double> sorted = samples_;
  std::sort(sorted.begin(), sorted.end());
  summary.mean = std::accumulate(sorted.begin(), sorted.end(), 0.0) / sorted.size();
  const size_t middle = sorted.size() / 2;
  summary.median = sorted.size() % 2 ? sorted[middle] : 0.5 * (sorted[middle - 1] + sorted[middle]);
  summary.max = sorted.back();
  return summary;
}

}  // namespace engine
