// Elimination of estimate error (section III-D, docs/design.md §6): the histogram
// mode of the last N raw estimates of one parameter.
//
// The window is kept sorted incrementally (one binary search and one shift per
// new sample), so the histogram needs no rebuild: the count of a bin is the
// distance between two binary searches. The mode is found by refinement:
//   1. the range is the trimmed [q, 1 - q] quantile range, so heavy tails do
//      not stretch the bins;
//   2. `bins` equal bins over the range; the densest one (the first on ties)
//      becomes the range of the next level, `levels` times;
//   3. the value is the median of the samples in the final densest bin.
// With stride > 1 the mode is recomputed only every `stride` samples (at the
// filter's own phase), so that several filters can take turns: the window is
// still updated with every sample.
#pragma once

#include <vector>

namespace anmpc {

struct ModeFilterConfig {
  int window = 200;     // N: the last N produced estimates
  int min_fill = 50;    // until then the filter reports its prior
  double trim = 0.1;    // quantile cut at each end of the sorted window
  int bins = 8;
  int levels = 3;
  int stride = 1;       // recompute the mode every `stride` samples; 1 = every sample
};

class ModeFilter {
 public:
  // Allocates its two buffers here, never afterwards. The config must be valid
  // (ControllerConfig validation checks it).
  // `phase` in [0, stride) picks which of every `stride` samples refreshes the mode.
  ModeFilter(const ModeFilterConfig& config, double prior, int phase = 0);

  void reset(double prior) noexcept;
  void push(double sample) noexcept;  // sample must be finite

  double value() const noexcept { return count_ >= config_.min_fill ? mode_ : prior_; }
  int size() const noexcept { return count_; }

 private:
  double compute_mode() const noexcept;

  ModeFilterConfig config_;
  double prior_;
  double mode_;
  std::vector<double> ring_;    // arrival order, to know which sample leaves
  std::vector<double> sorted_;  // the same samples, ascending
  int count_ = 0;
  int oldest_ = 0;
  int phase_;
  int tick_ = 0;  // samples since reset, modulo stride
};

}  // namespace anmpc
