// The real-time core as a microcontroller build compiles it (-fno-exceptions
// -fno-rtti, ANMPC_STATIC_WINDOW=200, ANMPC_STATIC_GRID=1: no heap), run on
// the host: refused arguments leave a safe state instead of throwing, and the
// paper loop with the grid filter flags joint 2 in time. With --torques it
// prints the run's torques; tests/test_cpp_core.py compares them, bit for
// bit, with anmpc.simulate's (heap storage, exceptions on).
#include <cstdio>
#include <cstring>

#include "anmpc/controller.hpp"
#include "anmpc/plant.hpp"
#include "anmpc/paper_loop.hpp"
#include "test_support.hpp"

using namespace anmpc;

namespace {

ControllerConfig grid_config() {
  ControllerConfig config;
  config.paper.mode_filter.method = ModeMethod::grid;
  return config;
}

void expect_latched(const ControllerConfig& config, const ArmParams& estimate) {
  Controller c(config, estimate);
  CHECK(c.mode() == Mode::safe_stop && c.reason() == StopReason::invalid_config);
  CHECK(c.step(0.0, Vec2(0.1, 0.2), Vec2(0.3, 0.3), Vec2(0.3, 0.3)).isZero(0.0));
  c.reset();
  CHECK(c.mode() == Mode::safe_stop && c.reason() == StopReason::invalid_config);
}

void expect_refusals_are_safe() {
  ControllerConfig too_wide = grid_config();
  too_wide.paper.mode_filter.window = 201;  // above this build's capacity
  expect_latched(too_wide, ArmParams::nominal());
  ControllerConfig exact;  // this build keeps storage for the grid method only
  exact.paper.mode_filter.method = ModeMethod::exact;
  expect_latched(exact, ArmParams::nominal());
  ControllerConfig negative_dt = grid_config();
  negative_dt.dt = -1.0;
  expect_latched(negative_dt, ArmParams::nominal());
  expect_latched(grid_config(), ArmParams{-1.0, 0.0, 0.0, 0.0, 0.0});

  Plant plant(ArmParams{1.0, 2.0, 3.0, 0.0, 0.0}, -1.0, 0);  // refused: the nominal arm at 1 ms
  CHECK(plant.params() == ArmParams::nominal() && plant.dt() == 1e-3 && plant.substeps() == 1);
  plant.set_fault_gains(Vec2(1.5, 0.5));  // refused: unchanged
  CHECK(plant.fault_gains() == Vec2(1.0, 1.0));
}

}  // namespace

int main(int argc, char** argv) {
  const bool print = argc > 1 && std::strcmp(argv[1], "--torques") == 0;
  expect_refusals_are_safe();
  anmpc::PaperLoop loop(grid_config(), 25000);
  long flagged[2] = {-1, -1};
  for (long k = 0; k < 30000; ++k) {
    const Vec2 tau = loop.step();
    if (print) std::printf("%.17g %.17g\n", tau(0), tau(1));
    for (int j = 0; j < 2; ++j) {
      if (loop.controller.info().fault[static_cast<unsigned>(j)] && flagged[j] < 0) flagged[j] = k;
    }
  }
  CHECK(flagged[0] == -1);
  CHECK(flagged[1] >= 25000 && flagged[1] <= 25250);
  if (!print) std::printf("static_core: %d failures\n", anmpc_test::failures);
  return anmpc_test::failures == 0 ? 0 : 1;
}
