#include "anmpc/momentum_chain.hpp"

#include <cmath>

ANMPC_NAMESPACE_BEGIN

namespace {

// Joint 1's row describes a whole arm (c1, c2, c3 and mu1): physical when that
// arm is, whatever mu2. Joint 2's row (c2, c3, mu2) fits some physical arm
// whenever c2 > 0 and mu2 >= 0 (any c3 with a large enough c1). Their a2 and
// Coulomb friction are projected onto the physical set before
// (projected_row1, projected_row2); gravity may pull any way: finite is
// physical.
bool physical_row1(const Row1Params& p1) noexcept {
#if ANMPC_ARM_TERMS
  if (!p1.tail<row1_parameters - 4>().allFinite()) return false;
#endif
  return ArmParams{p1(0), p1(1), p1(2), p1(3), 0.0}.is_physical();
}
bool physical_row2(const Row2Params& p2) noexcept { return p2.allFinite() && p2(0) > 0.0 && p2(2) >= 0.0; }

// The fits with the terms whose prior mean is zero projected onto the
// physical set: a negative rotor inertia or friction (the noise about that
// zero) is zero.
Row1Params projected_row1(Row1Params p1) noexcept {
#if ANMPC_ARM_TERMS
  p1(4) = std::max(p1(4), Real(0));
#endif
  return p1;
}
Row2Params projected_row2(Row2Params p2) noexcept {
  p2(3) = std::max(p2(3), Real(0));
#if ANMPC_ARM_TERMS
  p2(4) = std::max(p2(4), Real(0));
#endif
  return p2;
}

// `p1`: joint 1's model in use, whose gravity of link 1 stays; link 2's
// (G(2), G(3)) follows P2 as c2, c3 do.
Row1Params joint1_from_point_mass(const ArmParams& p, const Row1Params& p1, const Row2Params& p2,
                                  Real link1_length) noexcept {
  // P1 pins its parameters down more slowly than P2. Until it has, joint 1's
  // model follows P2 as if the change were a point mass m at s on link 2: it
  // adds m s^2 to c2, m l1 s to c3 and m (l1^2 + s^2) = dc2 + dc3^2 / dc2 to c1.
  // A change that no point mass on the link explains keeps c1 as it was:
  // an underestimated inertia only softens the law, an overestimated one can
  // destabilize it.
  const Real dc2 = p2(0) - p.c2;
  const Real dc3 = p2(1) - p.c3;
  const Real position = dc2 > 0.0 && dc3 > 0.0 ? link1_length * dc2 / dc3 : 0.0;
  const bool on_link = position >= 0.05 && position <= 0.35;
  const Real dc1 = on_link ? dc2 + dc3 * dc3 / dc2 : 0.0;
  Row1Params follower = p1;
  follower.head<4>() << p.c1 + dc1, p2(0), p2(1), p.mu1;
#if ANMPC_ARM_TERMS
  follower.tail<2>() = p2.tail<2>();
#endif
  return follower;
}

}  // namespace

MomentumChain::MomentumChain(const ControllerConfig& config, const ArmModel& model, const ArmParams& p)
    : refit_wait_periods_(std::llround(config.residual.refit_wait / config.dt)),
      velocity_filter_(config.momentum.velocity_bandwidth, config.dt),
      torque_filter_(config.momentum.velocity_bandwidth, config.dt),
      momentum_(config.dt, config.momentum),
      residual_(config.dt, model.link1_length, config.momentum.coulomb_width, config.residual),
      fitted_p1_(Row1Params::Zero()),
      fitted_p2_(Row2Params::Zero()) {
  restart_fits(p);
  momentum_.set_prior(fitted_p1_, fitted_p2_);
}

void MomentumChain::reset(const ArmParams& p) noexcept {
  velocity_filter_.reset();
  torque_filter_.reset();
  momentum_.reset();
  residual_.reset();
  fitted_p1_.tail<row1_parameters - 4>().setZero();
  fitted_p2_.tail<row2_parameters - 3>().setZero();
  restart_fits(p);
  momentum_.set_prior(fitted_p1_, fitted_p2_);
  // The start is a restart: the initial estimate may be wrong (and holds no
  // real arm's terms), so neither the change test nor the residual test judges
  // the arm by it before the fits have their first solutions.
  refit_wait_ = refit_wait_periods_;
  refitted_[0] = refitted_[1] = false;
}

