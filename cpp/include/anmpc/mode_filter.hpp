// Elimination of estimate error (section III-D, docs/design.md §6): the histogram
// mode of the last N raw estimates of one parameter, by one of two methods.
//
// exact: the window is kept sorted incrementally (one binary search and one
// shift per new sample), so a bin's count is the distance between two binary
// searches. The mode is found by refinement:
//   1. the range is the trimmed [q, 1 - q] quantile range, so heavy tails do
//      not stretch the bins;
//   2. `bins` equal bins over the range; the densest one (the first on ties)
//      becomes the range of the next level, `levels` times;
//   3. the value is the median of the samples in the final densest bin.
// grid: a fixed histogram of bins^levels cells over the trimmed quantile range
// taken at the last rebuild, with counts kept per level and updated with each
// sample in and out (O(levels) per sample). The densest group of `bins` cells
// is refined level by level as above; the value is the median of the samples
// in the final cell, kept sorted as they come and go (the window's slots, by
// value), so that a cell stretched by wild outliers still gives the mode of
// the samples it holds. The grid is rebuilt from the window every `window`
// samples, and when more than 4 q N + 1 samples fall outside it (the
// distribution moved).
// With stride > 1 the mode is recomputed only every `stride` samples (at the
// filter's own phase), so that several filters can take turns: the window is
// still updated with every sample.
#pragma once

#include <array>
#include <cstdint>

#include "anmpc/precision.hpp"
#include "anmpc/storage.hpp"

ANMPC_NAMESPACE_BEGIN

enum class ModeMethod : std::uint8_t { exact, grid };
constexpr const char* mode_method_names[] = {"exact", "grid"};

// Each member's unit and meaning: ANMPC_CONFIG_FIELDS (controller_config.hpp).
struct ModeFilterConfig {
  int window = 200;
  int min_fill = 50;
  Real trim = 0.1;
  int bins = 8;
  int levels = 3;
  int stride = 1;
  ModeMethod method = ModeMethod::exact;

  // bins^levels, the grid method's finest cells; saturates above 65536 (too many for it).
  long grid_cells() const noexcept;
  // Counts of the grid method at all levels: bins + bins^2 + ... + bins^levels (for at most 65536 cells).
  long grid_counts() const noexcept;
};

class ModeFilter {
 public:
  // Allocates its buffers here, never afterwards. The config must be valid
  // (ControllerConfig validation checks it).
  // `phase` in [0, stride) picks which of every `stride` samples refreshes the mode.
  ModeFilter(const ModeFilterConfig& config, Real prior, int phase = 0);

  void reset(Real prior) noexcept;
  // sample must be finite. `scratch` holds at least `window` doubles: the grid
  // method sorts a copy of the window into it when it rebuilds (filters that
  // run one after another may share it).
  void push(Real sample, Real* scratch) noexcept;

  Real value() const noexcept { return count_ >= config_.min_fill ? mode_ : prior_; }
  int size() const noexcept { return count_; }
  // Grid method: rebuilds since reset (for tests and benchmarks).
  long rebuilds() const noexcept { return rebuilds_; }

 private:
  void insert_sorted(Real sample, Real leaving, bool full) noexcept;
  Real exact_mode() const noexcept;
  // Grid method.
  int cell_of(Real x) const noexcept {  // -1 outside the grid
    if (!(x >= grid_lo_ && x <= grid_hi_)) return -1;
    // Compared before the conversion: x - grid_lo_ can overflow to inf on a
    // grid spanning most of the doubles (the fuzzer's), and inf has no int.
    const Real position = (x - grid_lo_) * cell_scale_;
    return position < cells_ ? static_cast<int>(position) : cells_ - 1;  // the top end closes the last cell
  }
  int parent(int cell) const noexcept { return parent_shift_ >= 0 ? cell >> parent_shift_ : cell / config_.bins; }
  // One sample of ring slot `slot` in (delta +1, the slot already holding it)
  // or out (delta -1, before the slot is overwritten).
  void count(Real x, int delta, int slot) noexcept;
  // Whether the densest path survives a change of `delta` at the cells `index`
  // (one per level, coarse to fine), the counts already changed; keeps
  // runner_up_ an upper bound of the path's rivals.
  bool path_survives(const int* index, int delta) noexcept;
  void rebuild(Real* scratch) noexcept;
  // Descends the levels to the densest cell and keeps that path.
  void descend() noexcept;
  // The final cell's samples: one in or out (its slot still holding it), or
  // all of them from the window.
  const GridCount* first_member_above(Real x) const noexcept;
  void add_member(int slot) noexcept;
  void remove_member(int slot) noexcept;
  void gather_members(int cell) noexcept;
  // The smallest value whose cell is `cell` or a later one (for cell 0 the
  // grid's lower end, past the last cell the first value above the grid), if
  // found near the nominal edge.
  bool cell_start(int cell, Real& start) const noexcept;
  // The median of the final cell's samples (its centre when it holds none).
  Real grid_mode() const noexcept;

  ModeFilterConfig config_;
  Real prior_;
  Real mode_;
  SampleBuffer ring_;    // arrival order, to know which sample leaves
  SortedBuffer sorted_;  // exact: the same samples, ascending
  // grid: counts per level, level l (1..levels) at offset bins + ... + bins^(l-1)
  CountBuffer counts_;
  // grid: the slots of ring_ whose samples lie in member_cell_, ascending by
  // value; member_cell_ is the final cell of the path, or -1 before a descent
  // has named one since the last rebuild.
  SlotBuffer members_;
  int member_count_ = 0;
  int member_cell_ = -1;
  bool members_changed_ = false;  // since the value was last taken from them
  // The densest cell per level (coarse to fine) of the last descent, kept
  // while no change of the counts can alter it: most samples then need none.
  std::array<GridIndex, grid_levels_capacity> path_{};
  // Per level, at least the largest count among the path cell's rivals (the
  // other cells of its group): a path cell that loses a sample but stays above
  // it still leads, which spares most descents.
  std::array<GridCount, grid_levels_capacity> runner_up_{};
  std::array<GridIndex, grid_levels_capacity> level_offset_{};  // where each level's counts start
  bool path_valid_ = false;
  Real grid_lo_ = 0.0;  // the grid spans [grid_lo_, grid_hi_]
  Real grid_hi_ = 0.0;
  Real cell_scale_ = 0.0;  // cells per unit of the estimate
  int cells_ = 1;            // bins^levels
  int parent_shift_ = -1;    // log2(bins) when bins is a power of two
  int outside_ = 0;          // window samples outside the grid
  int since_rebuild_ = 0;
  long rebuilds_ = 0;
  int count_ = 0;
  int oldest_ = 0;
  int phase_;
  int tick_ = 0;  // samples since reset, modulo stride
};

ANMPC_NAMESPACE_END
