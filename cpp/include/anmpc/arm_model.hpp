// The two-link planar arm on a horizontal plane (docs/design.md §1): lumped
// parameters, rigid-body terms, and the linear-in-parameters regressor rows.
#pragma once

#include <cmath>

#include <Eigen/Core>

#include "anmpc/precision.hpp"
#include "anmpc/types.hpp"
#include "anmpc/validation.hpp"

// Whether this build holds a real arm's gravity and Coulomb friction in the
// momentum chain's model (JointTerms): the microcontroller images leave them
// out for RAM and flash (cmake/mcu.cmake), and single precision by default
// (in float the friction's column, close to the viscous one, fits so poorly
// that the ideal paper run's steady tracking went from 1.2e-5 to 3.6e-4 rad:
// cpp/tests/test_single_precision.cpp). Where they are left out,
// momentum_gravity_sd > 0 and momentum_coulomb_sd > 0 are refused.
#ifndef ANMPC_ARM_TERMS
#if defined(ANMPC_SINGLE_PRECISION)
#define ANMPC_ARM_TERMS 0
#else
#define ANMPC_ARM_TERMS 1
#endif
#endif

ANMPC_NAMESPACE_BEGIN

// Lumped parameters of (1), (2). Joints are numbered 1 and 2 as in the paper.
struct ArmParams {
  Real c1 = 0.0;
  Real c2 = 0.0;
  Real c3 = 0.0;
  Real mu1 = 0.0;
  Real mu2 = 0.0;

  static ArmParams nominal() noexcept { return {0.0711, 0.0173, 0.0152, 0.0390, 0.0350}; }
  static ArmParams payload() noexcept { return {0.1502, 0.0374, 0.0483, 0.0390, 0.0400}; }
  // c1 uses m2*l1^2 (the paper prints m2*l2^2; l1 reproduces its c1 = 0.0711).
  static ArmParams from_physical(Real m1, Real m2, Real l1, Real l2, Real lc1,
                                 Real lc2, Real I1, Real I2, Real mu1,
                                 Real mu2) noexcept;

  // True when the parameters describe a physical arm: finite, c1, c2 > 0,
  // friction >= 0 and a mass matrix positive definite for every theta2.
  bool is_physical() const noexcept;

  bool operator==(const ArmParams& other) const noexcept;
  bool operator!=(const ArmParams& other) const noexcept { return !(*this == other); }
};

// The arm's model: what is fixed for a controller's life and not estimated.
// The lumped parameters (ArmParams) are the estimated part, and the per-step
// workspace (ElbowAngle, the trig of theta2) is apart from both, as
// Pinocchio keeps its Model apart from its Data. A chain takes the model; it
// does not construct it.
struct ArmModel {
  // m: link 1's length, Table II's by default. The lumped parameters do not
  // hold it, and the momentum chain's point-mass payload hypothesis needs it
  // (a mass m at s on link 2 adds m s^2 to c2 and m l1 s to c3).
  Real link1_length = 0.243;
  // The actuator between the command and the joint (docs/design.md §12, "The
  // actuator in the model"): s, a first-order lag from the command to the
  // delivered torque, and periods, a whole-period delay (the command emitted
  // at k acts over period k + torque_delay). Zero: the paper's ideal actuator.
  Real actuator_lag = 0.0;
  int torque_delay = 0;
  // The longest delay a controller's model holds (its delay line is static).
  static constexpr int max_torque_delay = 4;
  // The most periods the law predicts through (law_actuator = predict): a
  // bound on the step's cost, whatever the lag and the period.
  static constexpr int max_predicted_periods = 32;
};

// The periods from a command to most of its torque: the delay and the lag,
// in periods of dt (a Real: a lag of any size, an infinite count included,
// compares before it is counted).
inline Real actuator_periods(int torque_delay, Real actuator_lag, Real dt) noexcept {
  return static_cast<Real>(torque_delay) + std::round(actuator_lag / dt);
}
inline Real actuator_periods(const ArmModel& model, Real dt) noexcept {
  return actuator_periods(model.torque_delay, model.actuator_lag, dt);
}

// The fields' names in messages, in the order c1, c2, c3, mu1, mu2.
using ParamNames = const char* const[5];
constexpr ParamNames param_names = {"c1", "c2", "c3", "mu1", "mu2"};

// No issue when the parameters are physical; `names` name the fields.
Issue check(const ArmParams& params, const ParamNames& names = param_names) noexcept;
// No issue when link 1's length is finite and > 0, the lag finite and >= 0
// and the delay within [0, max_torque_delay].
Issue check(const ArmModel& model) noexcept;

// cos and sin of theta2, computed once: every configuration-dependent term of
// the dynamics and of the regressors needs only these two numbers.
struct ElbowAngle {
  Real cos;
  Real sin;
  explicit ElbowAngle(Real theta2) noexcept : cos(std::cos(theta2)), sin(std::sin(theta2)) {}

