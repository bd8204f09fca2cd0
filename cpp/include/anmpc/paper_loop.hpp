// The paper scenario (section IV) as a C++ closed loop, step by step: the
// nominal arm, the payload on over 10-20 s of each 30 s cycle, and optionally
// joint 2's actuator failing. The C++ tests, the benchmarks and the
// microcontroller program run this one loop.
#pragma once

#include <cmath>

#include "anmpc/controller.hpp"
#include "anmpc/plant.hpp"
#include "anmpc/precision.hpp"
#include "anmpc/trajectory.hpp"

ANMPC_NAMESPACE_BEGIN

struct PaperLoop {
  Plant plant{ArmParams::nominal(), 1e-3, 4};
  Controller controller;
  CosineTrajectory desired{Vec2(0.5, 0.4), Vec2(0.5, 0.7), Vec2(0, 0)};
  long fault_step;  // joint 2's gain drops to 0 at this period; -1: never
  long k = 0;

  explicit PaperLoop(const ControllerConfig& config = {}, long fault_at = -1)
      : controller(config, ArmParams::nominal()), fault_step(fault_at) {
    Vec4 start;
    start << desired.at(0.0), 0.0, 0.0;
    plant.reset(start);
  }

  // What the controller is given in the current period: time, measured angle,
  // theta_s(t) and theta_s(t + H dt).
  struct Inputs {
    Real t;
    Vec2 theta, desired, ahead;
  };

  // Applies the events of this period and returns the controller's inputs.
  Inputs inputs() noexcept {
    if (k % 30000 == 10000) plant.set_params(ArmParams::payload());
    if (k % 30000 == 20000) plant.set_params(ArmParams::nominal());
    if (k == fault_step) plant.set_fault_gains(Vec2(1.0, 0.0));
    const Real t = static_cast<Real>(k) * 1e-3;
    return {t, plant.state().head<2>(), desired.at(t), desired.at(t + controller.config().horizon_time())};
  }

  void advance(const Vec2& tau) noexcept {
    plant.step(tau);
    ++k;
  }

  // One closed-loop period.
  Vec2 step() noexcept {
    const Inputs in = inputs();
    const Vec2 tau = controller.step(in.t, in.theta, in.desired, in.ahead);
    advance(tau);
    return tau;
  }
};

ANMPC_NAMESPACE_END
