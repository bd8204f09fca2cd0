// The real-sensor chain on any serial arm (docs/nlink.md, "The chain"): per
// joint the kinematic velocity filter; the momentum residual on the arm's
// model with each actuator's fault size and the payload-or-fault test
// (SerialResidual); the payload on the end effector re-measured when the arm
// changes; and the law, computed torque on the reference (5)-(7),
// M(q) a + n(q, v) with a the predictive acceleration (9), friction fed
// forward; the actuator's lag and delay, known, in the residual and, on
// request, in the law (it steers from the state predicted through them).
// What it does not do yet: fit the arm's own parameters online (the model is
// the one it was given, but for the last link's payload).
#pragma once

#include <array>
#include <cstdint>

#include "anmpc/control_law.hpp"
#include "anmpc/controller_config.hpp"
#include "anmpc/delivered_torque.hpp"
#include "anmpc/kinematic_filter.hpp"
#include "anmpc/reference.hpp"
#include "anmpc/serial_residual.hpp"

ANMPC_NAMESPACE_BEGIN

// The n-joint chain's settings; the defaults are the two-link controller's
// where it has the same setting, but for three, measured on random UR5 and
// Panda runs (docs/nlink.md, "The actuator"), which Python's n-joint runs
// take too (serial_runs.CONFIG_CHANGES, from _core.serial_chain_defaults()).
struct SerialChainConfig {
  Real dt = ControllerConfig{}.dt;
  // Periods: the law's loop, about sqrt(2) / 15 ms = 94 rad/s, well below the
  // velocity filter's 250 rad/s. With the two-link 10, a period of delay made
  // it ring, its residual a third of its torque.
  int horizon = 15;
  Real t_min = ControllerConfig{}.t_min(0);
  // s: back to the path within 0.3 s (the two-link 10 s is the paper's smooth
  // recovery). A payload gripped far from a wrist's axis pushes it off by a
  // few tenths of a radian before it is measured, and a 10 s recovery kept
  // that error for seconds.
  Real t_max = 0.3;
  Real beta = ControllerConfig{}.beta(0);
  Sigmoid sigmoid = ControllerConfig{}.sigmoid;
  Real velocity_bandwidth = MomentumConfig{}.velocity_bandwidth;  // rad/s
  Real coulomb_width = MomentumConfig{}.coulomb_width;            // rad/s
  // The least noise level of a joint's residual before and while it is
  // learned [N m]: the two-link detector's smaller joint's.
  Real noise_floor = ResidualConfig{}.noise.minCoeff();
  // How long a change of the arm is measured before the model takes it [s].
  Real payload_window = 0.3;
  // The payloads expected: up to this mass [kg], within this distance of
  // the last link's frame [m]; the payload fits' prior (its standard
  // deviations: the mass, the mass times the distance, and times its square).
  Real payload_mass = 3.0;
  Real payload_radius = 0.1;
  // The actuator between the command and the joints as the chain knows it
  // (ArmModel's fields, by its rules): the residual compares the torque it
  // delivers, and with law_actuator = predict the law steers from the state
  // predicted through it (the two-link controller's law_torque_predicted).
  Real actuator_lag = 0.0;  // s, a first-order lag
  int torque_delay = 0;     // whole periods
  // With the plain law a lag of 2 ms and a period of delay made the UR5's
  // runs ring: 5 of 200 held-out runs ended in NaN.
  LawActuator law_actuator = LawActuator::predict;
  ResidualConfig residual{};

  Real horizon_time() const noexcept { return horizon * dt; }
};

// The first rule `c` breaks, if any: the shared settings by the two-link
// controller's rules and names, then the chain's own.
Issue check(const SerialChainConfig& c) noexcept;

// The n-joint chain with the two-link controller's settings (Python's
// ControllerConfig.momentum_chain(), its residual thresholds tuned): each
// per-joint pair must hold one value for every joint (an Issue otherwise).
// The chain's own settings (the noise floor, the payload's, the actuator's)
// are `out`'s as given.
Issue serial_chain_config(const ControllerConfig& shared, SerialChainConfig& out) noexcept;

