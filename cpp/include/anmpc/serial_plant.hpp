// Any serial arm, simulated: the n-joint chain's plant (docs/nlink.md). The
// arm's true parameters give its dynamics (SerialArm), its viscous and
// Coulomb friction and rotor inertias among them, and gravity is the arm's.
// Classical RK4 over substeps integrates them. Between the command and the
// joints is the actuator line of the two-link plant (delay, noise, limit,
// gains, lag), and the joints have its stiction. Host builds only.
#pragma once

#include <cstdint>
#include <limits>

#include <Eigen/Cholesky>

#include "anmpc/actuator_line.hpp"
#include "anmpc/serial_arm.hpp"
#include "anmpc/validation.hpp"

ANMPC_NAMESPACE_BEGIN

template <int N>
struct SerialEffects {
  using Vector = Eigen::Matrix<Real, N, 1>;
  Real actuator_lag = 0.0;  // s, first-order lag from command to delivered torque
  int torque_delay = 0;     // periods: the command computed at k acts over period k + delay
  Real torque_noise = 0.0;  // N m, Gaussian, drawn per period and joint and held
  Vector torque_limit = Vector::Constant(std::numeric_limits<Real>::infinity());  // N m per joint
  std::uint64_t seed = 0;   // of the noise
};

// The first rule `effects` or the plant's timing breaks, if any.
template <int N>
Issue check(const SerialEffects<N>& e, Real dt, int substeps) noexcept {
  Checker rules;
  rules.require(finite_positive(dt), "dt", "must be finite and > 0", dt);
  rules.require(substeps >= 1 && substeps <= 64, "substeps", "must be in [1, 64]", Real(substeps));
  rules.require(finite_non_negative(e.actuator_lag), "actuator_lag", "must be finite and >= 0", e.actuator_lag);
  rules.require(e.torque_delay >= 0 && e.torque_delay <= ActuatorLine<N>::max_delay, "torque_delay",
                "must be in [0, 64] periods", Real(e.torque_delay));
  rules.require(finite_non_negative(e.torque_noise), "torque_noise", "must be finite and >= 0", e.torque_noise);
  for (int j = 0; j < N; ++j) {
    rules.require(positive_or_unbounded(e.torque_limit(j)), "torque_limit", "must be > 0 (inf for none)",
                  e.torque_limit(j));
  }
  return rules.issue();
}

template <int N>
class SerialPlant {
 public:
  using Arm = SerialArm<N>;
  using Vector = typename Arm::Vector;
  using Parameters = typename Arm::Parameters;
  using Effects = SerialEffects<N>;

  // `parameters`: the arm's truth (physical, Robot.is_physical; checked by
  // the caller). `effects`, `dt`, `substeps`: check() first.
  SerialPlant(const Arm& arm, const Parameters& parameters, Real dt, int substeps, const Effects& effects) noexcept
      : arm_(arm),
        parameters_(parameters),
        dt_(dt),
        substeps_(substeps),
        actuator_(effects.actuator_lag, effects.torque_delay, effects.torque_noise, effects.torque_limit, effects.seed,
                  dt / substeps) {}

  void reset(const Vector& position, const Vector& velocity, Real time = 0.0) noexcept {
    position_ = position;
    velocity_ = velocity;
    applied_.setZero();
    actuator_.reset();
    stiction_.reset(coulomb(), velocity_);
    start_time_ = time;
    period_ = 0;
  }

  // One control period under the command `tau`, as the actuators deliver it.
  void step(const Vector& tau) noexcept {
    const Vector input = actuator_.input(tau, period_, gains_);
    const Real h = dt_ / substeps_;
    Vector integral = Vector::Zero();
    for (int i = 0; i < substeps_; ++i) integral += substep(h, input);
    applied_ = actuator_.period_mean(integral, input, dt_);
    ++period_;
  }

  // A payload gripped or released, or any change of the arm, from now on.
  void set_parameters(const Parameters& parameters) noexcept { parameters_ = parameters; }
  void set_fault_gains(const Vector& gains) noexcept { gains_ = gains; }

  const Vector& position() const noexcept { return position_; }
  const Vector& velocity() const noexcept { return velocity_; }
  Real time() const noexcept { return start_time_ + static_cast<Real>(period_) * dt_; }
  const Parameters& parameters() const noexcept { return parameters_; }
  const Vector& fault_gains() const noexcept { return gains_; }
  // The torque the joints received over the last period, its mean.
  const Vector& applied_torque() const noexcept { return applied_; }

 private:
  using Stage = typename Stiction<N>::Stage;

