// The paper scenario's closed loop, step by step, for the C++ tests and benchmarks.
#pragma once

#include <cmath>

#include "anmpc/controller.hpp"
#include "anmpc/plant.hpp"
#include "anmpc/trajectory.hpp"

namespace anmpc_test {

struct PaperLoop {
  anmpc::Plant plant{anmpc::ArmParams::nominal(), 1e-3, 4};
  anmpc::Controller controller{anmpc::ControllerConfig{}, anmpc::ArmParams::nominal()};
  anmpc::CosineTrajectory desired{anmpc::Vec2(0.5, 0.4), anmpc::Vec2(0.5, 0.7), anmpc::Vec2(0, 0)};
  long k = 0;

  PaperLoop() {
    anmpc::Vec4 start;
    start << desired.at(0.0), 0.0, 0.0;
    plant.reset(start);
  }

  // What the controller is given in the current period: time, measured angle,
  // theta_s(t) and theta_s(t + H dt).
  struct Inputs {
    double t;
    anmpc::Vec2 theta, desired, ahead;
  };

  // Applies the payload schedule (on over 10-20 s of each 30 s cycle) and
  // returns this period's controller inputs.
  Inputs inputs() noexcept {
    if (k % 30000 == 10000) plant.set_params(anmpc::ArmParams::payload());
    if (k % 30000 == 20000) plant.set_params(anmpc::ArmParams::nominal());
    const double t = static_cast<double>(k) * 1e-3;
    return {t, plant.state().head<2>(), desired.at(t), desired.at(t + 0.01)};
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
