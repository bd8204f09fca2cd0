// The simulator's log (cpp/include/anmpc/log_storage.hpp): a freed column's
// block is taken again for the next column of its size, and an interrupted
// run's log holds exactly the rows it ran.
#include <cstdio>
#include <memory>

#include "anmpc/log_storage.hpp"
#include "anmpc/simulator.hpp"
#include "test_support.hpp"

using namespace anmpc;

namespace {

void expect_freed_blocks_reused() {
  void* first = log_storage::take(4096);
  log_storage::give(first, 4096);
  void* again = log_storage::take(4096);
  CHECK(again == first);
  void* other_size = log_storage::take(8192);
  CHECK(other_size != first);
  log_storage::give(again, 4096);
  log_storage::give(other_size, 8192);
  // Beyond the bound a block is freed at once (the sanitizers' build would
  // report a double free or a leak).
  void* huge = log_storage::take(log_storage::max_kept_bytes + 1);
  log_storage::give(huge, log_storage::max_kept_bytes + 1);
}

void expect_interrupted_log_holds_its_rows() {
  SimulationSetup setup;
  setup.steps = 100000;
  setup.desired = std::make_shared<CosineTrajectory>(Vec2(0.5, 0.4), Vec2(0.5, 0.7), Vec2(0.0, 0.0));
  int polls = 0;
  setup.interrupted = [&polls] { return ++polls == 2; };
  const SimulationLog log = simulate(setup);
  CHECK(log.steps_run > 0 && log.steps_run < setup.steps);
  const auto rows = static_cast<std::size_t>(log.steps_run);
  CHECK(log.t.size() == rows && log.mode.size() == rows && log.reason.size() == rows);
  CHECK(log.theta.size() == 2 * rows && log.fault.size() == 2 * rows && log.raw_p2.size() == 3 * rows);
  CHECK(log.raw_p1.size() == 4 * rows && log.estimate.size() == 5 * rows && log.true_params.size() == 5 * rows);
  CHECK(log.t.back() == static_cast<Real>(log.steps_run - 1) * setup.dt);
}

}  // namespace

int main() {
  expect_freed_blocks_reused();
  expect_interrupted_log_holds_its_rows();
  if (anmpc_test::failures == 0) std::printf("simulator_log: ok\n");
  return anmpc_test::failures == 0 ? 0 : 1;
}
