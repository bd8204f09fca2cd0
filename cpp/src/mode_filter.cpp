#include "anmpc/mode_filter.hpp"

#include <algorithm>

namespace anmpc {

namespace {

// First element of [first, first + n) not less than x (std::lower_bound), and
// first element greater than x (std::upper_bound), without data-dependent
// branches: the loop runs ceil(log2 n) times whatever the data, and the
// compiler turns the ternary into a conditional move.
const double* first_not_less(const double* first, std::ptrdiff_t n, double x) noexcept {
  if (n == 0) return first;
  while (n > 1) {
    const std::ptrdiff_t half = n / 2;
    first = first[half] < x ? first + half : first;
    n -= half;
  }
  return first + (*first < x);
}

const double* first_greater(const double* first, std::ptrdiff_t n, double x) noexcept {
  if (n == 0) return first;
  while (n > 1) {
    const std::ptrdiff_t half = n / 2;
    first = first[half] <= x ? first + half : first;
    n -= half;
  }
  return first + (*first <= x);
}

}  // namespace

ModeFilter::ModeFilter(const ModeFilterConfig& config, double prior, int phase)
    : config_(config), prior_(prior), mode_(prior),
      ring_(static_cast<std::size_t>(config.window)),
      sorted_(static_cast<std::size_t>(config.window)),
      phase_(phase % config.stride) {}

void ModeFilter::reset(double prior) noexcept {
  prior_ = prior;
  mode_ = prior;
  count_ = 0;
  oldest_ = 0;
  tick_ = 0;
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
    double* hole = const_cast<double*>(first_not_less(first, count_, leaving));
    if (sample > leaving) {
      double* const slot = const_cast<double*>(first_not_less(hole + 1, last - hole - 1, sample));
      std::copy(hole + 1, slot, hole);
      *(slot - 1) = sample;
    } else {
      double* const slot = const_cast<double*>(first_greater(first, hole - first, sample));
      std::copy_backward(slot, hole, hole + 1);
      *slot = sample;
    }
  } else {
    ring_[static_cast<std::size_t>((oldest_ + count_) % config_.window)] = sample;
    double* const last = first + count_;
    double* const slot = const_cast<double*>(first_greater(first, count_, sample));
    std::copy_backward(slot, last, last + 1);
    *slot = sample;
    ++count_;
  }
  const bool my_turn = tick_ == phase_;
  tick_ = tick_ + 1 == config_.stride ? 0 : tick_ + 1;
  if (count_ >= config_.min_fill && my_turn) mode_ = compute_mode();
}

double ModeFilter::compute_mode() const noexcept {
  const double* const s = sorted_.data();
  const int n = count_;
  const int cut = static_cast<int>(config_.trim * n);
  double lo = s[cut];
  double hi = s[n - 1 - cut];
  // The trimmed range's ends, widened over samples equal to them.
  const double* a = s + cut;
  while (a > s && *(a - 1) == lo) --a;
  const double* b = s + (n - cut);
  while (b < s + n && *b == hi) ++b;
  for (int level = 0; level < config_.levels && hi > lo; ++level) {
    const double width = (hi - lo) / config_.bins;
    const double* best_begin = a;
    const double* best_end = a;
    const double* bin_begin = a;
    for (int j = 0; j < config_.bins; ++j) {
      // Bin j is [lo + j w, lo + (j + 1) w); the last one closes at hi.
      const double* bin_end =
          j + 1 == config_.bins ? b : first_not_less(bin_begin, b - bin_begin, lo + (j + 1) * width);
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
