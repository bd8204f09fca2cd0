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
  Vec4 law_p1() const noexcept { return fitted_p1_.head<4>(); }
  Vec3 law_p2() const noexcept { return fitted_p2_.head<3>(); }
  // a2 from P2; gravity's G(0), G(1) from P1 and G(2), G(3) from P2, as the
  // law takes c2, c3 from the better-conditioned P2; each joint's friction
  // from its own row.
  JointTerms fitted_terms() const noexcept {
#if ANMPC_ARM_TERMS
    return {fitted_p2_(3), Vec4(fitted_p1_(5), fitted_p1_(6), fitted_p2_(5), fitted_p2_(6)),
            Vec2(fitted_p1_(4), fitted_p2_(4))};
#else
    return {fitted_p2_(3)};
#endif
  }
  // Both fits accepted once: their solutions are the estimates themselves
  // (no filter fills behind them), and the law takes them at once.
  int estimates_needed() const noexcept { return 1; }
  void detect(const ChainStep& step, const Vec4& p1, const Vec3& p2, StepInfo& info) noexcept;

 private:
  // The fits start again from the initial estimate (at reset, and when the arm
  // changed), the real arm's terms as they were.
  void restart_fits(const ArmParams& initial_estimate) noexcept;
  void record_verdict(StepInfo& info) const noexcept;

  std::int64_t refit_wait_periods_;  // residual.refit_wait in periods
  KinematicFilter velocity_filter_;
  // The delivered torque through the same filter as the angle, so that the
  // momentum rows and the residual compare like with like.
  KinematicFilter torque_filter_;
  MomentumEstimator momentum_;
  ResidualDetector residual_;
  Row1Params fitted_p1_;  // the last accepted solutions
  Row2Params fitted_p2_;
  // Periods left in which, after the start or a restart of the fits, the
  // residual test waits for both joints to be (re-)fitted.
  std::int64_t refit_wait_ = 0;
  bool refitted_[2] = {false, false};
};

ANMPC_NAMESPACE_END