// What one update decided, per joint.
template <int N>
struct SerialVerdict {
  using Vector = Eigen::Matrix<Real, N, 1>;
  std::array<FaultKind, N> fault{};
  Vector h_hat = Vector::Ones();
  Vector residual = Vector::Zero();   // N m
  Vector spread = Vector::Zero();     // the residual's expected spread, N m
  Vector statistic = Vector::Zero();  // in units of the flag's threshold
  bool waiting = false;               // the test is suspended (refilling, or measuring a change of the arm)
  std::int64_t payload_changes = 0;   // changes of the arm adopted into the model
};

template <int N>
class SerialChain {
 public:
  using Arm = SerialArm<N>;
  using Vector = typename Arm::Vector;
  using Parameters = typename Arm::Parameters;

  // `model`: the arm's parameters as known (physical); `torque_limit`: the
  // actuators' (the law's command is clipped to it, so that the residual
  // compares the torque that can be delivered). `config`: check() first.
  SerialChain(const Arm& arm, const Parameters& model, const Vector& torque_limit,
              const SerialChainConfig& config) noexcept
      : arm_(arm),
        initial_model_(model),
        model_(model),
        limit_(torque_limit),
        config_(config),
        filter_(config.velocity_bandwidth, config.dt),
        torque_filter_(config.velocity_bandwidth, config.dt),
        actuator_(config.torque_delay, config.actuator_lag, config.dt),
        residual_(config.dt, config.noise_floor, config.payload_window, config.payload_mass, config.payload_radius,
                  config.residual) {}

  void reset() noexcept {
    model_ = initial_model_;
    filter_.reset();
    torque_filter_.reset();
    actuator_.reset();
    residual_.reset();
    applied_.setZero();
    verdict_ = SerialVerdict<N>{};
  }

  // One control period: the measured angle `theta`, the desired path at
  // this period and a horizon ahead; returns the torque to command.
  // A non-finite input is refused: zero torque, nothing updated.
  Vector update(const Vector& theta, const Vector& desired, const Vector& desired_ahead) noexcept {
    if (!all_finite(theta) || !all_finite(desired) || !all_finite(desired_ahead)) {
      applied_.setZero();
      return applied_;
    }
    const JointMeasurement<N>& m = filter_.update(theta);
    residual_.update(serial_momentum(arm_, model_, m.theta, m.velocity, config_.coulomb_width),
                     torque_filter_.update(actuator_.over_period(applied_)).theta, config_.residual);
    if (residual_.change_detected()) {
      // Back to the arm as given at once: after a release, a model still
      // holding the payload overdrives a wrist (its inertia is mostly the
      // payload's), and the law can go unstable before the change is measured.
      last_link() = initial_model_.template segment<serial_arm::link_parameters>(last_link_first);
      residual_.measure_change();
    }
    if (residual_.payload_ready()) adopt_payload();
    record();
    applied_ = predicts() ? law_predicted(desired, desired_ahead) : law(m, desired, desired_ahead);
    return applied_;
  }

  const Parameters& model() const noexcept { return model_; }
  const SerialVerdict<N>& verdict() const noexcept { return verdict_; }
  const JointMeasurement<N>& measurement() const noexcept { return filter_.estimate(); }

 private:
  bool predicts() const noexcept { return config_.law_actuator == LawActuator::predict && !actuator_.ideal(); }

  // law_actuator = predict: the torque computed now acts `periods` later, so
  // the law steers from the state the arm will be in then, toward the path
  // as far on (extrapolated along the step from desired to desired_ahead).
  Vector law_predicted(const Vector& desired, const Vector& desired_ahead) const noexcept {
    const auto periods = static_cast<int>(actuator_periods(config_.torque_delay, config_.actuator_lag, config_.dt));
    const Vector on = (static_cast<Real>(periods) * config_.dt / config_.horizon_time()) * (desired_ahead - desired);
    return law(predicted_measurement(periods), desired + on, desired_ahead + on);
  }
  // The measurement advanced `periods` by the model under the torques already
  // sent as the actuator will deliver them (beyond them the last command
  // held), a flagged joint's by its fault size.
  JointMeasurement<N> predicted_measurement(int periods) const noexcept {
    JointDeliveredTorque<N> future = actuator_;
    JointMeasurement<N> m = filter_.estimate();
    const Real dt = config_.dt;
    for (int k = 0; k < periods; ++k) {
      const Vector torque = future.over_period(applied_).cwiseProduct(residual_.h_hat()) - friction(m.velocity);
      const Vector acceleration = arm_.acceleration(model_, m.theta, m.velocity, torque);
      m.theta += dt * m.velocity + (0.5 * dt * dt) * acceleration;
      m.velocity += dt * acceleration;
    }
    return m;
  }
  // The model's viscous and Coulomb friction torque at `velocity`.
  Vector friction(const Vector& velocity) const noexcept {
    Vector torque;
    for (int j = 0; j < N; ++j) {
      const int first = serial_arm::link_parameters * N + serial_arm::joint_parameters * j;
      torque(j) = model_(first) * velocity(j) + model_(first + 1) * smooth_sign(velocity(j), config_.coulomb_width);
    }
    return torque;
  }

