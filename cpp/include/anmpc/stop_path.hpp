// The path a powered stop brings each joint to rest along (docs/design.md §7,
// "Stops"): from the angle and velocity at the stop, a constant deceleration
// to rest, then still; clipped to the position limits.
#pragma once

#include "anmpc/joint_limits.hpp"
#include "anmpc/precision.hpp"

ANMPC_NAMESPACE_BEGIN

class StopPath {
 public:
  void start(Real t, const Vec2& theta, const Vec2& velocity, Real deceleration) noexcept;
  // The path's angle at t (>= the start; before it, the start's).
  Vec2 at(Real t, const JointLimits& limits) const noexcept;
  // When joint i's path comes to rest.
  Real rest_time(int joint_index) const noexcept { return start_ + braking_time_(joint_index); }

 private:
  Real start_ = 0.0;
  Vec2 theta0_ = Vec2::Zero();
  Vec2 velocity0_ = Vec2::Zero();
  Vec2 braking_time_ = Vec2::Zero();
};

ANMPC_NAMESPACE_END
