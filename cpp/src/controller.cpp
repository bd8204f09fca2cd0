#include "anmpc/controller.hpp"

#include <cmath>
#include <limits>
#include <type_traits>

#include "anmpc/control_law.hpp"
#include "anmpc/reference.hpp"

ANMPC_NAMESPACE_BEGIN

namespace {

// rad: a desired path that moves less than this over the horizon is still.
constexpr Real hold_tolerance = 1e-12;

// The config's own rules first, then its rule with the model (once the
// model is valid: an invalid one is refused by its own rules).
Issue check(const ControllerConfig& config, const ArmModel& model, bool model_valid) noexcept {
  const Issue own = check(config);
  return own || !model_valid ? own : check(config, model);
}

// What the controller is built from: the arguments when valid. Else host
// builds throw (refused), and builds without exceptions build from the
// defaults and start latched in SAFE_STOP (reason invalid_config).
ControllerConfig usable(const ControllerConfig& config, const ArmModel& model) {
  return refused(check(config, model, !check(model))) ? ControllerConfig{} : config;
}

// The estimate's fields as the controller's argument names them.
constexpr ParamNames initial_estimate_names = {"initial_estimate.c1", "initial_estimate.c2",
                                               "initial_estimate.c3", "initial_estimate.mu1",
                                               "initial_estimate.mu2"};

ArmParams usable(const ArmParams& estimate) {
  return refused(check(estimate, initial_estimate_names)) ? ArmParams::nominal() : estimate;
}

ArmModel usable(const ArmModel& model) { return refused(check(model)) ? ArmModel{} : model; }

}  // namespace

Controller::Controller(const ControllerConfig& config, const ArmParams& initial_estimate,
                       const ArmModel& model)
    : config_(usable(config, model)),
      model_(usable(model)),
      initial_estimate_(usable(initial_estimate)),
      chain_(make_chain(config_, model_, initial_estimate_)),
      supervisor_(config_, estimates_needed()),
      actuator_(model_.torque_delay, model_.actuator_lag, config_.dt) {
  built_invalid_ = static_cast<bool>(check(config, model, !check(model))) ||
                   static_cast<bool>(check(initial_estimate)) || static_cast<bool>(check(model));
  reset();
}

Controller::Chain Controller::make_chain(const ControllerConfig& config, const ArmModel& model,
                                         const ArmParams& initial_estimate) {
  if (config.chain == ChainKind::momentum) {
    return Chain(std::in_place_type<MomentumChain>, config, model, initial_estimate);
  }
  return Chain(std::in_place_type<PaperChain>, config.paper, config.dt, config.differentiation, initial_estimate);
}

int Controller::estimates_needed() const noexcept {
  return with_chain([](const auto& chain) { return chain.estimates_needed(); });
}

void Controller::reset() noexcept {
  with_chain([this](auto& chain) { chain.reset(initial_estimate_); });
  supervisor_.reset();
  actuator_.reset();
  measurement_ = Measurement{};
  info_ = StepInfo{};
  // The chain's own output, which its steps write in place.
  with_chain([this](const auto& chain) { info_.output.emplace<typename std::decay_t<decltype(chain)>::Output>(); });
  info_.estimate = initial_estimate_;
  estimates_produced_ = 0;
  torque_lag1_.setZero();
  torque_lag2_.setZero();
  last_time_ = 0.0;
  has_stepped_ = false;
  if (built_invalid_) supervisor_.stop(StopReason::invalid_config);  // latched for good
  info_.mode = supervisor_.mode();
  info_.reason = supervisor_.reason();
}

Issue Controller::configure(const ControllerConfig& config) {
  const Issue issue = check(config, model_, true);
  if (!issue) {
    config_ = config;
    chain_ = make_chain(config_, model_, initial_estimate_);
    actuator_ = DeliveredTorque(model_.torque_delay, model_.actuator_lag, config_.dt);
    supervisor_ = Supervisor(config_, estimates_needed());
    built_invalid_ = false;
    reset();
  }
  deactivate();
  return issue;
}

Issue Controller::activate(const ArmParams& initial_estimate) noexcept {
  const Issue issue = check(initial_estimate, initial_estimate_names);
  if (issue) return issue;
  initial_estimate_ = initial_estimate;
  reset();
  return issue;
}