 private:
  friend class ElbowShift;
  ElbowAngle(Real cos_theta2, Real sin_theta2) noexcept : cos(cos_theta2), sin(sin_theta2) {}
};

// The trig of theta2 + delta from that of theta2, for |delta| <= max_shift,
// by angle addition: sin(delta) and 1 - cos(delta) from their Taylor series
// (truncated below 1e-17 there), so that no cancellation loses accuracy.
// Within a few 1e-16 of std::cos, std::sin (cpp/tests/test_elbow_shift.cpp)
// at a fraction of their cost: the plant's 16 evaluations per period share
// one sincos.
//
// The two series have the same Horner shape, so they run side by side as one
// pair (a single SIMD register on SSE2 and NEON), and so does the addition:
// each lane performs exactly the scalar operations, in order.
class ElbowShift {
 public:
  // The largest |delta| at() takes.
  static constexpr Real max_shift = 0.05;

  explicit ElbowShift(const ElbowAngle& from) noexcept : trig_(from.cos, from.sin), turned_(from.sin, -from.cos) {}

  ElbowAngle at(Real delta) const noexcept {
    const Real d2 = delta * delta;
    // (sin(delta) / delta, (1 - cos(delta)) / d2) as polynomials in d2.
    Pair series = d2 * Pair(-1.0 / 5040.0, -1.0 / 40320.0);
    series = Pair(1.0 / 120.0, 1.0 / 720.0) + series;
    series = d2 * series;
    series = Pair(-1.0 / 6.0, -1.0 / 24.0) + series;
    series = d2 * series;
    series = Pair(1.0, 0.5) + series;
    const Pair sin_versin = Pair(delta, d2) * series;
    // (cos, sin) - ((cos, sin) versin(delta) + (sin, -cos) sin(delta))
    const Pair shifted = trig_ - (trig_ * sin_versin(1) + turned_ * sin_versin(0));
    return ElbowAngle(shifted(0), shifted(1));
  }

 private:
  using Pair = Eigen::Array<Real, 2, 1>;
  Pair trig_;    // (cos, sin) of theta2
  Pair turned_;  // (sin, -cos) of theta2
};

// Inline: the plant evaluates them 16 times a period, the controller and the
// residual detector several times a step.
inline Mat2 mass_matrix(const ArmParams& p, const ElbowAngle& elbow) noexcept {
  const Real c = elbow.cos;
  Mat2 m;
  m << p.c1 + 2.0 * p.c3 * c, p.c2 + p.c3 * c,
       p.c2 + p.c3 * c,       p.c2;
  return m;
}

// Coriolis and centrifugal terms phi of (1), (2).
inline Vec2 coriolis(const ArmParams& p, const ElbowAngle& elbow, const Vec2& v) noexcept {
  const Real s = elbow.sin;
  return Vec2(-p.c3 * (2.0 * v(0) * v(1) + v(1) * v(1)) * s, p.c3 * v(0) * v(0) * s);
}

// Viscous friction psi.
inline Vec2 friction(const ArmParams& p, const Vec2& v) noexcept { return Vec2(p.mu1 * v(0), p.mu2 * v(1)); }

// M(theta) acc + phi + psi: the torque that produces `acceleration`.
inline Vec2 inverse_dynamics(const ArmParams& p, const ElbowAngle& elbow, const Vec2& velocity,
                             const Vec2& acceleration) noexcept {
  return mass_matrix(p, elbow) * acceleration + coriolis(p, elbow, velocity) + friction(p, velocity);
}

// Acceleration under the effective joint torque diag(h) tau.
inline Vec2 forward_dynamics(const ArmParams& p, const ElbowAngle& elbow, const Vec2& velocity,
                             const Vec2& effective_torque) noexcept {
  const Mat2 m = mass_matrix(p, elbow);
  const Vec2 rhs = effective_torque - coriolis(p, elbow, velocity) - friction(p, velocity);
  // Closed-form 2x2 solve; det > 0 for physical parameters.
  const Real det = m(0, 0) * m(1, 1) - m(0, 1) * m(1, 0);
  return Vec2(m(1, 1) * rhs(0) - m(0, 1) * rhs(1), m(0, 0) * rhs(1) - m(1, 0) * rhs(0)) / det;
}

// cos and sin of theta1 and of theta1 + theta2, computed once: a tilted
// base's gravity (JointTerms) needs only these four numbers.
struct BaseAngle {
  Real cos1;
  Real sin1;
  Real cos12;
  Real sin12;
  // `elbow` is the trig of theta2; theta1 + theta2's by angle addition.
  BaseAngle(Real theta1, const ElbowAngle& elbow) noexcept
      : cos1(std::cos(theta1)),
        sin1(std::sin(theta1)),
        cos12(cos1 * elbow.cos - sin1 * elbow.sin),
        sin12(sin1 * elbow.cos + cos1 * elbow.sin) {}
};

