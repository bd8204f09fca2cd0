// The predictive control law (8)-(10): the acceleration that reaches the
// reference H periods ahead, turned into torque by the estimated model.
#pragma once

#include "anmpc/arm_model.hpp"
#include "anmpc/differentiator.hpp"
#include "anmpc/precision.hpp"

ANMPC_NAMESPACE_BEGIN

// theta(k+H) predicted by (8) for a constant acceleration over the horizon.
inline Vec2 predicted_angle(const Measurement& m, const Vec2& acceleration,
                            Real horizon_time) noexcept {
  return m.theta + m.velocity * horizon_time +
         0.5 * acceleration * horizon_time * horizon_time;
}

// theta_ddot* of (9): the constant acceleration for which (8) lands on
// `reference`, for any number of joints.
template <int N>
Eigen::Matrix<Real, N, 1> predictive_acceleration(const JointMeasurement<N>& m,
                                                  const Eigen::Matrix<Real, N, 1>& reference,
                                                  Real horizon_time) noexcept {
  return (2.0 / (horizon_time * horizon_time)) *
         (reference - m.velocity * horizon_time - m.theta);
}

// n + the real arm's terms: the model's torques that are not inertia's. The
// terms are left out when zero rather than added (a sum keeps no zero's
// sign, and the paper's chain's recorded torques keep theirs).
inline Vec2 with_terms(const Vec2& torque, const Vec2& terms) noexcept {
  return terms.isZero(0.0) ? torque : Vec2(torque + terms);
}

// tau of (10), with the erratum (row i of M theta_ddot*, a plus between the terms).
// `elbow` is the trig of m.theta(1). The real arm's terms, where modelled,
// are added to it by the caller.
inline Vec2 predictive_torque(const ArmParams& estimate, const Measurement& m,
                              const ElbowAngle& elbow, const Vec2& reference,
                              Real horizon_time) noexcept {
  return inverse_dynamics(estimate, elbow, m.velocity,
                          predictive_acceleration(m, reference, horizon_time));
}

// tau of (10) with joint `free_joint`'s torque off: that joint moves as the
// model says it will under zero torque (row free of M a + n = tau), and the
// other joint's torque reaches its acceleration with the free link's
// coupling in it. The free joint's own acceleration is not steered.
// `terms`: the real arm's terms' torque at m (JointTerms::torque; zero for
// the paper's arm), which acts on the free link too.
inline Vec2 predictive_torque_one_free(const ArmParams& estimate, const Measurement& m,
                                       const ElbowAngle& elbow, const Vec2& reference,
                                       Real horizon_time, int free_joint, const Vec2& terms) noexcept {
  const Vec2 wanted = predictive_acceleration(m, reference, horizon_time);
  const Mat2 mass = mass_matrix(estimate, elbow);
  const Vec2 bias = with_terms(coriolis(estimate, elbow, m.velocity) + friction(estimate, m.velocity), terms);
  const int driven = 1 - free_joint;
  const Real free_acceleration =
      -(mass(free_joint, driven) * wanted(driven) + bias(free_joint)) / mass(free_joint, free_joint);
  Vec2 torque;
  torque(free_joint) = 0.0;
  torque(driven) = mass(driven, driven) * wanted(driven) +
                   mass(driven, free_joint) * free_acceleration + bias(driven);
  return torque;
}

ANMPC_NAMESPACE_END
