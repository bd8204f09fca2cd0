// The momentum chain (docs/design.md §12): kinematic velocity filters, the
// generalized-momentum least squares of P1 and P2, and the residual detector
// with its fault size; first derivatives only, for real encoders.
#pragma once

#include <cstdint>

#include "anmpc/chain.hpp"
#include "anmpc/kinematic_filter.hpp"
#include "anmpc/momentum_estimator.hpp"

ANMPC_NAMESPACE_BEGIN

class MomentumChain {
 public:
  using Output = MomentumOutput;
  MomentumChain(const ControllerConfig& config, const ArmModel& model, const ArmParams& initial_estimate);
  void reset(const ArmParams& initial_estimate) noexcept;
  Measurement measure(const Vec2& theta) noexcept { return velocity_filter_.update(theta); }
  void estimate(const ChainStep& step, StepInfo& info) noexcept;
  Vec4 law_p1() const noexcept { return fitted_p1_; }
  Vec3 law_p2() const noexcept { return fitted_p2_.head<3>(); }
  JointTerms fitted_terms() const noexcept { return {fitted_p2_(3)}; }  // a2, from P2
  // Both fits accepted once: their solutions are the estimates themselves
  // (no filter fills behind them), and the law takes them at once.
  int estimates_needed() const noexcept { return 1; }
  void detect(const ChainStep& step, const Vec4& p1, const Vec3& p2, StepInfo& info) noexcept;

 private:
  // The fits start again from the initial estimate (at reset, and when the arm
  // changed), joint 2's rotor inertia as it was.
  void restart_fits(const ArmParams& initial_estimate) noexcept;
  void record_verdict(StepInfo& info) const noexcept;

  std::int64_t refit_wait_periods_;  // residual.refit_wait in periods
  KinematicFilter velocity_filter_;
  // The delivered torque through the same filter as the angle, so that the
  // momentum rows and the residual compare like with like.
  KinematicFilter torque_filter_;
  MomentumEstimator momentum_;
  ResidualDetector residual_;
  Vec4 fitted_p1_;  // the last accepted solutions: (c1, c2, c3, mu1)
  Vec4 fitted_p2_;  // and (c2, c3, mu2, a2)
  // Periods left in which, after the start or a restart of the fits, the
  // residual test waits for both joints to be (re-)fitted.
  std::int64_t refit_wait_ = 0;
  bool refitted_[2] = {false, false};
};

ANMPC_NAMESPACE_END
