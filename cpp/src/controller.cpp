#include "anmpc/controller.hpp"

#include <cmath>

#include "anmpc/control_law.hpp"
#include "anmpc/reference.hpp"

ANMPC_NAMESPACE_BEGIN

namespace {

// m, l1 of Table II: it fixes the point-mass payload directions of the
// residual test and of joint 1's model while P1 re-fits.
constexpr Real link1_length = 0.243;

// rad: a desired path that moves less than this over the horizon is still.
constexpr Real hold_tolerance = 1e-12;

// What the controller is built from: the arguments when valid. Else host
// builds throw (refused), and builds without exceptions build from the
// defaults and start latched in SAFE_STOP (reason invalid_config).
ControllerConfig usable(const ControllerConfig& config) {
  return refused(check(config)) ? ControllerConfig{} : config;
}

// The estimate's fields as the controller's argument names them.
constexpr ParamNames initial_estimate_names = {"initial_estimate.c1", "initial_estimate.c2",
                                               "initial_estimate.c3", "initial_estimate.mu1",
                                               "initial_estimate.mu2"};

ArmParams usable(const ArmParams& estimate) {
  return refused(check(estimate, initial_estimate_names)) ? ArmParams::nominal() : estimate;
}

}  // namespace

Controller::Controller(const ControllerConfig& config, const ArmParams& initial_estimate)
    : config_(usable(config)),
      initial_estimate_(usable(initial_estimate)),
      stages_(make_stages(config_, initial_estimate_)),
      supervisor_(config_) {
  built_invalid_ = static_cast<bool>(check(config)) || static_cast<bool>(check(initial_estimate));
  reset();
}

Controller::Stages Controller::make_stages(const ControllerConfig& config, const ArmParams& initial_estimate) {
  if (config.estimator == Estimator::momentum) {
    return Stages(std::in_place_type<MomentumStages>, config, initial_estimate, link1_length);
  }
  return Stages(std::in_place_type<PaperStages>, config, initial_estimate);
}

void Controller::reset() noexcept {
  const ArmParams& p = initial_estimate_;
  // Not std::visit: it may throw (abort, without exceptions) on a valueless variant.
  if (config_.estimator == Estimator::momentum) {
    momentum().reset(p);
  } else {
    paper().reset(p);
  }
  supervisor_.reset();
  measurement_ = Measurement{};
  info_ = StepInfo{};
  info_.estimate = p;
  estimates_produced_ = 0;
  torque_lag1_.setZero();
  torque_lag2_.setZero();
  last_time_ = 0.0;
  has_stepped_ = false;
  if (built_invalid_) supervisor_.stop(StopReason::invalid_config);  // latched for good
  info_.mode = supervisor_.mode();
  info_.reason = supervisor_.reason();
}

Vec4 Controller::filtered_p1() const noexcept {
  if (config_.estimator == Estimator::momentum) return momentum().fitted_p1;
  const auto& f = paper().filters1;
  return Vec4(f[0].value(), f[1].value(), f[2].value(), f[3].value());
}

Vec3 Controller::filtered_p2() const noexcept {
  if (config_.estimator == Estimator::momentum) return momentum().fitted_p2;
  const auto& f = paper().filters2;
  return Vec3(f[0].value(), f[1].value(), f[2].value());
}

bool Controller::accept_input(Real t, const Vec2& theta, const Vec2& desired,
                              const Vec2& desired_ahead) noexcept {
  if (supervisor_.mode() == Mode::safe_stop) {
    // Nothing below runs: no estimate is produced, so none is reported.
  } else if (!std::isfinite(t) || (has_stepped_ && !(t > last_time_))) {
    supervisor_.stop(StopReason::time_not_advancing);
  } else if (!theta.allFinite()) {
    supervisor_.stop(StopReason::non_finite_measurement);
  } else if (theta.cwiseAbs().maxCoeff() > max_measured_angle) {
    supervisor_.stop(StopReason::angle_out_of_range);
  } else if (!desired.allFinite() || !desired_ahead.allFinite()) {
    supervisor_.stop(StopReason::non_finite_desired);
  }
  if (supervisor_.mode() != Mode::safe_stop) return true;
  info_.status_p1 = info_.status_p2 = EstimateStatus::stopped;
  return false;
}

