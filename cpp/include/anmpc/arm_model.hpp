// The two-link planar arm on a horizontal plane (docs/design.md §1): lumped
// parameters, rigid-body terms, and the linear-in-parameters regressor rows.
#pragma once

#include <cmath>

#include <Eigen/Core>

#include "anmpc/precision.hpp"
#include "anmpc/types.hpp"
#include "anmpc/validation.hpp"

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

// The fields' names in messages, in the order c1, c2, c3, mu1, mu2.
using ParamNames = const char* const[5];
constexpr ParamNames param_names = {"c1", "c2", "c3", "mu1", "mu2"};

// No issue when the parameters are physical; `names` name the fields.
Issue check(const ArmParams& params, const ParamNames& names = param_names) noexcept;

// cos and sin of theta2, computed once: every configuration-dependent term of
// the dynamics and of the regressors needs only these two numbers.
struct ElbowAngle {
  Real cos;
  Real sin;
  explicit ElbowAngle(Real theta2) noexcept : cos(std::cos(theta2)), sin(std::sin(theta2)) {}
};

Mat2 mass_matrix(const ArmParams& p, const ElbowAngle& elbow) noexcept;
// Coriolis and centrifugal terms phi of (1), (2).
Vec2 coriolis(const ArmParams& p, const ElbowAngle& elbow, const Vec2& velocity) noexcept;
// Viscous friction psi.
Vec2 friction(const ArmParams& p, const Vec2& velocity) noexcept;
// M(theta) acc + phi + psi: the torque that produces `acceleration`.
Vec2 inverse_dynamics(const ArmParams& p, const ElbowAngle& elbow, const Vec2& velocity,
                      const Vec2& acceleration) noexcept;
// Acceleration under the effective joint torque diag(h) tau.
Vec2 forward_dynamics(const ArmParams& p, const ElbowAngle& elbow, const Vec2& velocity,
                      const Vec2& effective_torque) noexcept;

using Regressor1 = Eigen::Matrix<Real, 1, 4>;
using Regressor2 = Eigen::Matrix<Real, 1, 3>;
// D1 of (14): D1 (c1, c2, c3, mu1)^T is the first row of the dynamics.
Regressor1 regressor_joint1(const ElbowAngle& elbow, const Vec2& velocity, const Vec2& acceleration) noexcept;
// D2 of (17): D2 (c2, c3, mu2)^T is the second row of the dynamics.
Regressor2 regressor_joint2(const ElbowAngle& elbow, const Vec2& velocity, const Vec2& acceleration) noexcept;

ANMPC_NAMESPACE_END