void MomentumChain::restart_fits(const ArmParams& p) noexcept {
  // The real arm's terms stay: a payload changes the links.
  fitted_p1_.head<4>() << p.c1, p.c2, p.c3, p.mu1;
  fitted_p2_.head<3>() << p.c2, p.c3, p.mu2;
}

void MomentumChain::estimate(const ChainStep& step, StepInfo& info) noexcept {
  // The rows pair the motion with the torque the joints were believed to
  // receive: the command as the model's actuator delivers it, and after a
  // compensated partial fault h_hat times that.
  const Vec2& torque = torque_filter_.update(step.delivered).theta;
  // Changes are judged against the models in use, once joint 2 (and through
  // it joint 1) has a model fitted after the last change.
  if (momentum_.update(step.measurement, step.elbow, info.h_hat.cwiseProduct(torque), fitted_p1_, fitted_p2_,
                       refitted_[1])) {
    // The arm changed (a payload taken or dropped). Until the fits hold new
    // rows, the law uses the initial estimate: overestimated inertia makes the
    // law's loop gain too high, so a stale heavier model must not linger.
    restart_fits(step.initial_estimate);
    refit_wait_ = refit_wait_periods_;
    refitted_[0] = refitted_[1] = false;
  }
  info.status_p1 = momentum_.status_p1();
  info.status_p2 = momentum_.status_p2();
  const Row1Params p1 = projected_row1(momentum_.p1());
  const Row2Params p2 = projected_row2(momentum_.p2());
  if (info.status_p1 == EstimateStatus::ok) info.raw_p1 = p1.head<4>();
  if (info.status_p2 == EstimateStatus::ok) info.raw_p2 = momentum_.p2().head<3>();
  // A flagged joint's row no longer describes the arm alone: keep its last
  // fit. So is a fit that describes no physical arm (an unmodelled effect
  // absorbed, as gravity's hold torque during rests): the residual and the
  // law never see it, and the chain keeps the last physical one.
  const bool take_p1 = info.status_p1 == EstimateStatus::ok && physical_row1(p1);
  const bool take_p2 = info.status_p2 == EstimateStatus::ok && physical_row2(p2);
  if (take_p1 && !info.fault[0]) fitted_p1_ = p1;
  if (take_p2 && !info.fault[1]) fitted_p2_ = p2;
  refitted_[0] = refitted_[0] || take_p1;
  refitted_[1] = refitted_[1] || take_p2;
  if (refitted_[1] && !refitted_[0] && !info.fault[0]) {
    const Row1Params follower =
        joint1_from_point_mass(step.initial_estimate, fitted_p1_, fitted_p2_, residual_.link1_length());
    if (physical_row1(follower)) fitted_p1_ = follower;
  }
  if (refitted_[0] && refitted_[1]) refit_wait_ = 0;
  if (refit_wait_ > 0) --refit_wait_;
}

void MomentumChain::detect(const ChainStep& step, const Vec4&, const Vec3&, StepInfo& info) noexcept {
  residual_.update(step.measurement, step.elbow, fitted_p1_, fitted_p2_, torque_filter_.estimate().theta,
                   refit_wait_ == 0, step.config.residual);
  // Only fits of this arm, not P2 standing in for P1 after a restart.
  if (refit_wait_ == 0 && refitted_[0] && refitted_[1]) {
    // A fit that has absorbed its joint's fault holds c / h: scaled back by
    // h it is the arm's model again, for the residual and the law.
    const int flagged = residual_.compare_fits(fitted_p1_.segment<2>(1), fitted_p2_.head<2>(),
                                                   step.config.residual);
    // (A gain of zero would scale it to no arm at all: then it stays.)
    if (flagged == 0 && residual_.h_hat()(0) > 0.0) fitted_p1_ *= residual_.h_hat()(0);
    if (flagged == 1 && residual_.h_hat()(1) > 0.0) fitted_p2_ *= residual_.h_hat()(1);
  }
  record_verdict(info);
}

void MomentumChain::record_verdict(StepInfo& info) const noexcept {
  info.statistic = residual_.statistic();
  info.h_hat = residual_.h_hat();
  // The controller's reset made the output this chain's.
  if (auto* output = std::get_if<MomentumOutput>(&info.output)) {
    *output = MomentumOutput{residual_.residual(), residual_.spread(), residual_.tested_gain()};
  }
  for (int i = 0; i < 2; ++i) {
    info.fault[static_cast<std::size_t>(i)] = residual_.fault(i);
    info.fault_kind[static_cast<std::size_t>(i)] = residual_.kind(i);
  }
}

ANMPC_NAMESPACE_END
