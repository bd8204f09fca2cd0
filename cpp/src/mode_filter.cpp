#include "anmpc/mode_filter.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

ANMPC_NAMESPACE_BEGIN

namespace {

// First element of [first, first + n) not less than x (std::lower_bound), and
// first element greater than x (std::upper_bound), without data-dependent
// branches: the loop runs ceil(log2 n) times whatever the data, and the
// compiler turns the ternary into a conditional move.
const Real* first_not_less(const Real* first, std::ptrdiff_t n, Real x) noexcept {
  if (n == 0) return first;
  while (n > 1) {
    const std::ptrdiff_t half = n / 2;
    first = first[half] < x ? first + half : first;
    n -= half;
  }
  return first + (*first < x);
}

const Real* first_greater(const Real* first, std::ptrdiff_t n, Real x) noexcept {
  if (n == 0) return first;
  while (n > 1) {
    const std::ptrdiff_t half = n / 2;
    first = first[half] <= x ? first + half : first;
    n -= half;
  }
  return first + (*first <= x);
}

// The median of a sorted run of m >= 1 values given its two middle ones (the
// same one for an odd m). Halved before the sum, which cannot overflow; for
// normal values that is exactly 0.5 (lo + hi).
Real median_of_middle(Real lo, Real hi) noexcept { return 0.5 * lo + 0.5 * hi; }

}  // namespace

long ModeFilterConfig::grid_cells() const noexcept {
  long cells = 1;
  for (int l = 0; l < levels && cells <= 65536; ++l) cells *= bins;
  return cells;
}

long ModeFilterConfig::grid_counts() const noexcept {
  long total = 0;
  long size = 1;
  for (int l = 0; l < levels; ++l) total += size *= bins;
  return total;
}

ModeFilter::ModeFilter(const ModeFilterConfig& config, Real prior, int phase)
    : config_(config), prior_(prior), mode_(prior),
      ring_(static_cast<std::size_t>(config.window)),
      sorted_(config.method == ModeMethod::exact ? static_cast<std::size_t>(config.window) : 0),
      counts_(config.method == ModeMethod::grid ? static_cast<std::size_t>(config.grid_counts()) : 0),
      members_(config.method == ModeMethod::grid ? static_cast<std::size_t>(config.window) : 0),
      phase_(phase % config.stride) {
  if (config.method != ModeMethod::grid) return;  // bins^levels may not even fit an int then
  int offset = 0;
  for (int l = 0; l < config.levels; ++l) {
    level_offset_[static_cast<std::size_t>(l)] = static_cast<GridIndex>(offset);
    cells_ *= config.bins;
    offset += cells_;
  }
  // A shift finds a cell's parent when bins is a power of two (the default 8):
  // an integer division costs tens of cycles, and a sample takes 2 (levels - 1).
  for (int shift = 0; shift < 11; ++shift) {
    if (config.bins == 1 << shift) parent_shift_ = shift;
  }
}

void ModeFilter::reset(Real prior) noexcept {
  prior_ = prior;
  mode_ = prior;
  count_ = 0;
  oldest_ = 0;
  tick_ = 0;
  outside_ = 0;
  since_rebuild_ = 0;
  rebuilds_ = 0;
  path_valid_ = false;
  member_count_ = 0;
  member_cell_ = -1;
  members_changed_ = false;
}

