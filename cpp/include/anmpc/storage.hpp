// The mode filters' buffers. Host builds keep them on the heap, sized once at
// construction. Built with ANMPC_STATIC_WINDOW=N (microcontrollers), they live
// inside the objects with a capacity fixed at build time and no heap is used
// at all; ANMPC_STATIC_GRID=1 keeps storage for the grid method only (else for
// the exact method only), since both at once would double the RAM.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <vector>

#include "anmpc/precision.hpp"

ANMPC_NAMESPACE_BEGIN

#if defined(ANMPC_STATIC_WINDOW)

template <class T, std::size_t Capacity>
class FixedBuffer {
 public:
  // Holds min(size, Capacity) elements; validation keeps sizes within Capacity.
  explicit FixedBuffer(std::size_t size = 0) noexcept : size_(size < Capacity ? size : Capacity) {}
  T* data() noexcept { return data_.data(); }
  const T* data() const noexcept { return data_.data(); }
  std::size_t size() const noexcept { return size_; }
  T& operator[](std::size_t i) noexcept { return data_[i]; }
  const T& operator[](std::size_t i) const noexcept { return data_[i]; }
  T* begin() noexcept { return data_.data(); }
  T* end() noexcept { return data_.data() + size_; }

 private:
  std::array<T, Capacity> data_{};  // empty for a capacity of 0
  std::size_t size_;
};

// ANMPC_STATIC_WINDOW=0: no mode-filter storage (a momentum-chain-only build).
constexpr std::size_t static_window = ANMPC_STATIC_WINDOW;
#if defined(ANMPC_STATIC_GRID) && ANMPC_STATIC_GRID
constexpr std::size_t static_sorted = 0;
constexpr std::size_t static_grid_counts = static_window == 0 ? 0 : 8 + 64 + 512;  // bins = 8, levels = 3
constexpr std::size_t static_grid_slots = static_window;
#else
constexpr std::size_t static_sorted = static_window;
constexpr std::size_t static_grid_counts = 0;
constexpr std::size_t static_grid_slots = 0;
#endif
// A grid count never exceeds the window, and a slot of the window is below
// it: one byte when the capacity allows.
using GridCount = std::conditional_t<(static_window < 256), std::uint8_t, std::uint16_t>;
// The grid's levels and the index of a count: this build's layout is bins = 8,
// levels = 3, 584 counts.
constexpr std::size_t grid_levels_capacity = 3;
using GridIndex = std::uint16_t;
using SampleBuffer = FixedBuffer<Real, static_window>;
using SortedBuffer = FixedBuffer<Real, static_sorted>;
using CountBuffer = FixedBuffer<GridCount, static_grid_counts>;
using SlotBuffer = FixedBuffer<GridCount, static_grid_slots>;

#else

using GridCount = std::uint16_t;
constexpr std::size_t grid_levels_capacity = 16;  // mode_levels' bound
using GridIndex = std::int32_t;
using SampleBuffer = std::vector<Real>;
using SortedBuffer = std::vector<Real>;
using CountBuffer = std::vector<GridCount>;
using SlotBuffer = std::vector<GridCount>;

#endif

ANMPC_NAMESPACE_END