Vec2 Controller::deactivate() noexcept {
  supervisor_.deactivate();
  end_powered_stop();  // the host has taken the arm: nothing drives it from here
  info_.mode = supervisor_.mode();
  info_.reason = supervisor_.reason();
  return Vec2::Zero();
}

Vec4 Controller::filtered_p1() const noexcept {
  return with_chain([](const auto& chain) { return chain.law_p1(); });
}

Vec3 Controller::filtered_p2() const noexcept {
  return with_chain([](const auto& chain) { return chain.law_p2(); });
}

bool Controller::accept_input(Real t, const Vec2& theta, const Vec2& desired,
                              const Vec2& desired_ahead) noexcept {
  const bool stopped = supervisor_.mode() == Mode::safe_stop;
  // A stop latched outside a step (deactivate, an invalid config, the last
  // step's torque) has no trusted measurement to brake by: torque off.
  if (stopped && !stop_begun()) end_powered_stop();
  StopReason bad_measurement = StopReason::none;
  if (stopped && !powered_stop()) {
    // Nothing below runs: no estimate is produced, so none is reported.
  } else if (!std::isfinite(t) || (has_stepped_ && !(t > last_time_))) {
    bad_measurement = StopReason::time_not_advancing;
  } else if (!theta.allFinite()) {
    bad_measurement = StopReason::non_finite_measurement;
  } else if (theta.cwiseAbs().maxCoeff() > max_measured_angle) {
    bad_measurement = StopReason::angle_out_of_range;
  } else if (stopped) {
    // A stop follows its own path: the desired one is not read.
  } else if (!desired.allFinite() || !desired_ahead.allFinite()) {
    supervisor_.stop(StopReason::non_finite_desired);
  } else if (!limits().inside(desired)) {  // a horizon ahead is clipped, and stops a horizon later
    supervisor_.stop(StopReason::desired_beyond_limits);
  } else if (!limits().inside(theta)) {
    supervisor_.stop(StopReason::angle_beyond_limits);
  }
  if (bad_measurement != StopReason::none) {
    supervisor_.stop(bad_measurement);
    end_powered_stop();  // a stop cannot steer by a measurement it cannot trust
  }
  if (supervisor_.mode() != Mode::safe_stop) return true;
  info_.status_p1 = info_.status_p2 = EstimateStatus::stopped;
  // A stop latched just now by the desired path's checks begins this step.
  if (!stop_begun() || powered_stop()) return true;
  info_.reference.setConstant(std::numeric_limits<Real>::quiet_NaN());
  return false;
}

Vec2 Controller::advance(Real t, const Vec2& desired, const Vec2& desired_ahead) noexcept {
  if (!has_stepped_) governor_.start(limits(), measurement_.theta);
  has_stepped_ = true;
  last_time_ = t;
  const ElbowAngle elbow(measurement_.theta(1));
  // Every period the arm received a command, stops included: the actuator's
  // delay line keeps time with the arm.
  const Vec2 delivered = actuator_.over_period(torque_lag1_);
  if (supervisor_.mode() == Mode::safe_stop) return finish(stop_torque(t, elbow));
  with_chain([&](auto& chain) { estimate_and_detect(chain, elbow, delivered); });
  governor_.follow(limits(), config_.dt, config_.horizon_time(), desired, desired_ahead);
  return steer(t, elbow);
}

template <class C>
void Controller::estimate_and_detect(C& chain, const ElbowAngle& elbow, const Vec2& delivered) noexcept {
  const ChainStep step{config_, initial_estimate_, measurement_, elbow, torque_lag1_, torque_lag2_, delivered};
  chain.estimate(step, info_);
  if (info_.status_p1 == EstimateStatus::ok && info_.status_p2 == EstimateStatus::ok) ++estimates_produced_;
  const Vec4 p1 = chain.law_p1();
  const Vec3 p2 = chain.law_p2();
  adopt_estimate(p1, p2, chain.fitted_terms());
  chain.detect(step, p1, p2, info_);
}

