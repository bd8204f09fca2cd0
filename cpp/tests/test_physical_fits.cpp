// The momentum chain takes only physical fits (issue: physical estimates
// only). Joint 1's torques are made, along a smooth motion with exact
// derivatives, from a row with c1 too small for the (c2, c3) beside it: the
// fit of P1 finds that row, which describes no arm (c1 c2 - c2^2 - c3^2 < 0),
// and the model the law and the residual use must never become it. The same
// motion with a physical c1 must be adopted: the check would fail if the
// chain took no fit at all.
#include <cmath>
#include <cstdio>

#include "anmpc/momentum_chain.hpp"
#include "test_support.hpp"

namespace {

using namespace anmpc;

struct Motion {
  Vec2 position, velocity, acceleration;
};

Motion motion_at(Real t) {
  const Real a = 0.6, b = 0.3, c = 0.8, d = 0.2;
  Motion m;
  m.position << a * std::sin(2.0 * t) + b * std::sin(5.3 * t), c * std::sin(3.1 * t + 0.4) + d * std::sin(7.0 * t);
  m.velocity << 2.0 * a * std::cos(2.0 * t) + 5.3 * b * std::cos(5.3 * t),
      3.1 * c * std::cos(3.1 * t + 0.4) + 7.0 * d * std::cos(7.0 * t);
  m.acceleration << -4.0 * a * std::sin(2.0 * t) - 5.3 * 5.3 * b * std::sin(5.3 * t),
      -3.1 * 3.1 * c * std::sin(3.1 * t + 0.4) - 49.0 * d * std::sin(7.0 * t);
  return m;
}

// Joint 1's torque from its own row, with `c1`; joint 2's from the nominal arm.
Vec2 torque_at(Real t, Real c1) {
  const Motion m = motion_at(t);
  const ArmParams nominal = ArmParams::nominal();
  ArmParams row1 = nominal;
  row1.c1 = c1;
  const ElbowAngle elbow(m.position(1));
  return Vec2(inverse_dynamics(row1, elbow, m.velocity, m.acceleration)(0),
              inverse_dynamics(nominal, elbow, m.velocity, m.acceleration)(1));
}

struct Outcome {
  int nonphysical_fits = 0;     // steps whose P1 fit was ok and not physical
  int nonphysical_models = 0;   // steps whose model in use was not physical
  Real final_c1 = 0.0;          // the model's c1 at the end
};

Outcome run(Real c1) {
  const ControllerConfig config = momentum_chain_config();
  const ArmParams initial = ArmParams::nominal();
  MomentumChain chain(config, ArmModel{}, initial);
  Vec2 lag1 = Vec2::Zero(), lag2 = Vec2::Zero();
  Outcome out;
  for (int k = 0; k < 6000; ++k) {
    const Real t = k * config.dt;
    const Measurement measurement = chain.measure(motion_at(t).position);
    const ElbowAngle elbow(measurement.theta(1));
    StepInfo info;
    chain.estimate(ChainStep{config, initial, measurement, elbow, lag1, lag2, lag1}, info);
    const Vec4& p1 = info.raw_p1;
    const auto physical = [](const Vec4& p) { return ArmParams{p(0), p(1), p(2), p(3), 0.0}.is_physical(); };
    if (info.status_p1 == EstimateStatus::ok && !physical(p1)) ++out.nonphysical_fits;
    if (!physical(chain.law_p1())) ++out.nonphysical_models;
    lag2 = lag1;
    lag1 = torque_at(t + 0.5 * config.dt, c1);  // the mean torque over the period that follows
  }
  out.final_c1 = chain.law_p1()(0);
  return out;
}

}  // namespace

int main() {
  const Outcome bad = run(0.02);  // 0.02 * 0.0173 - 0.0173^2 - 0.0152^2 < 0
  std::printf("non-physical c1: %d non-physical fits, %d steps with a non-physical model, c1 %.4f\n",
              bad.nonphysical_fits, bad.nonphysical_models, bad.final_c1);
  CHECK(bad.nonphysical_fits > 100);
  CHECK(bad.nonphysical_models == 0);
  const Outcome good = run(0.09);
  std::printf("physical c1: %d non-physical fits, c1 %.5f\n", good.nonphysical_fits, good.final_c1);
  CHECK(good.nonphysical_fits == 0);
  CHECK(std::fabs(good.final_c1 - 0.09) < 1e-3);
  return anmpc_test::failures == 0 ? 0 : 1;
}