  Vector coulomb() const noexcept {
    Vector c;
    for (int j = 0; j < N; ++j) c(j) = parameters_(friction_column(j) + 1);
    return c;
  }
  static int friction_column(int j) noexcept {
    return serial_arm::link_parameters * N + serial_arm::joint_parameters * j;
  }
  static Real sign(Real x) noexcept { return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0); }

  // No joint is stuck, and each one with Coulomb friction is sliding.
  bool every_joint_slides(const Vector& sliding) const noexcept {
    if (stiction_.any()) return false;
    for (int j = 0; j < N; ++j) {
      if (sliding(j) == 0.0 && parameters_(friction_column(j) + 1) > 0.0) return false;
    }
    return true;
  }

  // Coulomb friction as in PhysicalPlant::stage: against `sliding`, the
  // substep's first velocity (or the torque that breaks a joint away); a
  // stuck joint's friction is whatever holds it, and its acceleration zero:
  // the free joints' equations, with the stuck joints' rows and columns of
  // M replaced by the identity.
  Stage stage(const Vector& q, const Vector& v, const Vector& sliding, const Vector& delivered) const noexcept {
    if (every_joint_slides(sliding)) {
      // Friction's direction is known without the bias: the articulated-body
      // pass alone (about half the cost of forming and factoring M).
      Vector tau = delivered;
      for (int j = 0; j < N; ++j) {
        tau(j) -= parameters_(friction_column(j)) * v(j) + parameters_(friction_column(j) + 1) * sign(sliding(j));
      }
      return Stage{arm_.acceleration(parameters_, q, v, tau), Vector::Zero()};
    }
    Vector rhs = delivered - arm_.rigid_torque(parameters_, q, v, Vector::Zero());
    for (int j = 0; j < N; ++j) {
      rhs(j) -= parameters_(friction_column(j)) * v(j);
      const Real direction = sliding(j) != 0.0 ? sliding(j) : rhs(j);
      if (!stiction_.stuck(j)) rhs(j) -= parameters_(friction_column(j) + 1) * sign(direction);
    }
    const typename Arm::Matrix mass = arm_.mass_matrix(parameters_, q);
    if (!stiction_.any()) return Stage{Eigen::LDLT<typename Arm::Matrix>(mass).solve(rhs), Vector::Zero()};
    typename Arm::Matrix free = mass;
    Vector free_rhs = rhs;
    for (int j = 0; j < N; ++j) {
      if (!stiction_.stuck(j)) continue;
      free.row(j).setZero();
      free.col(j).setZero();
      free(j, j) = 1.0;
      free_rhs(j) = 0.0;
    }
    Stage s{Eigen::LDLT<typename Arm::Matrix>(free).solve(free_rhs), Vector::Zero()};
    const Vector needed = rhs - mass * s.acceleration;
    for (int j = 0; j < N; ++j) s.hold(j) = stiction_.stuck(j) ? needed(j) : 0.0;
    return s;
  }

  // One RK4 substep; returns the delivered torque's integral over it.
  Vector substep(Real h, const Vector& input) noexcept {
    const typename ActuatorLine<N>::Substep d = actuator_.over(input, h);
    const Vector p = position_, v1 = velocity_;
    stiction_.unstick_what_slips(coulomb(), [&] { return stage(p, v1, v1, d.start).hold; });
    const Vector a1 = stage(p, v1, v1, d.start).acceleration;
    const Vector v2 = v1 + 0.5 * h * a1;
    const Vector a2 = stage(p + 0.5 * h * v1, v2, v1, d.middle).acceleration;
    const Vector v3 = v1 + 0.5 * h * a2;
    const Vector a3 = stage(p + 0.5 * h * v2, v3, v1, d.middle).acceleration;
    const Vector v4 = v1 + h * a3;
    const Vector a4 = stage(p + h * v3, v4, v1, d.end).acceleration;
    position_ = p + (h / 6.0) * (v1 + 2.0 * v2 + 2.0 * v3 + v4);
    velocity_ = v1 + (h / 6.0) * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
    stiction_.stop_where_velocity_crosses_zero(coulomb(), v1, velocity_);
    return d.integral;
  }

  Arm arm_;
  Parameters parameters_;
  Real dt_;
  int substeps_;
  ActuatorLine<N> actuator_;
  Stiction<N> stiction_;
  Vector gains_ = Vector::Ones();
  Vector position_ = Vector::Zero();
  Vector velocity_ = Vector::Zero();
  Vector applied_ = Vector::Zero();
  Real start_time_ = 0.0;
  std::int64_t period_ = 0;
};

ANMPC_NAMESPACE_END
