#include "anmpc/mode_filter.hpp"

#include <algorithm>

namespace anmpc {

ModeFilter::ModeFilter(const ModeFilterConfig& config, double prior)
    : config_(config), prior_(prior), mode_(prior),
      ring_(static_cast<std::size_t>(config.window)),
      sorted_(static_cast<std::size_t>(config.window)) {}

void ModeFilter::reset(double prior) noexcept {
  prior_ = prior;
  mode_ = prior;
  count_ = 0;
  oldest_ = 0;
}

void ModeFilter::push(double sample) noexcept {
  double* const first = sorted_.data();
  if (count_ == config_.window) {
    // Replace the oldest sample: shift the block between its slot and the new
    // sample's slot by one, in whichever direction keeps the order.
    const double leaving = ring_[static_cast<std::size_t>(oldest_)];
    ring_[static_cast<std::size_t>(oldest_)] = sample;
    oldest_ = (oldest_ + 1) % config_.window;
    double* const last = first + count_;
    double* hole = std::lower_bound(first, last, leaving);
    if (sample > leaving) {
      double* const slot = std::lower_bound(hole + 1, last, sample);
      std::copy(hole + 1, slot, hole);
      *(slot - 1) = sample;
    } else {
      double* const slot = std::upper_bound(first, hole, sample);
      std::copy_backward(slot, hole, hole + 1);
      *slot = sample;
    }
  } else {
    ring_[static_cast<std::size_t>((oldest_ + count_) % config_.window)] = sample;
    double* const last = first + count_;
    double* const slot = std::upper_bound(first, last, sample);
    std::copy_backward(slot, last, last + 1);
    *slot = sample;
    ++count_;
  }
  if (count_ >= config_.min_fill) mode_ = compute_mode();
}

double ModeFilter::compute_mode() const noexcept {
  const double* const s = sorted_.data();
  const int n = count_;
  const int cut = static_cast<int>(config_.trim * n);
  double lo = s[cut];
  double hi = s[n - 1 - cut];
  const double* a = std::lower_bound(s, s + n, lo);
  const double* b = std::upper_bound(a, s + n, hi);
  for (int level = 0; level < config_.levels && hi > lo; ++level) {
    const double width = (hi - lo) / config_.bins;
    const double* best_begin = a;
    const double* best_end = a;
    const double* bin_begin = a;
    for (int j = 0; j < config_.bins; ++j) {
      // Bin j is [lo + j w, lo + (j + 1) w); the last one closes at hi.
      const double* bin_end =
          j + 1 == config_.bins ? b : std::lower_bound(bin_begin, b, lo + (j + 1) * width);
      if (bin_end - bin_begin > best_end - best_begin) {
        best_begin = bin_begin;
        best_end = bin_end;
      }
      bin_begin = bin_end;
    }
    a = best_begin;
    b = best_end;
    lo = *a;
    hi = *(b - 1);
  }
  const std::ptrdiff_t m = b - a;
  return 0.5 * (a[(m - 1) / 2] + a[m / 2]);
}

}  // namespace anmpc