Vec2 Controller::step(Real t, const Vec2& theta, const Vec2& desired,
                      const Vec2& desired_ahead) noexcept {
  // Backward differences of theta would be paired with exact-mode torque lags.
  if (config_.differentiation != Differentiation::backward) supervisor_.stop(StopReason::wrong_step);
  if (!accept_input(t, theta, desired, desired_ahead)) return finish(Vec2::Zero());
  measurement_ = config_.estimator == Estimator::momentum ? momentum().velocity_filter.update(theta)
                                                          : paper().differentiator.update(theta);
  return run(t, desired, desired_ahead);
}

Vec2 Controller::step_exact(Real t, const Measurement& m, const Vec2& desired,
                            const Vec2& desired_ahead) noexcept {
  if (config_.differentiation != Differentiation::exact) supervisor_.stop(StopReason::wrong_step);
  if (!accept_input(t, m.theta, desired, desired_ahead)) return finish(Vec2::Zero());
  if (!m.velocity.allFinite() || !m.acceleration.allFinite()) {
    supervisor_.stop(StopReason::non_finite_measurement);
    return finish(Vec2::Zero());
  }
  measurement_ = m;
  return run(t, desired, desired_ahead);
}

Vec2 Controller::run(Real t, const Vec2& desired, const Vec2& desired_ahead) noexcept {
  has_stepped_ = true;
  last_time_ = t;
  const ElbowAngle elbow(measurement_.theta(1));
  estimate_parameters(elbow);
  const Vec4 p1 = filtered_p1();
  const Vec3 p2 = filtered_p2();
  // The law takes c1, mu1 from P1 and c2, c3, mu2 from the better-conditioned
  // P2, but only as a set that is physical: joints' filters settle at different
  // steps after a change, and a mixed set can have an indefinite mass matrix.
  const ArmParams candidate{p1(0), p2(0), p2(1), p1(3), p2(2)};
  if (candidate.is_physical()) info_.estimate = candidate;
  detect(elbow, p1, p2);

  // A joint whose torque is off swings freely: its error says nothing of tracking.
  Vec2 error = desired - measurement_.theta;
  Vec2 velocity = measurement_.velocity;
  bool flagged = false;
  for (int i = 0; i < 2; ++i) {
    flagged = flagged || info_.fault[static_cast<std::size_t>(i)];
    if (torque_off(i)) error(i) = velocity(i) = 0.0;
  }
  supervisor_.update(t, error, velocity, fault_stop(), flagged, estimates_produced_);
  return finish(control_torque(t, desired, desired_ahead, elbow));
}

void Controller::estimate_parameters(const ElbowAngle& elbow) noexcept {
  if (config_.estimator == Estimator::momentum) {
    estimate_momentum(elbow);
  } else {
    estimate_paper(elbow);
  }
  if (info_.status_p1 == EstimateStatus::ok && info_.status_p2 == EstimateStatus::ok) ++estimates_produced_;
}

void Controller::estimate_momentum(const ElbowAngle& elbow) noexcept {
  MomentumStages& m = momentum();
  // The rows pair the motion with the torque the joints were believed to
  // receive: after a compensated partial fault, h_hat times the command.
  const Vec2& torque = m.torque_filter.update(torque_lag1_).theta;
  // Changes are judged against the models in use, once joint 2 (and through
  // it joint 1) has a model fitted after the last change.
  if (m.momentum.update(measurement_, elbow, info_.h_hat.cwiseProduct(torque), m.fitted_p1, m.fitted_p2,
                        m.refitted[1])) {
    // The arm changed (a payload taken or dropped). Until the fits hold new
    // rows, the law uses the initial estimate: overestimated inertia makes the
    // law's loop gain too high, so a stale heavier model must not linger.
    m.restart_fits(initial_estimate_);
    m.refit_wait = std::llround(config_.residual.refit_wait / config_.dt);
    m.refitted[0] = m.refitted[1] = false;
  }
  info_.status_p1 = m.momentum.status_p1();
  info_.status_p2 = m.momentum.status_p2();
  if (info_.status_p1 == EstimateStatus::ok) info_.raw_p1 = m.momentum.p1();
  if (info_.status_p2 == EstimateStatus::ok) info_.raw_p2 = m.momentum.p2();
  // A flagged joint's row no longer describes the arm alone: keep its last fit.
  if (info_.status_p1 == EstimateStatus::ok && !info_.fault[0]) m.fitted_p1 = info_.raw_p1;
  if (info_.status_p2 == EstimateStatus::ok && !info_.fault[1]) m.fitted_p2 = info_.raw_p2;
  m.refitted[0] = m.refitted[0] || info_.status_p1 == EstimateStatus::ok;
  m.refitted[1] = m.refitted[1] || info_.status_p2 == EstimateStatus::ok;
  if (m.refitted[1] && !m.refitted[0] && !info_.fault[0]) m.fitted_p1 = joint1_from_point_mass(m.fitted_p2);
  if (m.refitted[0] && m.refitted[1]) m.refit_wait = 0;
  if (m.refit_wait > 0) --m.refit_wait;
}