void ModeFilter::push(Real sample, Real* scratch) noexcept {
  const bool full = count_ == config_.window;
  const int slot = full ? oldest_ : count_;  // oldest_ is 0 until the window is full
  const Real leaving = full ? ring_[static_cast<std::size_t>(slot)] : 0.0;
  const bool grid = config_.method == ModeMethod::grid;
  const bool counting = grid && rebuilds_ > 0;
  // Out before the slot is overwritten: the final cell's samples are sorted by the ring's values.
  if (counting && full) count(leaving, -1, slot);
  ring_[static_cast<std::size_t>(slot)] = sample;
  if (full) {
    oldest_ = oldest_ + 1 == config_.window ? 0 : oldest_ + 1;
  } else {
    ++count_;
  }
  if (!grid) {
    insert_sorted(sample, leaving, full);
  } else if (counting) {
    count(sample, +1, slot);
    ++since_rebuild_;
  }
  const bool my_turn = tick_ == phase_;
  tick_ = tick_ + 1 == config_.stride ? 0 : tick_ + 1;
  if (count_ < config_.min_fill || !my_turn) return;
  if (!grid) {
    mode_ = exact_mode();
    return;
  }
  const int cut = static_cast<int>(config_.trim * count_);
  if (rebuilds_ == 0 || since_rebuild_ >= config_.window || outside_ > 4 * cut + 1) rebuild(scratch);
  if (!path_valid_) descend();
  // Only a change of the final cell's samples moves the value.
  if (members_changed_) {
    mode_ = grid_mode();
    members_changed_ = false;
  }
}

void ModeFilter::insert_sorted(Real sample, Real leaving, bool full) noexcept {
  Real* const first = sorted_.data();
  if (full) {
    // Replace the leaving sample: shift the block between its slot and the new
    // sample's slot by one, in whichever direction keeps the order.
    Real* const last = first + count_;
    Real* hole = const_cast<Real*>(first_not_less(first, count_, leaving));
    if (sample > leaving) {
      Real* const slot = const_cast<Real*>(first_not_less(hole + 1, last - hole - 1, sample));
      std::copy(hole + 1, slot, hole);
      *(slot - 1) = sample;
    } else {
      Real* const slot = const_cast<Real*>(first_greater(first, hole - first, sample));
      std::copy_backward(slot, hole, hole + 1);
      *slot = sample;
    }
  } else {
    Real* const last = first + count_ - 1;  // count_ already includes the sample
    Real* const slot = const_cast<Real*>(first_greater(first, count_ - 1, sample));
    std::copy_backward(slot, last, last + 1);
    *slot = sample;
  }
}

void ModeFilter::count(Real x, int delta, int slot) noexcept {
  int cell = cell_of(x);
  if (cell < 0) {
    outside_ += delta;
    return;
  }
  // From the finest level to the coarsest: a cell's parent is cell / bins.
  int index[grid_levels_capacity];
  GridCount* const counts = counts_.data();
  for (int l = config_.levels - 1; l >= 0; --l) {
    index[l] = cell;
    GridCount& n = counts[level_offset_[static_cast<std::size_t>(l)] + cell];
    n = static_cast<GridCount>(n + delta);
    cell = parent(cell);
  }
  if (index[config_.levels - 1] == member_cell_) {
    if (delta > 0) {
      add_member(slot);
    } else {
      remove_member(slot);
    }
  }
  if (path_valid_) path_valid_ = path_survives(index, delta);
}

bool ModeFilter::path_survives(const int* index, int delta) noexcept {
  for (int l = 0; l < config_.levels; ++l) {
    const auto level_index = static_cast<std::size_t>(l);
    if (l > 0 && index[l - 1] != path_[level_index - 1]) return true;  // another subtree
    const GridCount* const level = counts_.data() + level_offset_[level_index];
    const int on_path = path_[level_index];
    const int changed = index[l];
    if (changed == on_path) {
      // It lost one: it still leads if it stays above every other cell of its group.
      if (delta < 0 && !(level[on_path] > runner_up_[level_index])) return false;
      continue;  // look one level down
    }
    // Another cell of the same group: it may now lead (the first on ties).
    if (delta < 0) return true;  // runner_up_ stays an upper bound
    if (level[changed] > level[on_path] || (level[changed] == level[on_path] && changed < on_path)) return false;
    if (level[changed] > runner_up_[level_index]) runner_up_[level_index] = level[changed];
    return true;
  }
  return true;
}

