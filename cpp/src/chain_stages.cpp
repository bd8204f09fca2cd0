#include "anmpc/chain_stages.hpp"

ANMPC_NAMESPACE_BEGIN

PaperStages::PaperStages(const ControllerConfig& config, const ArmParams& p)
    : differentiator(config.dt),
      estimator1(config.tau_min, config.cond_max),
      estimator2(config.tau_min, config.cond_max),
      // Phases 0..6: with mode_stride = 7 the seven filters take turns.
      filters1{ModeFilter(config.mode_filter, p.c1, 0), ModeFilter(config.mode_filter, p.c2, 1),
               ModeFilter(config.mode_filter, p.c3, 2), ModeFilter(config.mode_filter, p.mu1, 3)},
      filters2{ModeFilter(config.mode_filter, p.c2, 4), ModeFilter(config.mode_filter, p.c3, 5),
               ModeFilter(config.mode_filter, p.mu2, 6)},
      filter_scratch(static_cast<std::size_t>(config.mode_filter.window)),
      detector(config.v_threshold, config.confirm_steps) {}

void PaperStages::reset(const ArmParams& p) noexcept {
  differentiator.reset();
  estimator1.reset();
  estimator2.reset();
  const Real priors1[] = {p.c1, p.c2, p.c3, p.mu1};
  const Real priors2[] = {p.c2, p.c3, p.mu2};
  for (int i = 0; i < 4; ++i) filters1[static_cast<std::size_t>(i)].reset(priors1[i]);
  for (int i = 0; i < 3; ++i) filters2[static_cast<std::size_t>(i)].reset(priors2[i]);
  detector.reset();
}

MomentumStages::MomentumStages(const ControllerConfig& config, const ArmParams& p, Real link1_length)
    : velocity_filter(config.momentum.velocity_bandwidth, config.dt),
      torque_filter(config.momentum.velocity_bandwidth, config.dt),
      momentum(config.dt, config.momentum),
      residual(config.dt, link1_length, config.residual),
      fitted_p1(p.c1, p.c2, p.c3, p.mu1),
      fitted_p2(p.c2, p.c3, p.mu2) {}

void MomentumStages::reset(const ArmParams& p) noexcept {
  velocity_filter.reset();
  torque_filter.reset();
  momentum.reset();
  residual.reset();
  restart_fits(p);
  refit_wait = 0;
  refitted[0] = refitted[1] = true;
}

void MomentumStages::restart_fits(const ArmParams& p) noexcept {
  fitted_p1 << p.c1, p.c2, p.c3, p.mu1;
  fitted_p2 << p.c2, p.c3, p.mu2;
}

ANMPC_NAMESPACE_END
