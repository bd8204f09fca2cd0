// Approximate differentiation (3), (4): only the angle is measured; velocity and
// acceleration are backward differences.
#pragma once

#include "anmpc/precision.hpp"
#include "anmpc/types.hpp"

ANMPC_NAMESPACE_BEGIN

// Angle, velocity and acceleration as a controller sees them at one sample,
// for an arm of N joints (the two-link controller's: Measurement).
template <int N>
struct JointMeasurement {
  using Vector = Eigen::Matrix<Real, N, 1>;
  Vector theta = Vector::Zero();
  Vector velocity = Vector::Zero();
  Vector acceleration = Vector::Zero();
};
using Measurement = JointMeasurement<2>;

class BackwardDifferentiator {
 public:
  explicit BackwardDifferentiator(Real dt) noexcept : inv_dt_(1.0 / dt) {}

  void reset() noexcept { primed_ = false; }

  // The first sample after reset fills the history, so velocity and acceleration start at 0.
  const Measurement& update(const Vec2& theta) noexcept {
    if (!primed_) {
      last_ = Measurement{theta, Vec2::Zero(), Vec2::Zero()};
      primed_ = true;
      return last_;
    }
    const Vec2 velocity = (theta - last_.theta) * inv_dt_;
    last_.acceleration = (velocity - last_.velocity) * inv_dt_;
    last_.velocity = velocity;
    last_.theta = theta;
    return last_;
  }

 private:
  Real inv_dt_;
  bool primed_ = false;
  Measurement last_;
};

ANMPC_NAMESPACE_END