void Controller::detect(const ElbowAngle& elbow, const Vec4& filtered1, const Vec3& filtered2) noexcept {
  if (config_.detector == Detector::residual) {
    detect_residual(elbow);
  } else {
    paper().detector.update(filtered1, filtered2);
  }
  record_verdict();
}

void Controller::detect_residual(const ElbowAngle& elbow) noexcept {
  MomentumStages& m = momentum();
  m.residual.update(measurement_, elbow, m.fitted_p1, m.fitted_p2, m.torque_filter.estimate().theta,
                    m.refit_wait == 0);
  // Only fits of this arm, not P2 standing in for P1 after a restart.
  if (m.refit_wait == 0 && m.refitted[0] && m.refitted[1]) {
    // A fit that has absorbed its joint's fault holds c / h: scaled back by
    // h it is the arm's model again, for the residual and the law.
    const int flagged = m.residual.compare_fits(m.fitted_p1.segment<2>(1), m.fitted_p2.head<2>());
    if (flagged == 0) m.fitted_p1 *= m.residual.h_hat()(0);
    if (flagged == 1) m.fitted_p2 *= m.residual.h_hat()(1);
  }
}

Vec4 Controller::joint1_from_point_mass(const Vec3& p2) const noexcept {
  // P1 pins its parameters down more slowly than P2. Until it has, joint 1's
  // model follows P2 as if the change were a point mass m at s on link 2: it
  // adds m s^2 to c2, m l1 s to c3 and m (l1^2 + s^2) = dc2 + dc3^2 / dc2 to c1.
  // A change that no point mass on the link explains keeps c1 as it was:
  // an underestimated inertia only softens the law, an overestimated one can
  // destabilize it.
  const ArmParams& p = initial_estimate_;
  const Real dc2 = p2(0) - p.c2;
  const Real dc3 = p2(1) - p.c3;
  const Real position = dc2 > 0.0 && dc3 > 0.0 ? link1_length * dc2 / dc3 : 0.0;
  const bool on_link = position >= 0.05 && position <= 0.35;
  const Real dc1 = on_link ? dc2 + dc3 * dc3 / dc2 : 0.0;
  return Vec4(p.c1 + dc1, p2(0), p2(1), p.mu1);
}

bool Controller::fault_stop() const noexcept {
  // A joint must stop when its fault is total, or partial without compensation.
  bool must_stop[2];
  for (int i = 0; i < 2; ++i) {
    const FaultKind kind = info_.fault_kind[static_cast<std::size_t>(i)];
    must_stop[i] = kind == FaultKind::total ||
                   (kind == FaultKind::partial && config_.on_partial == OnPartial::stop);
  }
  return config_.on_fault == OnFault::stop_all ? must_stop[0] || must_stop[1]
                                               : must_stop[0] && must_stop[1];
}

void Controller::estimate_paper(const ElbowAngle& elbow) noexcept {
  PaperStages& stages = paper();
  const Measurement& m = measurement_;
  // Row j pairs with the torque that drove the samples behind its differences
  // (docs/design.md §5): tau(j-1) for exact derivatives, else the chosen pairing.
  const bool lag1 = config_.differentiation == Differentiation::exact ||
                    config_.pairing == Pairing::lag1;
  const Vec2 u = lag1 ? torque_lag1_ : Vec2(0.5 * (torque_lag1_ + torque_lag2_));
  stages.estimator1.push(regressor_joint1(elbow, m.velocity, m.acceleration), u(0));
  stages.estimator2.push(regressor_joint2(elbow, m.velocity, m.acceleration), u(1));
  info_.status_p1 = stages.estimator1.solve(info_.raw_p1);
  info_.status_p2 = stages.estimator2.solve(info_.raw_p2);
  Real* const scratch = stages.filter_scratch.data();
  if (info_.status_p1 == EstimateStatus::ok) {
    for (int i = 0; i < 4; ++i) stages.filters1[static_cast<std::size_t>(i)].push(info_.raw_p1(i), scratch);
  }
  if (info_.status_p2 == EstimateStatus::ok) {
    for (int i = 0; i < 3; ++i) stages.filters2[static_cast<std::size_t>(i)].push(info_.raw_p2(i), scratch);
  }
}

