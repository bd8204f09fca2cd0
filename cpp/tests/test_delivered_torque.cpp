// DeliveredTorque, the controller's model of the actuator, against two
// independent computations: the physical plant's actuator (the lag solved over
// RK4's substeps, the delay in a line of its own), on random commands for lags
// of 0-5 ms and delays of 0-4 periods; and the lag's closed-form response to a
// held step, u (1 - e^(-t / lag)), averaged over each period. A deliberate slip
// (the delay one period short) must fail the first.
#include <cmath>
#include <cstdio>
#include <random>

#include "anmpc/delivered_torque.hpp"
#include "anmpc/physical_plant.hpp"
#include "test_support.hpp"

namespace {

using namespace anmpc;

constexpr Real dt = 1e-3;

// The largest gap over 500 periods between the model and the plant's
// delivered torque, for the model's `delay` and the plant's `plant_delay`.
Real worst_gap(Real lag, int delay, int plant_delay, unsigned seed) {
  PlantEffects effects;
  effects.actuator_lag = lag;
  effects.torque_delay = plant_delay;
  PhysicalPlant plant(ArmParams::nominal(), dt, 4, effects);
  plant.reset(Vec4::Zero());
  ArmModel model;
  model.actuator_lag = lag;
  model.torque_delay = delay;
  DeliveredTorque delivered(model.torque_delay, model.actuator_lag, dt);
  std::mt19937 random(seed);
  std::uniform_real_distribution<Real> command(-0.5, 0.5);
  Real worst = 0.0;
  for (int k = 0; k < 500; ++k) {
    const Vec2 tau(command(random), command(random));
    plant.step(tau);
    const Vec2 model = delivered.over_period(tau);
    worst = std::max(worst, (model - plant.applied_torque()).cwiseAbs().maxCoeff());
  }
  return worst;
}

void matches_the_plant() {
  const Real lags[] = {0.0, 1e-5, 5e-4, 2e-3, 5e-3};
  for (int delay = 0; delay <= ArmModel::max_torque_delay; ++delay) {
    for (const Real lag : lags) CHECK(worst_gap(lag, delay, delay, 7u + static_cast<unsigned>(delay)) < 1e-14);
  }
  CHECK(worst_gap(2e-3, 1, 2, 3u) > 0.1);  // the slip
}

void matches_the_step_response() {
  const Real lag = 3e-3, u = 2.0;
  ArmModel model;
  model.actuator_lag = lag;
  model.torque_delay = 2;
  DeliveredTorque delivered(model.torque_delay, model.actuator_lag, dt);
  Real worst = 0.0;
  for (int k = 0; k < 40; ++k) {
    const Vec2 mean = delivered.over_period(Vec2(u, -u));
    // Emitted at period 0, acting from period 2: the mean of u (1 - e^(-s / lag))
    // over s in [(k - 2) dt, (k - 1) dt].
    Real expected = 0.0;
    if (k >= 2) {
      const Real a = (k - 2) * dt, b = a + dt;
      expected = u * (1.0 - lag / dt * (std::exp(-a / lag) - std::exp(-b / lag)));
    }
    worst = std::max({worst, std::abs(mean(0) - expected), std::abs(mean(1) + expected)});
  }
  CHECK(worst < 1e-14);
  delivered.reset();
  CHECK(delivered.over_period(Vec2(u, u)).isZero(0.0));  // nothing pending after a reset
}

}  // namespace

int main() {
  matches_the_plant();
  matches_the_step_response();
  if (anmpc_test::failures == 0) std::puts("delivered torque: ok");
  return anmpc_test::failures == 0 ? 0 : 1;
}
