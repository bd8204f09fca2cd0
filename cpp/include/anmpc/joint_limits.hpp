// The joints' limits and the reference that keeps to them (docs/design.md §7,
// "Limits"): the law follows the desired path clipped to the position limits
// and moving no faster than the velocity limits, so a step in the desired
// path is followed at the velocity limit, not with thousands of N m.
#pragma once

#include <cmath>

#include "anmpc/controller_config.hpp"
#include "anmpc/precision.hpp"

ANMPC_NAMESPACE_BEGIN

// A view of the config's limits (it holds no copy: the controller's RAM is
// budgeted, docs/embedded.md).
struct JointLimits {
  const Vec2& theta_min;
  const Vec2& theta_max;
  const Vec2& velocity_max;

  explicit JointLimits(const ControllerConfig& c) noexcept
      : theta_min(c.theta_min), theta_max(c.theta_max), velocity_max(c.velocity_max) {}

  bool inside(const Vec2& theta) const noexcept {
    return (theta.array() >= theta_min.array()).all() && (theta.array() <= theta_max.array()).all();
  }
  Vec2 clip(const Vec2& theta) const noexcept { return theta.cwiseMax(theta_min).cwiseMin(theta_max); }
};

// The desired path as the law may follow it: clipped to the position limits,
// then moved toward by at most velocity_max per unit of time. Where the
// desired path keeps to the limits the governed one is the desired path,
// bit for bit (no arithmetic on it).
class ReferenceGovernor {
 public:
  // The governed angle starts where the arm is (inside the limits).
  void start(const JointLimits& limits, const Vec2& theta) noexcept { now_ = limits.clip(theta); }

  // This period's reference (`dt` on from the last) and the one `horizon_time`
  // ahead. `desired` must be inside the position limits (the controller
  // stops on one that is not); `desired_ahead` is clipped.
  void follow(const JointLimits& limits, Real dt, Real horizon_time, const Vec2& desired,
              const Vec2& desired_ahead) noexcept {
    const Vec2 target_ahead = limits.clip(desired_ahead);
    for (int i = 0; i < 2; ++i) {
      now_(i) = approach(now_(i), desired(i), limits.velocity_max(i) * dt);
      ahead_(i) = approach(now_(i), target_ahead(i), limits.velocity_max(i) * horizon_time);
    }
  }

  const Vec2& now() const noexcept { return now_; }
  const Vec2& ahead() const noexcept { return ahead_; }

 private:
  static Real approach(Real from, Real to, Real max_step) noexcept {
    const Real gap = to - from;
    return std::fabs(gap) <= max_step ? to : from + std::copysign(max_step, gap);
  }

  Vec2 now_ = Vec2::Zero();
  Vec2 ahead_ = Vec2::Zero();
};

ANMPC_NAMESPACE_END