void ModeFilter::rebuild(Real* scratch) noexcept {
  const int n = count_;
  std::copy(ring_.data(), ring_.data() + n, scratch);
  const int cut = static_cast<int>(config_.trim * n);
  std::nth_element(scratch, scratch + cut, scratch + n);
  grid_lo_ = scratch[cut];
  std::nth_element(scratch + cut, scratch + (n - 1 - cut), scratch + n);
  grid_hi_ = scratch[n - 1 - cut];
  const Real span = grid_hi_ - grid_lo_;
  // A span beyond the largest double is measured in halves: the scale stays
  // positive, and a sample whose x - grid_lo_ overflows falls in the last
  // cell, so the cell index stays monotone in x (the final cell's samples are
  // gathered by value). A range so narrow (subnormal) that its cells' scale
  // overflows is treated as a range of a single value: every sample in it is
  // in cell 0.
  cell_scale_ = std::isfinite(span) ? static_cast<Real>(cells_) / span
                                    : 0.5 * static_cast<Real>(cells_) / (0.5 * grid_hi_ - 0.5 * grid_lo_);
  if (!(span > 0.0) || !std::isfinite(cell_scale_)) cell_scale_ = 0.0;
  outside_ = 0;
  path_valid_ = false;
  member_cell_ = -1;
  // The finest level sample by sample, then each coarser level as its children's sums.
  GridCount* const counts = counts_.data();
  GridCount* const finest = counts + level_offset_[static_cast<std::size_t>(config_.levels - 1)];
  std::fill(finest, finest + cells_, GridCount{0});
  for (int i = 0; i < n; ++i) {
    const int cell = cell_of(ring_[static_cast<std::size_t>(i)]);
    if (cell < 0) {
      ++outside_;
    } else {
      ++finest[cell];
    }
  }
  for (int l = config_.levels - 2; l >= 0; --l) {
    GridCount* const level = counts + level_offset_[static_cast<std::size_t>(l)];
    const GridCount* const children = counts + level_offset_[static_cast<std::size_t>(l + 1)];
    const int size = level_offset_[static_cast<std::size_t>(l + 1)] - level_offset_[static_cast<std::size_t>(l)];
    for (int c = 0; c < size; ++c) {
      int sum = 0;
      for (int j = 0; j < config_.bins; ++j) sum += children[c * config_.bins + j];
      level[c] = static_cast<GridCount>(sum);
    }
  }
  since_rebuild_ = 0;
  ++rebuilds_;
}

void ModeFilter::descend() noexcept {
  int group = 0;  // the densest cell's index at the current level
  for (int l = 0; l < config_.levels; ++l) {
    const GridCount* const level = counts_.data() + level_offset_[static_cast<std::size_t>(l)];
    int best = group * config_.bins;
    GridCount second = 0;  // the largest count of the group's other cells
    for (int j = best + 1; j < (group + 1) * config_.bins; ++j) {
      if (level[j] > level[best]) {  // the first on ties
        second = level[best];
        best = j;
      } else if (level[j] > second) {
        second = level[j];
      }
    }
    group = best;
    path_[static_cast<std::size_t>(l)] = static_cast<GridIndex>(group);
    runner_up_[static_cast<std::size_t>(l)] = second;
  }
  path_valid_ = true;
  if (group != member_cell_) gather_members(group);
}

const GridCount* ModeFilter::first_member_above(Real x) const noexcept {
  return std::upper_bound(members_.data(), members_.data() + member_count_, x,
                          [this](Real value, GridCount slot) { return value < ring_[slot]; });
}

void ModeFilter::add_member(int slot) noexcept {
  GridCount* const first = members_.data();
  GridCount* const end = first + member_count_;
  GridCount* const position = const_cast<GridCount*>(first_member_above(ring_[static_cast<std::size_t>(slot)]));
  std::copy_backward(position, end, end + 1);
  *position = static_cast<GridCount>(slot);
  ++member_count_;
  members_changed_ = true;
}

void ModeFilter::remove_member(int slot) noexcept {
  GridCount* const end = members_.data() + member_count_;
  // Equal samples sit together, just before the first greater one.
  GridCount* position = const_cast<GridCount*>(first_member_above(ring_[static_cast<std::size_t>(slot)])) - 1;
  while (*position != slot) --position;
  std::copy(position + 1, end, position);
  --member_count_;
  members_changed_ = true;
}

