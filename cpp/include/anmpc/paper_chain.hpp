// The paper's chain (sections III-B to III-E): backward differences, the
// window estimators of P1 and P2, the mode filters, and the V test on the
// filtered estimates.
#pragma once

#include <array>

#include "anmpc/chain.hpp"
#include "anmpc/fault_detector.hpp"
#include "anmpc/mode_filter.hpp"

ANMPC_NAMESPACE_BEGIN

class PaperChain {
 public:
  using Output = PaperOutput;
  // `differentiation`: how the controller's steps measure velocity (exact
  // derivatives pair each row with the torque one period back).
  PaperChain(const PaperChainConfig& config, Real dt, Differentiation differentiation,
             const ArmParams& initial_estimate);
  void reset(const ArmParams& initial_estimate) noexcept;
  Measurement measure(const Vec2& theta) noexcept { return differentiator_.update(theta); }
  void estimate(const ChainStep& step, StepInfo& info) noexcept;
  Vec4 law_p1() const noexcept;
  Vec3 law_p2() const noexcept;
  JointTerms fitted_terms() const noexcept { return {}; }  // the paper's arm has none
  // The mode filters' fill: until then they report their priors.
  int estimates_needed() const noexcept { return estimates_needed_; }
  void detect(const ChainStep& step, const Vec4& p1, const Vec3& p2, StepInfo& info) noexcept;

 private:
  // Row j pairs with tau(j-1) (exact derivatives, or the lag1 pairing), else
  // with the mean of tau(j-1) and tau(j-2) (docs/design.md §5).
  bool pair_with_lag1_;
  int estimates_needed_;  // mode_min_fill
  BackwardDifferentiator differentiator_;
  WindowEstimator<4> estimator1_;
  WindowEstimator<3> estimator2_;
  std::array<ModeFilter, 4> filters1_;  // c1, c2, c3, mu1 over h1
  std::array<ModeFilter, 3> filters2_;  // c2, c3, mu2 over h2
  SampleBuffer filter_scratch_;         // the window's length: the filters' rebuilds share it
  FaultDetector detector_;
};

ANMPC_NAMESPACE_END
