#include "anmpc/paper_chain.hpp"

ANMPC_NAMESPACE_BEGIN

PaperChain::PaperChain(const PaperChainConfig& config, Real dt, Differentiation differentiation,
                       const ArmParams& p)
    : pair_with_lag1_(differentiation == Differentiation::exact || config.pairing == Pairing::lag1),
      estimates_needed_(config.mode_filter.min_fill),
      differentiator_(dt),
      estimator1_(config.tau_min, config.cond_max),
      estimator2_(config.tau_min, config.cond_max),
      // Phases 0..6: with mode_stride = 7 the seven filters take turns.
      filters1_{ModeFilter(config.mode_filter, p.c1, 0), ModeFilter(config.mode_filter, p.c2, 1),
                ModeFilter(config.mode_filter, p.c3, 2), ModeFilter(config.mode_filter, p.mu1, 3)},
      filters2_{ModeFilter(config.mode_filter, p.c2, 4), ModeFilter(config.mode_filter, p.c3, 5),
                ModeFilter(config.mode_filter, p.mu2, 6)},
      filter_scratch_(static_cast<std::size_t>(config.mode_filter.window)),
      detector_(config.v_threshold, config.confirm_steps) {}

void PaperChain::reset(const ArmParams& p) noexcept {
  differentiator_.reset();
  estimator1_.reset();
  estimator2_.reset();
  const Real priors1[] = {p.c1, p.c2, p.c3, p.mu1};
  const Real priors2[] = {p.c2, p.c3, p.mu2};
  for (int i = 0; i < 4; ++i) filters1_[static_cast<std::size_t>(i)].reset(priors1[i]);
  for (int i = 0; i < 3; ++i) filters2_[static_cast<std::size_t>(i)].reset(priors2[i]);
  detector_.reset();
}

Vec4 PaperChain::law_p1() const noexcept {
  const auto& f = filters1_;
  return Vec4(f[0].value(), f[1].value(), f[2].value(), f[3].value());
}

Vec3 PaperChain::law_p2() const noexcept {
  const auto& f = filters2_;
  return Vec3(f[0].value(), f[1].value(), f[2].value());
}

void PaperChain::estimate(const ChainStep& step, StepInfo& info) noexcept {
  const Measurement& m = step.measurement;
  // Row j pairs with the torque that drove the samples behind its differences.
  const Vec2 u = pair_with_lag1_ ? step.torque_lag1 : Vec2(0.5 * (step.torque_lag1 + step.torque_lag2));
  estimator1_.push(regressor_joint1(step.elbow, m.velocity, m.acceleration), u(0));
  estimator2_.push(regressor_joint2(step.elbow, m.velocity, m.acceleration), u(1));
  info.status_p1 = estimator1_.solve(info.raw_p1);
  info.status_p2 = estimator2_.solve(info.raw_p2);
  Real* const scratch = filter_scratch_.data();
  if (info.status_p1 == EstimateStatus::ok) {
    for (int i = 0; i < 4; ++i) filters1_[static_cast<std::size_t>(i)].push(info.raw_p1(i), scratch);
  }
  if (info.status_p2 == EstimateStatus::ok) {
    for (int i = 0; i < 3; ++i) filters2_[static_cast<std::size_t>(i)].push(info.raw_p2(i), scratch);
  }
}

void PaperChain::detect(const ChainStep&, const Vec4& p1, const Vec3& p2, StepInfo& info) noexcept {
  detector_.update(p1, p2);
  // The controller's reset made the output this chain's.
  if (auto* output = std::get_if<PaperOutput>(&info.output)) output->v = detector_.v();
  info.statistic = detector_.v().cwiseQuotient(detector_.thresholds());
  for (int i = 0; i < 2; ++i) {
    const bool fault = detector_.fault(i);
    info.fault[static_cast<std::size_t>(i)] = fault;
    info.fault_kind[static_cast<std::size_t>(i)] = fault ? FaultKind::total : FaultKind::none;
    info.h_hat(i) = fault ? 0.0 : 1.0;
  }
}

ANMPC_NAMESPACE_END
