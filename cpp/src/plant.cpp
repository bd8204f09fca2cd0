#include "anmpc/plant.hpp"

#include <cmath>

ANMPC_NAMESPACE_BEGIN

// Refused arguments (validation.hpp): host builds throw; builds without
// exceptions keep the previous value, or build the nominal arm at 1 ms.
Plant::Plant(const ArmParams& params, Real dt, int substeps)
    : params_(params), dt_(dt), substeps_(substeps) {
  const bool bad = refused(check(params)) ||
                   refused(std::isfinite(dt) && dt > 0.0 ? Issue{} : Issue{"dt", "must be finite and > 0", dt}) ||
                   refused(substeps >= 1 ? Issue{} : Issue{"substeps", "must be >= 1", Real(substeps)});
  if (bad) {
    params_ = ArmParams::nominal();
    dt_ = 1e-3;
    substeps_ = 1;
  }
}

void Plant::reset(const Vec4& state, Real time) {
  if (refused(state.allFinite() ? Issue{} : Issue{"state", "every entry must be finite", state.sum()}) ||
      refused(std::isfinite(time) ? Issue{} : Issue{"time", "must be finite", time})) {
    return;
  }
  state_ = state;
  start_time_ = time;
  steps_ = 0;
}

void Plant::set_params(const ArmParams& params) {
  if (!refused(check(params))) params_ = params;
}

void Plant::set_fault_gains(const Vec2& gains) {
  const char* names[] = {"h1", "h2"};
  for (int i = 0; i < 2; ++i) {
    if (refused(gains(i) >= 0.0 && gains(i) <= 1.0 ? Issue{} : Issue{names[i], "fault gain must be in [0, 1]", gains(i)})) {
      return;
    }
  }
  gains_ = gains;
}

Vec2 Plant::acceleration(const Vec4& x, const Vec2& tau) const noexcept {
  return acceleration(x, tau, ElbowAngle(x(1)));
}

Vec4 Plant::derivative(const Vec4& x, const Vec2& tau, const ElbowAngle& elbow) const noexcept {
  Vec4 dx;
  dx << x.tail<2>(), acceleration(x, tau, elbow);
  return dx;
}

const Vec4& Plant::step(const Vec2& tau) noexcept {
  const Real h = dt_ / substeps_;
  Vec4 x = state_;
  // One sincos a period: the stages' elbow angles lie within a few mrad of
  // the period's first, and angle addition gives their trig from its.
  const Real theta2 = x(1);
  const ElbowAngle start(theta2);
  const auto derivative_at = [&](const Vec4& stage) {
    const Real shift = stage(1) - theta2;
    return derivative(stage, tau,
                      std::fabs(shift) <= ElbowAngle::max_shift ? start.shifted(shift) : ElbowAngle(stage(1)));
  };
  for (int i = 0; i < substeps_; ++i) {
    const Vec4 k1 = derivative_at(x);
    const Vec4 k2 = derivative_at(x + 0.5 * h * k1);
    const Vec4 k3 = derivative_at(x + 0.5 * h * k2);
    const Vec4 k4 = derivative_at(x + h * k3);
    x += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  state_ = x;
  ++steps_;
  return state_;
}

ANMPC_NAMESPACE_END