void Controller::adopt_estimate(const Vec4& p1, const Vec3& p2, const JointTerms& terms) noexcept {
  // The law takes c1, mu1 from P1 and c2, c3, mu2 from the better-conditioned
  // P2, but only as a set that is physical: joints' filters settle at different
  // steps after a change, and a mixed set can have an indefinite mass matrix.
  const ArmParams candidate{p1(0), p2(0), p2(1), p1(3), p2(2)};
  if (candidate.is_physical()) info_.estimate = candidate;
  if (terms.is_physical()) info_.terms = terms;
}

Vec2 Controller::steer(Real t, const ElbowAngle& elbow) noexcept {
  const Vec2 error = governor_.now() - measurement_.theta;
  const bool flagged = info_.fault[0] || info_.fault[1];
  supervisor_.update(t, error, measurement_.velocity, fault_stop(), flagged, estimates_produced_);
  if (supervisor_.mode() == Mode::excitation && !excitation_keeps_to_limits()) {
    supervisor_.stop(StopReason::excitation_beyond_limits);
  }
  switch (supervisor_.mode()) {
    case Mode::safe_stop:
      return finish(stop_torque(t, elbow));
    case Mode::excitation:
      info_.reference.setConstant(std::numeric_limits<Real>::quiet_NaN());
      return finish(supervisor_.excitation_torque(t));
    case Mode::anmpc:
      break;
  }
  info_.reference = governor_.now();
  // The law leaves the rotor inertia out (it feeds gravity forward): under
  // an actuator lag the fit reads part of the lag as rotor inertia, and fed
  // forward it destabilized the loop (11 of 200 runs lost the path under a
  // 3 ms lag, against none; docs/design.md §12).
  return finish(law_torque(governor_.now(), governor_.ahead(), elbow, -1, true));
}

Vec2 Controller::step(Real t, const Vec2& theta, const Vec2& desired,
                      const Vec2& desired_ahead) noexcept {
  // Backward differences of theta would be paired with exact-mode torque lags.
  if (config_.differentiation != Differentiation::backward) stop_on_wrong_step();
  if (!accept_input(t, theta, desired, desired_ahead)) return finish(Vec2::Zero());
  with_chain([&](auto& chain) { measurement_ = chain.measure(theta); });
  return advance(t, desired, desired_ahead);
}

Vec2 Controller::step_exact(Real t, const Measurement& m, const Vec2& desired,
                            const Vec2& desired_ahead) noexcept {
  if (config_.differentiation != Differentiation::exact) stop_on_wrong_step();
  if (!accept_input(t, m.theta, desired, desired_ahead)) return finish(Vec2::Zero());
  if (!m.velocity.allFinite() || !m.acceleration.allFinite()) {
    supervisor_.stop(StopReason::non_finite_measurement);
    return finish(Vec2::Zero());
  }
  measurement_ = m;
  return advance(t, desired, desired_ahead);
}

void Controller::stop_on_wrong_step() noexcept {
  supervisor_.stop(StopReason::wrong_step);
  end_powered_stop();  // the measurement is not what the config says it is
}

bool Controller::fault_stop() const noexcept { return joint_off(0) || joint_off(1); }

bool Controller::excitation_keeps_to_limits() const noexcept {
  // Where each joint would come to rest if braked now at stop_deceleration.
  const Vec2& v = measurement_.velocity;
  const Vec2 rest = measurement_.theta + v.cwiseProduct(v.cwiseAbs()) / (2.0 * config_.stop_deceleration);
  return limits().inside(rest) && (v.cwiseAbs().array() <= limits().velocity_max.array()).all();
}

#if ANMPC_LAW_PREDICTION
Vec2 Controller::law_torque_predicted(const Vec2& desired, const Vec2& desired_ahead, int free_joint,
                                      bool shaped) const noexcept {
  // The torque computed now acts `periods` later: steer from the state the arm
  // will be in then, toward the path as far on (extrapolated along the step
  // from desired to desired_ahead, one horizon long).
  const int periods = static_cast<int>(actuator_periods(model_, config_.dt));  // bounded: check(config, model)
  const Measurement then = predicted_measurement(periods);
  const Vec2 on = (static_cast<Real>(periods) * config_.dt / config_.horizon_time()) * (desired_ahead - desired);
  return law_torque_from(then, ElbowAngle(then.theta(1)), desired + on, desired_ahead + on, free_joint, shaped);
}

