// The paper scenario's closed loop, step by step, for the C++ tests, the
// benchmarks and the microcontroller program: the nominal arm, the payload on
// over 10-20 s of each 30 s cycle, and optionally joint 2's actuator failing.
#pragma once

#include <cmath>

#include "anmpc/controller.hpp"
#include "anmpc/plant.hpp"
#include "anmpc/trajectory.hpp"

namespace anmpc_test {

struct PaperLoop {
  anmpc::Plant plant{anmpc::ArmParams::nominal(), 1e-3, 4};
  anmpc::Controller controller;
  anmpc::CosineTrajectory desired{anmpc::Vec2(0.5, 0.4), anmpc::Vec2(0.5, 0.7), anmpc::Vec2(0, 0)};
  long fault_step;  // joint 2's gain drops to 0 at this period; -1: never
  long k = 0;

  explicit PaperLoop(const anmpc::ControllerConfig& config = {}, long fault_at = -1)
      : controller(config, anmpc::ArmParams::nominal()), fault_step(fault_at) {
    anmpc::Vec4 start;
    start << desired.at(0.0), 0.0, 0.0;
    plant.reset(start);
  }

  // What the controller is given in the current period: time, measured angle,
  // theta_s(t) and theta_s(t + H dt).
  struct Inputs {
    anmpc::Real t;
    anmpc::Vec2 theta, desired, ahead;
  };

  // Applies the events of this period and returns the controller's inputs.
  Inputs inputs() noexcept {
    if (k % 30000 == 10000) plant.set_params(anmpc::ArmParams::payload());
    if (k % 30000 == 20000) plant.set_params(anmpc::ArmParams::nominal());
    if (k == fault_step) plant.set_fault_gains(anmpc::Vec2(1.0, 0.0));
    const anmpc::Real t = static_cast<anmpc::Real>(k) * 1e-3;
    return {t, plant.state().head<2>(), desired.at(t), desired.at(t + controller.config().horizon_time())};
  }

  void advance(const anmpc::Vec2& tau) noexcept {
    plant.step(tau);
    ++k;
  }

  // One closed-loop period.
  anmpc::Vec2 step() noexcept {
    const Inputs in = inputs();
    const anmpc::Vec2 tau = controller.step(in.t, in.theta, in.desired, in.ahead);
    advance(tau);
    return tau;
  }
};

}  // namespace anmpc_test