Vec2 Controller::control_torque(Real t, const Vec2& desired, const Vec2& desired_ahead,
                                const ElbowAngle& elbow) const noexcept {
  switch (supervisor_.mode()) {
    case Mode::safe_stop:
      return Vec2::Zero();
    case Mode::excitation:
      return supervisor_.excitation_torque(t);
    case Mode::anmpc:
      break;
  }
  // Holding still, the law may look further ahead: a softer hold does not
  // hunt between encoder counts (docs/design.md, "Holding still").
  const bool holding = config_.hold_horizon > 0.0 &&
                       (desired_ahead - desired).cwiseAbs().maxCoeff() <= hold_tolerance;
  const Real horizon_time = holding ? config_.hold_horizon : config_.horizon_time();
  const Vec2 error = desired - measurement_.theta;
  Vec2 reference;
  for (int i = 0; i < 2; ++i) {
    const Real time_coeff = time_coefficient(config_.sigmoid, error(i), config_.t_min(i),
                                               config_.t_max(i), config_.beta(i));
    reference(i) = reference_point(desired_ahead(i), error(i), time_coeff, horizon_time);
  }
  return predictive_torque(info_.estimate, measurement_, elbow, reference, horizon_time);
}

bool Controller::compensated(int i) const noexcept {
  return info_.fault_kind[static_cast<std::size_t>(i)] == FaultKind::partial &&
         config_.on_partial == OnPartial::compensate && info_.h_hat(i) > 0.0;
}

bool Controller::torque_off(int i) const noexcept {
  return info_.fault_kind[static_cast<std::size_t>(i)] != FaultKind::none && !compensated(i) &&
         config_.on_fault == OnFault::stop_faulted;
}

Vec2 Controller::finish(Vec2 torque) noexcept {
  const Vec2 h = info_.h_hat;
  for (int i = 0; i < 2; ++i) {
    if (compensated(i)) {
      torque(i) /= h(i);  // the joint delivers h times the command
    } else if (torque_off(i)) {
      torque(i) = 0.0;
    }
  }
  torque = torque.cwiseMax(-config_.tau_max).cwiseMin(config_.tau_max);
  if (!torque.allFinite()) {
    supervisor_.stop(StopReason::non_finite_torque);
    torque.setZero();
  }
  torque_lag2_ = torque_lag1_;
  torque_lag1_ = torque;
  info_.mode = supervisor_.mode();
  info_.reason = supervisor_.reason();
  return torque;
}

void Controller::record_verdict() noexcept {
  if (config_.detector == Detector::residual) {
    const ResidualDetector& d = momentum().residual;
    info_.v.setZero();
    info_.statistic = d.statistic();
    info_.h_hat = d.h_hat();
    info_.residual = d.residual();
    info_.residual_spread = d.spread();
    info_.tested_gain = d.tested_gain();
    for (int i = 0; i < 2; ++i) {
      info_.fault[static_cast<std::size_t>(i)] = d.fault(i);
      info_.fault_kind[static_cast<std::size_t>(i)] = d.kind(i);
    }
    return;
  }
  const FaultDetector& d = paper().detector;
  info_.v = d.v();
  info_.statistic = d.v().cwiseQuotient(config_.v_threshold);
  info_.residual.setZero();
  for (int i = 0; i < 2; ++i) {
    const bool fault = d.fault(i);
    info_.fault[static_cast<std::size_t>(i)] = fault;
    info_.fault_kind[static_cast<std::size_t>(i)] = fault ? FaultKind::total : FaultKind::none;
    info_.h_hat(i) = fault ? 0.0 : 1.0;
  }
}

ANMPC_NAMESPACE_END
