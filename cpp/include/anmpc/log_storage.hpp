// Storage for the simulator's log columns (host only).
//
// A 30 s run logs 9 MB. Fresh pages cost a page fault each, about an eighth
// of such a run, and a sweep frees one run's log while the next one starts:
// freed column blocks are kept, up to a bound, for the next run's columns
// of the same size. The columns are also not zero-filled, since the
// simulator writes every entry of every row it runs.
#pragma once

#include <cstddef>
#include <new>
#include <vector>

#include "anmpc/precision.hpp"

ANMPC_NAMESPACE_BEGIN

namespace log_storage {
// What is kept for reuse at most: two 30 s runs' logs and a little more.
constexpr std::size_t max_kept_bytes = std::size_t{32} << 20;
constexpr int max_kept_blocks = 64;

// A block of `bytes`, a kept one of that size when there is one; throws
// std::bad_alloc like operator new. Thread-safe.
void* take(std::size_t bytes);
// Keeps the block for a later take() within the bounds, else frees it.
void give(void* block, std::size_t bytes) noexcept;
}  // namespace log_storage

template <class T>
struct LogAllocator {
  using value_type = T;

  LogAllocator() noexcept = default;
  template <class U>
  LogAllocator(const LogAllocator<U>&) noexcept {}

  T* allocate(std::size_t n) {
    if (n > static_cast<std::size_t>(-1) / sizeof(T)) throw std::bad_array_new_length();
    return static_cast<T*>(log_storage::take(n * sizeof(T)));
  }
  void deallocate(T* block, std::size_t n) noexcept { log_storage::give(block, n * sizeof(T)); }

  // resize() default-initializes: the entries hold no value until written.
  template <class U>
  void construct(U* p) noexcept {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(static_cast<Args&&>(args)...);
  }

  template <class U>
  bool operator==(const LogAllocator<U>&) const noexcept { return true; }
  template <class U>
  bool operator!=(const LogAllocator<U>&) const noexcept { return false; }
};

template <class T>
using LogColumn = std::vector<T, LogAllocator<T>>;

ANMPC_NAMESPACE_END