bool ModeFilter::cell_start(int cell, Real& start) const noexcept {
  constexpr Real infinity = std::numeric_limits<Real>::infinity();
  if (cell <= 0) {
    start = grid_lo_;
    return true;
  }
  if (cell >= cells_ || !(cell_scale_ > 0.0)) {
    start = std::nextafter(grid_hi_, infinity);  // the first value past the grid
    return true;
  }
  // The cell index is monotone in x: step from the nominal edge to the first
  // value of the cell, one ulp at a time. A span so wide that x - grid_lo_
  // overflows puts the edge far from there: give up.
  Real x = std::clamp(grid_lo_ + static_cast<Real>(cell) / cell_scale_, grid_lo_, grid_hi_);
  for (int step = 0; step < 8; ++step) {
    const bool in_or_past = cell_of(x) >= cell;
    const Real below = std::nextafter(x, -infinity);
    if (in_or_past && cell_of(below) < cell) {  // cell_of is -1 below the grid
      start = x;
      return true;
    }
    x = in_or_past ? below : std::nextafter(x, infinity);
  }
  return false;
}

void ModeFilter::gather_members(int cell) noexcept {
  // One pass over the window writes every slot at the end of the list and
  // keeps it when it is a member, with no branch on membership: the
  // members lie scattered, and a branch on each sample was mispredicted
  // often enough to be the grid's costliest code in time. The cell's count
  // says how many there are, so the pass stops at the last one. Then the
  // members are inserted in order, as they were found: no sort (whose code
  // would not fit a microcontroller's flash as well).
  member_count_ = 0;
  member_cell_ = cell;
  members_changed_ = true;
  const int members = counts_[static_cast<std::size_t>(level_offset_[static_cast<std::size_t>(config_.levels - 1)] + cell)];
  if (members == 0) return;
  const Real* const ring = ring_.data();
  GridCount* const found = members_.data();
  const int n = count_;
  const auto gather = [this, ring, found, n, members](auto is_member) {
    int count = 0;
    for (int i = 0; i < n && count < members; ++i) {
      found[count] = static_cast<GridCount>(i);
      count += static_cast<int>(is_member(ring[i]));
    }
    // In place: the k-th insertion shifts entries below index k only, so the
    // slots still to insert are untouched.
    for (int k = 0; k < count; ++k) add_member(found[k]);
  };
  Real lower = 0.0;
  Real upper = 0.0;
  if (cell_start(cell, lower) && cell_start(cell + 1, upper)) {
    gather([lower, upper](Real x) { return (x >= lower) & (x < upper); });  // two compares a sample
  } else {
    gather([this, cell](Real x) { return cell_of(x) == cell; });
  }
}

Real ModeFilter::grid_mode() const noexcept {
  const int m = member_count_;
  if (m > 0) {
    return median_of_middle(ring_[members_[static_cast<std::size_t>((m - 1) / 2)]],
                            ring_[members_[static_cast<std::size_t>(m / 2)]]);
  }
  if (!(cell_scale_ > 0.0)) return grid_lo_;
  return grid_lo_ + (static_cast<Real>(member_cell_) + 0.5) / cell_scale_;
}

Real ModeFilter::exact_mode() const noexcept {
  const Real* const s = sorted_.data();
  const int n = count_;
  const int cut = static_cast<int>(config_.trim * n);
  Real lo = s[cut];
  Real hi = s[n - 1 - cut];
  // The trimmed range's ends, widened over samples equal to them.
  const Real* a = s + cut;
  while (a > s && *(a - 1) == lo) --a;
  const Real* b = s + (n - cut);
  while (b < s + n && *b == hi) ++b;
  for (int level = 0; level < config_.levels && hi > lo; ++level) {
    const Real width = (hi - lo) / config_.bins;
    const Real* best_begin = a;
    const Real* best_end = a;
    const Real* bin_begin = a;
    for (int j = 0; j < config_.bins; ++j) {
      // Bin j is [lo + j w, lo + (j + 1) w); the last one closes at hi.
      const Real* bin_end =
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
  return median_of_middle(a[(m - 1) / 2], a[m / 2]);
}

ANMPC_NAMESPACE_END
