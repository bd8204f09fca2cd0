#include "anmpc/controller.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "anmpc/control_law.hpp"
#include "anmpc/reference.hpp"

namespace anmpc {

namespace {

const ControllerConfig& validated(const ControllerConfig& config) {
  const std::string error = validation_error(config);
  if (!error.empty()) throw std::invalid_argument(error);
  return config;
}

const ArmParams& validated(const ArmParams& estimate) {
  const std::string error = validation_error(estimate);
  if (!error.empty()) throw std::invalid_argument("initial_estimate." + error);
  return estimate;
}

}  // namespace

Controller::Controller(const ControllerConfig& config, const ArmParams& initial_estimate)
    : config_(validated(config)),
      initial_estimate_(validated(initial_estimate)),
      differentiator_(config.dt),
      estimator1_(config.tau_min, config.cond_max),
      estimator2_(config.tau_min, config.cond_max),
      // Phases 0..6: with mode_stride = 7 the seven filters take turns.
      filters1_{ModeFilter(config.mode_filter, initial_estimate.c1, 0),
                ModeFilter(config.mode_filter, initial_estimate.c2, 1),
                ModeFilter(config.mode_filter, initial_estimate.c3, 2),
                ModeFilter(config.mode_filter, initial_estimate.mu1, 3)},
      filters2_{ModeFilter(config.mode_filter, initial_estimate.c2, 4),
                ModeFilter(config.mode_filter, initial_estimate.c3, 5),
                ModeFilter(config.mode_filter, initial_estimate.mu2, 6)},
      detector_(config.v_threshold, config.confirm_steps),
      supervisor_(config),
      law_estimate_(initial_estimate) {}

void Controller::reset() noexcept {
  const ArmParams& p = initial_estimate_;
  differentiator_.reset();
  estimator1_.reset();
  estimator2_.reset();
  const double priors1[] = {p.c1, p.c2, p.c3, p.mu1};
  const double priors2[] = {p.c2, p.c3, p.mu2};
  for (int i = 0; i < 4; ++i) filters1_[i].reset(priors1[i]);
  for (int i = 0; i < 3; ++i) filters2_[i].reset(priors2[i]);
  detector_.reset();
  supervisor_.reset();
  measurement_ = Measurement{};
  law_estimate_ = p;
  raw_p1_.setZero();
  raw_p2_.setZero();
  status_p1_ = status_p2_ = EstimateStatus::filling;
  estimates_produced_ = 0;
  torque_lag1_.setZero();
  torque_lag2_.setZero();
  last_time_ = 0.0;
  has_stepped_ = false;
}

Vec4 Controller::filtered_p1() const noexcept {
  return Vec4(filters1_[0].value(), filters1_[1].value(), filters1_[2].value(),
              filters1_[3].value());
}

Vec3 Controller::filtered_p2() const noexcept {
  return Vec3(filters2_[0].value(), filters2_[1].value(), filters2_[2].value());
}

bool Controller::accept_input(double t, const Vec2& theta, const Vec2& desired,
                              const Vec2& desired_ahead) noexcept {
  if (supervisor_.mode() == Mode::safe_stop) return false;
  if (!std::isfinite(t) || (has_stepped_ && !(t > last_time_))) {
    supervisor_.stop(StopReason::time_not_advancing);
  } else if (!theta.allFinite()) {
    supervisor_.stop(StopReason::non_finite_measurement);
  } else if (theta.cwiseAbs().maxCoeff() > max_measured_angle) {
    supervisor_.stop(StopReason::angle_out_of_range);
  } else if (!desired.allFinite() || !desired_ahead.allFinite()) {
    supervisor_.stop(StopReason::non_finite_desired);
  }
  return supervisor_.mode() != Mode::safe_stop;
}

Vec2 Controller::step(double t, const Vec2& theta, const Vec2& desired,
                      const Vec2& desired_ahead) noexcept {
  if (!accept_input(t, theta, desired, desired_ahead)) return finish(Vec2::Zero());
  measurement_ = differentiator_.update(theta);
  return run(t, desired, desired_ahead);
}

Vec2 Controller::step_exact(double t, const Measurement& m, const Vec2& desired,
                            const Vec2& desired_ahead) noexcept {
  if (!accept_input(t, m.theta, desired, desired_ahead)) return finish(Vec2::Zero());
  if (!m.velocity.allFinite() || !m.acceleration.allFinite()) {
    supervisor_.stop(StopReason::non_finite_measurement);
    return finish(Vec2::Zero());
  }
  measurement_ = m;
  return run(t, desired, desired_ahead);
}

Vec2 Controller::run(double t, const Vec2& desired, const Vec2& desired_ahead) noexcept {
  has_stepped_ = true;
  last_time_ = t;
  const ElbowAngle elbow(measurement_.theta(1));
  estimate_parameters(elbow);
  const Vec4 p1 = filtered_p1();
  const Vec3 p2 = filtered_p2();
  detector_.update(p1, p2);
  // The law takes c1, mu1 from P1 and c2, c3, mu2 from the better-conditioned
  // P2, but only as a set that is physical: joints' filters settle at different
  // steps after a change, and a mixed set can have an indefinite mass matrix.
  const ArmParams candidate{p1(0), p2(0), p2(1), p1(3), p2(2)};
  if (candidate.is_physical()) law_estimate_ = candidate;

  const bool fault_stop =
      config_.on_fault == OnFault::stop_all ? detector_.any_fault()
                                            : detector_.fault(0) && detector_.fault(1);
  const Vec2 error = desired - measurement_.theta;
  supervisor_.update(t, error, measurement_.velocity, fault_stop, estimates_produced_);
  return finish(control_torque(t, desired, desired_ahead, elbow));
}

void Controller::estimate_parameters(const ElbowAngle& elbow) noexcept {
  const Measurement& m = measurement_;
  // Row j pairs with the torque that drove the samples behind its differences
  // (SPEC.md §5): tau(j-1) for exact derivatives, else the chosen pairing.
  const bool lag1 = config_.differentiation == Differentiation::exact ||
                    config_.pairing == Pairing::lag1;
  const Vec2 u = lag1 ? torque_lag1_ : Vec2(0.5 * (torque_lag1_ + torque_lag2_));
  estimator1_.push(regressor_joint1(elbow, m.velocity, m.acceleration), u(0));
  estimator2_.push(regressor_joint2(elbow, m.velocity, m.acceleration), u(1));
  status_p1_ = estimator1_.solve(raw_p1_);
  status_p2_ = estimator2_.solve(raw_p2_);
  if (status_p1_ == EstimateStatus::ok) {
    for (int i = 0; i < 4; ++i) filters1_[i].push(raw_p1_(i));
  }
  if (status_p2_ == EstimateStatus::ok) {
    for (int i = 0; i < 3; ++i) filters2_[i].push(raw_p2_(i));
  }
  if (status_p1_ == EstimateStatus::ok && status_p2_ == EstimateStatus::ok) ++estimates_produced_;
}

Vec2 Controller::control_torque(double t, const Vec2& desired, const Vec2& desired_ahead,
                                const ElbowAngle& elbow) const noexcept {
  switch (supervisor_.mode()) {
    case Mode::safe_stop:
      return Vec2::Zero();
    case Mode::excitation:
      return supervisor_.excitation_torque(t);
    case Mode::anmpc:
      break;
  }
  const double horizon_time = config_.horizon_time();
  const Vec2 error = desired - measurement_.theta;
  Vec2 reference;
  for (int i = 0; i < 2; ++i) {
    const double time_coeff = time_coefficient(config_.sigmoid, error(i), config_.t_min(i),
                                               config_.t_max(i), config_.beta(i));
    reference(i) = reference_point(desired_ahead(i), error(i), time_coeff, horizon_time);
  }
  return predictive_torque(law_estimate_, measurement_, elbow, reference, horizon_time);
}

Vec2 Controller::finish(Vec2 torque) noexcept {
  if (config_.on_fault == OnFault::stop_faulted) {
    for (int i = 0; i < 2; ++i) {
      if (detector_.fault(i)) torque(i) = 0.0;
    }
  }
  torque = torque.cwiseMax(-config_.tau_max).cwiseMin(config_.tau_max);
  if (!torque.allFinite()) {
    supervisor_.stop(StopReason::non_finite_torque);
    torque.setZero();
  }
  torque_lag2_ = torque_lag1_;
  torque_lag1_ = torque;
  return torque;
}

}  // namespace anmpc
