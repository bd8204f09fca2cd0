#include "anmpc/plant.hpp"

#include <cmath>

ANMPC_NAMESPACE_BEGIN

namespace {

// The trig of a stage whose elbow moved beyond ElbowShift::max_shift within
// the period (faster than 50 rad/s at 1 ms), out of line and marked cold: the compiler
// then lays out and allocates the RK4 loop as if it never ran (1,638 -> 1,561
// instructions a step with GCC 12).
#if defined(__GNUC__)
[[gnu::cold, gnu::noinline]]
#endif
ElbowAngle far_elbow(Real theta2) noexcept {
  return ElbowAngle(theta2);
}

}  // namespace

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
  return forward_dynamics(params_, ElbowAngle(x(1)), x.tail<2>(), gains_.cwiseProduct(tau));
}

const Vec4& Plant::step(const Vec2& tau) noexcept {
  const Real h = dt_ / substeps_;
  const Vec2 effective_torque = gains_.cwiseProduct(tau);  // held over the period
  Vec2 position = state_.head<2>();
  Vec2 velocity = state_.tail<2>();
  // One sincos a period: the stages' elbow angles lie within a few mrad of
  // the period's first, and angle addition gives their trig from its.
  const Real theta2 = position(1);
  const ElbowAngle start(theta2);
  const ElbowShift shift_from_start(start);
  const auto acceleration_at = [&](Real stage_theta2, const Vec2& stage_velocity) {
    const Real shift = stage_theta2 - theta2;
    const ElbowAngle elbow = std::fabs(shift) <= ElbowShift::max_shift ? shift_from_start.at(shift) : far_elbow(stage_theta2);
    return forward_dynamics(params_, elbow, stage_velocity, effective_torque);
  };
  // Classical RK4 on (position, velocity): a stage's position derivative is
  // its velocity, so only the accelerations need the dynamics.
  for (int i = 0; i < substeps_; ++i) {
    const Vec2 v1 = velocity;
    // The first stage is at the period's start, whose trig is `start` itself.
    const Vec2 a1 = i == 0 ? forward_dynamics(params_, start, v1, effective_torque) : acceleration_at(position(1), v1);
    const Vec2 v2 = velocity + 0.5 * h * a1;
    const Vec2 a2 = acceleration_at(position(1) + 0.5 * h * v1(1), v2);
    const Vec2 v3 = velocity + 0.5 * h * a2;
    const Vec2 a3 = acceleration_at(position(1) + 0.5 * h * v2(1), v3);
    const Vec2 v4 = velocity + h * a3;
    const Vec2 a4 = acceleration_at(position(1) + h * v3(1), v4);
    position += (h / 6.0) * (v1 + 2.0 * v2 + 2.0 * v3 + v4);
    velocity += (h / 6.0) * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
  }
  state_.head<2>() = position;
  state_.tail<2>() = velocity;
  ++steps_;
  return state_;
}

ANMPC_NAMESPACE_END
