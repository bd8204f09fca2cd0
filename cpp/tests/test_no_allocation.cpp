// SPEC.md §10: after construction, Controller::step and Plant::step never touch
// the heap. A counting global operator new catches any allocation, Eigen's or not.
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <new>

#include "paper_loop.hpp"
#include "test_support.hpp"

namespace {
std::atomic<long> allocations{0};
std::atomic<bool> counting{false};
}  // namespace

void* operator new(std::size_t size) {
  if (counting.load()) ++allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

int main() {
  anmpc_test::PaperLoop loop;  // constructed (and allocated) before counting
  double checksum = 0.0;
  counting = true;
  for (int i = 0; i < 100000; ++i) checksum += loop.step().sum();
  counting = false;
  CHECK(allocations.load() == 0);
  CHECK(std::isfinite(checksum));
  CHECK(loop.controller.mode() == anmpc::Mode::anmpc);
  std::printf("no_allocation: %ld allocations in 1e5 closed-loop steps\n", allocations.load());
  return anmpc_test::failures == 0 ? 0 : 1;
}
