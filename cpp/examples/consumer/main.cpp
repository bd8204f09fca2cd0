// One second of the paper scenario's closed loop with the installed core:
// prints the mode and the last torque, and fails unless it is still tracking.
#include <cmath>
#include <cstdio>

#include "anmpc/controller.hpp"
#include "anmpc/plant.hpp"
#include "anmpc/trajectory.hpp"

int main() {
  using namespace anmpc;
  const double dt = 1e-3;
  const ControllerConfig config;  // the paper's chain, H = 10
  Controller controller(config, ArmParams::nominal());
  Plant plant(ArmParams::nominal(), dt, 4);
  const CosineTrajectory desired(Vec2(0.5, 0.4), Vec2(0.5, 0.7), Vec2(0.0, 0.0));
  Vec4 start;
  start << desired.at(0.0), 0.0, 0.0;
  plant.reset(start);
  Vec2 tau = Vec2::Zero();
  for (int k = 0; k < 1000; ++k) {
    const double t = k * dt;
    tau = controller.step(t, plant.state().head<2>(), desired.at(t), desired.at(t + config.horizon_time()));
    plant.step(tau);
  }
  const bool tracking = controller.mode() == Mode::anmpc && tau.allFinite();
  std::printf("mode %s, tau = (%.4f, %.4f) N m\n", tracking ? "ANMPC" : "not ANMPC", tau(0), tau(1));
  return tracking ? 0 : 1;
}