Measurement Controller::predicted_measurement(int periods) const noexcept {
  // The torques already sent, as the actuator will deliver them, and beyond
  // them the last command held; the law's model integrates the motion.
  DeliveredTorque future = actuator_;
  Measurement m = measurement_;
  const Real dt = config_.dt;
  for (int j = 0; j < periods; ++j) {
    const ElbowAngle elbow(m.theta(1));
    Vec2 torque = future.over_period(torque_lag1_);
    if (info_.terms.add_torque()) torque -= terms_torque(m, elbow, m.velocity);
    const Vec2 acceleration = forward_dynamics(info_.estimate, elbow, m.velocity, torque);
    m.theta += dt * m.velocity + (0.5 * dt * dt) * acceleration;
    m.velocity += dt * acceleration;
  }
  return m;
}
#endif

Vec2 Controller::law_torque_from(const Measurement& m, const ElbowAngle& elbow, const Vec2& desired,
                                 const Vec2& desired_ahead, int free_joint, bool shaped) const noexcept {
  // Holding still, the law may look further ahead: a softer hold does not
  // hunt between encoder counts (docs/design.md, "Holding still").
  const bool holding = config_.hold_horizon > 0.0 &&
                       (desired_ahead - desired).cwiseAbs().maxCoeff() <= hold_tolerance;
  const Real horizon_time = holding ? config_.hold_horizon : config_.horizon_time();
  Vec2 reference = desired_ahead;
  if (shaped) {
    const Vec2 error = desired - m.theta;
    for (int i = 0; i < 2; ++i) {
      const Real time_coeff = time_coefficient(config_.sigmoid, error(i), config_.t_min(i),
                                                 config_.t_max(i), config_.beta(i));
      reference(i) = reference_point(desired_ahead(i), error(i), time_coeff, horizon_time);
    }
  }
  // A tilted base's gravity and Coulomb friction, where the chain has fitted
  // them. The friction is fed forward at the path's velocity, not the
  // measured one: at the measured velocity an overestimated friction is a
  // negative damping of slope fc / width about rest, which the soft hold
  // cannot outweigh (docs/design.md §12).
  const bool terms = info_.terms.add_torque();
  const auto path_terms = [&] { return terms_torque(m, elbow, (desired_ahead - desired) / config_.horizon_time()); };
  if (free_joint >= 0) {
    const Vec2 extra = terms ? path_terms() : Vec2::Zero();
    return predictive_torque_one_free(info_.estimate, m, elbow, reference, horizon_time, free_joint, extra);
  }
  const Vec2 torque = predictive_torque(info_.estimate, m, elbow, reference, horizon_time);
  return terms ? Vec2(torque + path_terms()) : torque;
}

Vec2 Controller::terms_torque(const Measurement& m, const ElbowAngle& elbow, const Vec2& velocity) const noexcept {
  return info_.terms.torque(m.theta(0), elbow, velocity, config_.momentum.coulomb_width);
}

bool Controller::compensated(int i) const noexcept {
  return info_.fault_kind[static_cast<std::size_t>(i)] == FaultKind::partial &&
         config_.on_partial == OnPartial::compensate && info_.h_hat(i) > 0.0;
}

bool Controller::joint_off(int i) const noexcept {
  return info_.fault_kind[static_cast<std::size_t>(i)] != FaultKind::none && !compensated(i);
}

Vec2 Controller::finish(Vec2 torque) noexcept {
  const Vec2 h = info_.h_hat;
  for (int i = 0; i < 2; ++i) {
    if (compensated(i)) torque(i) /= h(i);  // the joint delivers h times the command
  }
  torque = torque.cwiseMax(-config_.tau_max).cwiseMin(config_.tau_max);
  if (!torque.allFinite()) {
    supervisor_.stop(StopReason::non_finite_torque);
    end_powered_stop();
    torque.setZero();
  }
  torque_lag2_ = torque_lag1_;
  torque_lag1_ = torque;
  info_.mode = supervisor_.mode();
  info_.reason = supervisor_.reason();
  return torque;
}

ANMPC_NAMESPACE_END
