#pragma once
// FrameStats: a run's per-frame timings (milliseconds) for the --stats report and the title bar.
//
// Samples go into storage reserved up front, so recording a frame never allocates; once it is full
// the oldest half is dropped. Summary() sorts a copy, and is meant for exit time or rare reports.

#include <cstddef>
#include <vector>

namespace engine {

struct TimingSummary {
  double mean = 0.0;
  double median = 0.0;
  double max = 0.0;
  size_t count = 0;
};

class FrameStats {
 public:
  explicit FrameStats(size_t capacity = 1 << 16) { samples_.reserve(capacity); }

  void Record(double milliseconds);
  double Last() const { return samples_.empty() ? 0.0 : samples_.back(); }
  TimingSummary Summary() const;

 private:
  std::vector<double> samples_;
};

}  // namespace engine
