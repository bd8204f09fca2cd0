// The residual test's static-force allowance (residual_static_torque, docs/
// design.md §12, "Static forces"), on the detector alone with exact inputs:
// joint 2 held still under a constant torque, as static friction holds it,
// reads r = -tau, a total fault. Within the allowance it must not be
// flagged; beyond it, or without it, it must be (a total fault at rest is
// still found); and a joint moving faster than residual_static_speed under
// the same torque is judged without the allowance.
#include <cstdio>

#include "anmpc/controller_config.hpp"
#include "anmpc/residual_detector.hpp"
#include "test_support.hpp"

namespace {

using namespace anmpc;

constexpr Real dt = 1e-3;

// Whether joint 2 is flagged, kept at `speed` for 2 s: over the first
// second (the residual's noise level learned) as the model says, over the
// next under the torque `held` beyond its viscous friction's, which a static
// force takes.
bool flagged(Real held, const Vec2& allowance, Real speed) {
  ResidualConfig config = momentum_chain_config().residual;
  config.static_torque = allowance;
  config.friction_width = 0.0;  // no friction hypothesis: the allowance alone decides
  ResidualDetector detector(dt, ArmModel{}.link1_length, MomentumConfig{}.coulomb_width, config);
  const ArmParams p = ArmParams::nominal();
  Row1Params p1 = Row1Params::Zero();
  Row2Params p2 = Row2Params::Zero();
  p1.head<4>() << p.c1, p.c2, p.c3, p.mu1;
  p2.head<3>() << p.c2, p.c3, p.mu2;
  Measurement m;
  for (int k = 0; k < 2000; ++k) {
    m.theta(1) = speed * k * dt;
    m.velocity(1) = speed;
    const ElbowAngle elbow(m.theta(1));
    const Vec2 torque(0.0, p.mu2 * speed + (k >= 1000 ? held : 0.0));
    detector.update(m, elbow, p1, p2, torque, true, config);
    if (detector.fault(1)) return true;
  }
  return false;
}

}  // namespace

int main() {
  const Vec2 none(0.0, 0.0), allowance(0.3, 0.3);
  CHECK(flagged(0.2, none, 0.0));        // without the allowance: a "total fault"
  CHECK(!flagged(0.2, allowance, 0.0));  // within it, at rest: no fault
  CHECK(!flagged(-0.2, allowance, 0.0));
  CHECK(!flagged(0.2, allowance, 0.2));  // creeping under residual_static_speed
  CHECK(flagged(0.5, allowance, 0.0));   // beyond it: a fault the static forces cannot explain
  CHECK(flagged(0.2, allowance, 0.5));   // moving: judged without the allowance
  if (anmpc_test::failures == 0) std::puts("residual static allowance: ok");
  return anmpc_test::failures == 0 ? 0 : 1;
}
