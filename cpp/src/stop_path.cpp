#include "anmpc/stop_path.hpp"

#include <algorithm>
#include <cmath>

ANMPC_NAMESPACE_BEGIN

void StopPath::start(Real t, const Vec2& theta, const Vec2& velocity, Real deceleration) noexcept {
  start_ = t;
  theta0_ = theta;
  velocity0_ = velocity;
  braking_time_ = velocity.cwiseAbs() / deceleration;
}

Vec2 StopPath::at(Real t, const JointLimits& limits) const noexcept {
  Vec2 angle;
  for (int i = 0; i < 2; ++i) {
    const Real elapsed = std::clamp(t - start_, Real(0), braking_time_(i));
    const Real v0 = velocity0_(i);
    // v0 t - v0 t^2 / (2 T): decelerating from v0 to rest at t = T.
    const Real braking = braking_time_(i) > 0.0 ? elapsed / (2.0 * braking_time_(i)) : 0.0;
    angle(i) = theta0_(i) + v0 * elapsed * (1.0 - braking);
  }
  return limits.clip(angle);
}

ANMPC_NAMESPACE_END
