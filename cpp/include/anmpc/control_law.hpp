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

// theta_ddot* of (9): the constant acceleration for which (8) lands on `reference`.
inline Vec2 predictive_acceleration(const Measurement& m, const Vec2& reference,
                                    Real horizon_time) noexcept {
  return (2.0 / (horizon_time * horizon_time)) *
         (reference - m.velocity * horizon_time - m.theta);
}

// tau of (10), with the erratum (row i of M theta_ddot*, a plus between the terms).
// `elbow` is the trig of m.theta(1).
inline Vec2 predictive_torque(const ArmParams& estimate, const Measurement& m,
                              const ElbowAngle& elbow, const Vec2& reference,
                              Real horizon_time) noexcept {
  return inverse_dynamics(estimate, elbow, m.velocity,
                          predictive_acceleration(m, reference, horizon_time));
}

ANMPC_NAMESPACE_END