// v / sqrt(v^2 + w^2): the sign of v, smoothed over |v| of about w (w > 0).
inline Real smooth_sign(Real v, Real w) noexcept { return v / std::sqrt(v * v + w * w); }

// The terms a real arm adds to (1), (2) that the lumped parameters cannot
// hold (docs/design.md §12, "Joint 2's rotor inertia" and "A real arm's
// terms"): joint 2's rotor inertia, on M22 alone (joint 1's adds to M11
// only, where c1 holds it), the gravity of a tilted base and Coulomb
// friction. Zero: the paper's arm.
struct JointTerms {
  Real armature2 = 0.0;  // kg m^2
#if ANMPC_ARM_TERMS  // (the microcontroller images' RAM: not held where not built)
  // N m: the torque g(theta) that holds the arm against gravity,
  //   g1 = G(0) sin th1 + G(1) cos th1 + g2,  g2 = G(2) sin(th1 + th2) + G(3) cos(th1 + th2),
  // which covers any direction of the pull in the plane (a base tilted
  // toward phi has G = (G1 cos phi, -G1 sin phi, G2 cos phi, -G2 sin phi)).
  Vec4 gravity = Vec4::Zero();
  // N m per joint: Coulomb friction fc_i s(dth_i), s a smooth sign of the
  // filtered velocity (its width a setting, momentum_coulomb_width).
  Vec2 coulomb = Vec2::Zero();
#endif

  // Finite, the rotor inertia and the friction not negative: a physical
  // arm's (with a physical ArmParams, M stays positive definite: a2 >= 0
  // only adds to M22; gravity can pull any way).
  bool is_physical() const noexcept {
#if ANMPC_ARM_TERMS
    if (!gravity.allFinite() || !coulomb.allFinite() || !(coulomb.array() >= 0.0).all()) return false;
#endif
    return std::isfinite(armature2) && armature2 >= 0.0;
  }
  // Whether the terms add a torque (JointTerms::torque) to the paper's model
  // (never in a build without them).
  bool add_torque() const noexcept {
#if ANMPC_ARM_TERMS
    return !gravity.isZero(0.0) || !coulomb.isZero(0.0);
#else
    return false;
#endif
  }
  // g(theta) + fc s(dtheta): what the real arm's terms take of the torque
  // (the rotor inertia's aside, which acts through the acceleration), at
  // joint 1's angle `theta1` and the elbow's trig; each part only where it
  // is not zero (the pose's trig costs a sincos).
  Vec2 torque(Real theta1, const ElbowAngle& elbow, const Vec2& velocity, Real coulomb_width) const noexcept {
    Vec2 out = Vec2::Zero();
#if ANMPC_ARM_TERMS
    if (!coulomb.isZero(0.0)) {
      out << coulomb(0) * smooth_sign(velocity(0), coulomb_width), coulomb(1) * smooth_sign(velocity(1), coulomb_width);
    }
    if (!gravity.isZero(0.0)) {
      const BaseAngle base(theta1, elbow);
      const Real outer = gravity(2) * base.sin12 + gravity(3) * base.cos12;
      out += Vec2(gravity(0) * base.sin1 + gravity(1) * base.cos1 + outer, outer);
    }
#else
    static_cast<void>(theta1), static_cast<void>(elbow), static_cast<void>(velocity), static_cast<void>(coulomb_width);
#endif
    return out;
  }
};

// Each joint's row of the dynamics as the momentum chain fits it: joint 1's
// parameters (c1, c2, c3, mu1, fc1, G(0), G(1), G(2), G(3)) and joint 2's
// (c2, c3, mu2, a2, fc2, G(2), G(3)), the paper's first, then the real arm's
// terms (JointTerms), gravity last (a fit without it is smaller); the
// paper's alone in a build without the terms (ANMPC_ARM_TERMS).
constexpr int row1_parameters = ANMPC_ARM_TERMS ? 9 : 4;
constexpr int row2_parameters = ANMPC_ARM_TERMS ? 7 : 4;
using Row1Params = Eigen::Matrix<Real, row1_parameters, 1>;
using Row2Params = Eigen::Matrix<Real, row2_parameters, 1>;

using Regressor1 = Eigen::Matrix<Real, 1, 4>;
using Regressor2 = Eigen::Matrix<Real, 1, 3>;
// D1 of (14): D1 (c1, c2, c3, mu1)^T is the first row of the dynamics.
Regressor1 regressor_joint1(const ElbowAngle& elbow, const Vec2& velocity, const Vec2& acceleration) noexcept;
// D2 of (17): D2 (c2, c3, mu2)^T is the second row of the dynamics.
Regressor2 regressor_joint2(const ElbowAngle& elbow, const Vec2& velocity, const Vec2& acceleration) noexcept;

ANMPC_NAMESPACE_END
