// docs/design.md §10: after construction, Controller::step and Plant::step never touch
// the heap. A counting global operator new catches any allocation, Eigen's or not.
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <new>

#include "anmpc/paper_loop.hpp"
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

// 1e5 closed-loop steps of `config`, counting the allocations after construction.
long allocations_in_loop(const anmpc::ControllerConfig& config) {
  anmpc::PaperLoop loop;  // constructed (and allocated) before counting
  loop.controller = anmpc::Controller(config, anmpc::ArmParams::nominal());
  double checksum = 0.0;
  allocations = 0;
  counting = true;
  for (int i = 0; i < 100000; ++i) checksum += loop.step().sum();
  counting = false;
  CHECK(std::isfinite(checksum));
  CHECK(loop.controller.mode() == anmpc::Mode::anmpc);
  return allocations.load();
}

int main() {
  const long paper_chain = allocations_in_loop(anmpc::ControllerConfig{});
  const long momentum_chain = allocations_in_loop(anmpc::momentum_chain_config());
  CHECK(paper_chain == 0);
  CHECK(momentum_chain == 0);
  std::printf("no_allocation: %ld (paper chain) and %ld (momentum chain) allocations in 1e5 closed-loop steps\n",
              paper_chain, momentum_chain);
  return anmpc_test::failures == 0 ? 0 : 1;
}
