#include "anmpc/arm_model.hpp"

#include <cmath>

ANMPC_NAMESPACE_BEGIN

ArmParams ArmParams::from_physical(Real m1, Real m2, Real l1, Real /*l2*/, Real lc1,
                                   Real lc2, Real I1, Real I2, Real mu1,
                                   Real mu2) noexcept {
  // l2 does not enter the dynamics of a two-link arm: only the second link's
  // centre of mass lc2 does. It is accepted so that Table II maps one to one.
  ArmParams p;
  p.c1 = m1 * lc1 * lc1 + m2 * l1 * l1 + m2 * lc2 * lc2 + I1 + I2;
  p.c2 = m2 * lc2 * lc2 + I2;
  p.c3 = m2 * l1 * lc2;
  p.mu1 = mu1;
  p.mu2 = mu2;
  return p;
}

bool ArmParams::is_physical() const noexcept {
  const bool finite = std::isfinite(c1) && std::isfinite(c2) && std::isfinite(c3) &&
                      std::isfinite(mu1) && std::isfinite(mu2);
  // det M = c1 c2 - c2^2 - c3^2 cos^2(theta2) is smallest at cos^2 = 1.
  return finite && c1 > 0.0 && c2 > 0.0 && mu1 >= 0.0 && mu2 >= 0.0 &&
         c1 * c2 - c2 * c2 - c3 * c3 > 0.0;
}

bool ArmParams::operator==(const ArmParams& o) const noexcept {
  return c1 == o.c1 && c2 == o.c2 && c3 == o.c3 && mu1 == o.mu1 && mu2 == o.mu2;
}

Issue check(const ArmModel& model) noexcept {
  if (!finite_positive(model.link1_length)) {
    return {"link1_length", "must be finite and > 0", model.link1_length};
  }
  if (!finite_non_negative(model.actuator_lag)) {
    return {"actuator_lag", "must be finite and >= 0", model.actuator_lag};
  }
  static_assert(ArmModel::max_torque_delay == 4, "the rule's text below names the bound");
  if (model.torque_delay < 0 || model.torque_delay > ArmModel::max_torque_delay) {
    return {"torque_delay", "must be in [0, 4] periods", Real(model.torque_delay)};
  }
  return {};
}

Issue check(const ArmParams& p, const ParamNames& names) noexcept {
  const Real values[] = {p.c1, p.c2, p.c3, p.mu1, p.mu2};
  for (int i = 0; i < 5; ++i) {
    if (!std::isfinite(values[i])) return {names[i], "must be finite", values[i]};
  }
  if (!(p.c1 > 0.0)) return {names[0], "must be > 0", p.c1};
  if (!(p.c2 > 0.0)) return {names[1], "must be > 0", p.c2};
  if (p.mu1 < 0.0) return {names[3], "friction must be >= 0", p.mu1};
  if (p.mu2 < 0.0) return {names[4], "friction must be >= 0", p.mu2};
  const Real det = p.c1 * p.c2 - p.c2 * p.c2 - p.c3 * p.c3;
  if (!(det > 0.0)) {
    return {names[2], "mass matrix not positive definite for every theta2: c1*c2 - c2^2 - c3^2 must be > 0", det};
  }
  return {};
}

Regressor1 regressor_joint1(const ElbowAngle& elbow, const Vec2& v, const Vec2& a) noexcept {
  const Real c = elbow.cos;
  const Real s = elbow.sin;
  const Real d1 = (2.0 * a(0) + a(1)) * c - (2.0 * v(0) * v(1) + v(1) * v(1)) * s;
  Regressor1 row;
  row << a(0), a(1), d1, v(0);
  return row;
}

Regressor2 regressor_joint2(const ElbowAngle& elbow, const Vec2& v, const Vec2& a) noexcept {
  const Real c = elbow.cos;
  const Real s = elbow.sin;
  Regressor2 row;
  row << a(0) + a(1), a(0) * c + v(0) * v(0) * s, v(1);
  return row;
}

ANMPC_NAMESPACE_END