  // The law's torque: computed torque toward the reference (less the
  // residual while a change of the arm is measured); a partial fault's joint
  // scaled by 1 / h_hat, a totally failed joint's torque off.
  Vector law(const JointMeasurement<N>& m, const Vector& desired, const Vector& desired_ahead) const noexcept {
    const Real horizon_time = config_.horizon_time();
    Vector reference;
    for (int j = 0; j < N; ++j) {
      const Real error = desired(j) - m.theta(j);
      const Real time_coeff = time_coefficient(config_.sigmoid, error, config_.t_min, config_.t_max, config_.beta);
      reference(j) = reference_point(desired_ahead(j), error, time_coeff, horizon_time);
    }
    Vector torque = arm_.rigid_torque(model_, m.theta, m.velocity, predictive_acceleration(m, reference, horizon_time)) +
                    friction(m.velocity);
    // While a change of the arm is measured the model is known to be wrong,
    // and the residual is the torque it misses (r = W d): taken off the
    // command, it holds the arm (a payload's weight on the Panda's last
    // wrist, which the arm as given has a tenth of the inertia to resist,
    // pushed it 0.5-0.8 rad off). The measurement is unbiased: the rows use
    // the torque delivered, whatever it is.
    if (residual_.measuring_change()) torque -= residual_.residual();
    for (int j = 0; j < N; ++j) {
      if (residual_.kind(j) == FaultKind::partial) torque(j) /= residual_.h_hat()(j);
      if (residual_.kind(j) == FaultKind::total || !std::isfinite(torque(j))) torque(j) = 0.0;
      torque(j) = std::clamp(torque(j), -limit_(j), limit_(j));
    }
    return torque;
  }

  // The measured payload onto the arm as given, if the last link stays a
  // rigid body with it.
  void adopt_payload() noexcept {
    const serial_arm::LinkParameters changed = last_link() + residual_.payload();
    if (changed.allFinite() && serial_arm::link_is_physical(changed)) {
      last_link() = changed;
      ++verdict_.payload_changes;
    }
    residual_.restart();
  }
  static constexpr int last_link_first = serial_arm::link_parameters * (N - 1);
  auto last_link() noexcept { return model_.template segment<serial_arm::link_parameters>(last_link_first); }

  void record() noexcept {
    for (int j = 0; j < N; ++j) verdict_.fault[static_cast<std::size_t>(j)] = residual_.kind(j);
    verdict_.h_hat = residual_.h_hat();
    verdict_.residual = residual_.residual();
    verdict_.spread = residual_.spread();
    verdict_.statistic = residual_.statistic();
    verdict_.waiting = residual_.waiting();
  }

  Arm arm_;
  Parameters initial_model_;
  Parameters model_;
  Vector limit_;
  SerialChainConfig config_;
  JointKinematicFilter<N> filter_;
  // The command through the same filter as the angle, so that the residual
  // compares like with like (the two-link chain's reason).
  JointKinematicFilter<N> torque_filter_;
  JointDeliveredTorque<N> actuator_;  // the actuator as known: the residual's torque is what it delivers
  SerialResidual<N> residual_;
  Vector applied_ = Vector::Zero();  // the last command: what acts over the period to the next sample
  SerialVerdict<N> verdict_;
};

ANMPC_NAMESPACE_END
