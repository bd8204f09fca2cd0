// The causal velocity estimate of the momentum chain: per joint, a
// constant-acceleration (alpha-beta-gamma) tracking filter on the measured
// angle, its three poles placed together at exp(-bandwidth dt).
//
// Chosen over a sliding polynomial fit because it has no lag for motions of
// constant acceleration (a centred fit lags by half its window, an end-point
// fit is several times noisier), costs O(1) per step with no history, and,
// being a stable filter, forgets round-off instead of accumulating it.
// Reading a still quantized angle it settles to exactly zero velocity, so the
// law does not chatter at rest.
#pragma once

#include <cmath>

#include "anmpc/differentiator.hpp"
#include "anmpc/precision.hpp"
#include "anmpc/types.hpp"

ANMPC_NAMESPACE_BEGIN

// For N joints, each filtered alone (the two-link chain's: KinematicFilter).
template <int N>
class JointKinematicFilter {
 public:
  using Vector = Eigen::Matrix<Real, N, 1>;

  // bandwidth in rad/s; the gains hold for this dt only.
  JointKinematicFilter(Real bandwidth, Real dt) noexcept : dt_(dt) {
    const Real p = std::exp(-bandwidth * dt);
    const Real q = 1.0 - p;
    gain_angle_ = 1.0 - p * p * p;
    gain_velocity_ = 1.5 * q * q * (1.0 + p);
    gain_acceleration_ = 0.5 * q * q * q;
  }

  void reset() noexcept { primed_ = false; }

  // The estimate at this sample: filtered angle, velocity and acceleration.
  const JointMeasurement<N>& update(const Vector& theta) noexcept {
    if (!primed_) {
      // At rest at the first reading.
      estimate_.theta = theta;
      step_velocity_.setZero();
      half_step_acceleration_.setZero();
      primed_ = true;
    } else {
      // Predict one period ahead, in units of the angle: x = (theta, v dt, a dt^2 / 2).
      const Vector predicted = estimate_.theta + step_velocity_ + half_step_acceleration_;
      const Vector predicted_velocity = step_velocity_ + 2.0 * half_step_acceleration_;
      const Vector innovation = theta - predicted;
      estimate_.theta = predicted + gain_angle_ * innovation;
      step_velocity_ = predicted_velocity + gain_velocity_ * innovation;
      half_step_acceleration_ += gain_acceleration_ * innovation;
    }
    estimate_.velocity = step_velocity_ / dt_;
    estimate_.acceleration = 2.0 * half_step_acceleration_ / (dt_ * dt_);
    return estimate_;
  }

  const JointMeasurement<N>& estimate() const noexcept { return estimate_; }

 private:
  Real dt_;
  Real gain_angle_, gain_velocity_, gain_acceleration_;
  bool primed_ = false;
  // The state (theta, v dt, a dt^2 / 2): the filtered angle is the estimate's.
  Vector step_velocity_ = Vector::Zero();
  Vector half_step_acceleration_ = Vector::Zero();
  JointMeasurement<N> estimate_;
};

using KinematicFilter = JointKinematicFilter<2>;

ANMPC_NAMESPACE_END
