#include "anmpc/physical_plant.hpp"

#include <algorithm>
#include <cmath>

ANMPC_NAMESPACE_BEGIN

namespace {

Real sign(Real x) noexcept { return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0); }

}  // namespace

bool PlantEffects::none() const noexcept {
  return coulomb.isZero(0.0) && armature.isZero(0.0) && gravity.isZero(0.0) && actuator_lag == 0.0 &&
         torque_delay == 0 && torque_noise == 0.0 && torque_limit(0) == unbounded && torque_limit(1) == unbounded;
}

Issue check(const PlantEffects& e) noexcept {
  Checker rules;
  rules.require_pair(finite_non_negative(e.coulomb(0)), finite_non_negative(e.coulomb(1)), "coulomb",
                     "must be finite and >= 0", e.coulomb);
  rules.require_pair(finite_non_negative(e.armature(0)), finite_non_negative(e.armature(1)), "armature",
                     "must be finite and >= 0", e.armature);
  rules.require_pair(std::isfinite(e.gravity(0)), std::isfinite(e.gravity(1)), "gravity", "must be finite",
                     e.gravity);
  rules.require(std::isfinite(e.gravity_direction), "gravity_direction", "must be finite", e.gravity_direction);
  rules.require(finite_non_negative(e.actuator_lag), "actuator_lag", "must be finite and >= 0", e.actuator_lag);
  rules.require(e.torque_delay >= 0 && e.torque_delay <= PlantEffects::max_torque_delay, "torque_delay",
                "must be in [0, 64] periods", Real(e.torque_delay));
  rules.require(finite_non_negative(e.torque_noise), "torque_noise", "must be finite and >= 0", e.torque_noise);
  rules.require_pair(positive_or_unbounded(e.torque_limit(0)), positive_or_unbounded(e.torque_limit(1)),
                     "torque_limit", "must be > 0 (inf for none)", e.torque_limit);
  return rules.issue();
}

PhysicalPlant::PhysicalPlant(const ArmParams& params, Real dt, int substeps, const PlantEffects& effects)
    : ideal_(params, dt, substeps),
      effects_(refused(check(effects)) ? PlantEffects{} : effects),
      ideal_only_(effects_.none()),
      has_gravity_(!effects_.gravity.isZero(0.0)),
      actuator_(effects_.actuator_lag, effects_.torque_delay, effects_.torque_noise, effects_.torque_limit,
                effects_.seed, ideal_.dt() / ideal_.substeps()) {}

void PhysicalPlant::reset(const Vec4& state, Real time) {
  ideal_.reset(state, time);
  state_ = ideal_.state();
  applied_.setZero();
  actuator_.reset();
  stiction_.reset(effects_.coulomb, state_.tail<2>());
  start_time_ = time;
  period_ = 0;
}

const Vec4& PhysicalPlant::step(const Vec2& tau) noexcept {
  if (ideal_only_) {
    applied_ = ideal_.fault_gains().cwiseProduct(tau);
    return ideal_.step(tau);
  }
  const Vec2 input = actuator_.input(tau, period_, ideal_.fault_gains());
  const Real h = ideal_.dt() / ideal_.substeps();
  // One sincos per angle a period: the stages' angles lie within a few mrad
  // of the period's first, and angle addition gives their trig (as Plant does).
  const Trig trig = trig_from(state_.head<2>());
  applied_sum_.setZero();
  for (int i = 0; i < ideal_.substeps(); ++i) substep(h, input, trig);
  applied_ = actuator_.period_mean(applied_sum_, input, ideal_.dt());
  ++period_;
  return state_;
}

PhysicalPlant::Trig PhysicalPlant::trig_from(const Vec2& position) const noexcept {
  const Real phi = effects_.gravity_direction;
  return Trig{ElbowShift(ElbowAngle(position(1))), ElbowShift(ElbowAngle(position(0) - phi)), position, phi};
}

PhysicalPlant::Stage PhysicalPlant::stage(const Pose& pose, const Vec2& velocity, const Vec2& sliding,
                                          const Vec2& delivered) const noexcept {
  const ArmParams& c = ideal_.params();
  const ElbowAngle& elbow = pose.elbow;
  Mat2 m = mass_matrix(c, elbow);
  m(0, 0) += effects_.armature(0);
  m(1, 1) += effects_.armature(1);
  Vec2 rhs = delivered - coriolis(c, elbow, velocity) - friction(c, velocity);
  if (has_gravity_) {
    // Gravity's in-plane pull along gravity_direction: tau_g = -dV/dtheta,
    // sin(theta1 + theta2 - phi) by angle addition from the two angles' trig.
    const Real sin_outer = pose.base.sin * elbow.cos + pose.base.cos * elbow.sin;
    const Real outer = effects_.gravity(1) * sin_outer;
    rhs += Vec2(-effects_.gravity(0) * pose.base.sin - outer, -outer);
  }
  // Sliding friction opposes the motion (or, at the instant a joint breaks
  // away, the torque that moves it), in the direction the substep began
  // with: a direction taken at each stage flips within the substep where the
  // velocity nears zero, and RK4 then holds the joint creeping at a small
  // speed for good (1e-5 rad/s) instead of letting it stop. A stuck joint's
  // friction is whatever holds it, and its acceleration zero.
  for (int j = 0; j < 2; ++j) {
    if (!stiction_.stuck(j)) {
      rhs(j) -= effects_.coulomb(j) * sign(sliding(j) != 0.0 ? sliding(j) : rhs(j));
    }
  }
  Stage s{Vec2::Zero(), Vec2::Zero()};
  if (!stiction_.stuck(0) && !stiction_.stuck(1)) {
    const Real det = m(0, 0) * m(1, 1) - m(0, 1) * m(1, 0);
    s.acceleration = Vec2(m(1, 1) * rhs(0) - m(0, 1) * rhs(1), m(0, 0) * rhs(1) - m(1, 0) * rhs(0)) / det;
  } else if (stiction_.stuck(0) != stiction_.stuck(1)) {
    const int free = stiction_.stuck(0) ? 1 : 0;
    const int held = 1 - free;
    s.acceleration(free) = rhs(free) / m(free, free);
    s.hold(held) = rhs(held) - m(held, free) * s.acceleration(free);
  } else {
    s.hold = rhs;
  }
  return s;
}

void PhysicalPlant::substep(Real h, const Vec2& input, const Trig& trig) noexcept {
  const ActuatorLine<2>::Substep d = actuator_.over(input, h);
  const Vec2 p = state_.head<2>();
  const Vec2 v1 = state_.tail<2>();
  const Pose start = trig.at(p);
  stiction_.unstick_what_slips(effects_.coulomb, [&] { return stage(start, v1, v1, d.start).hold; });
  // Classical RK4 on (position, velocity).
  const Vec2 a1 = stage(start, v1, v1, d.start).acceleration;
  const Vec2 v2 = v1 + 0.5 * h * a1;
  const Vec2 a2 = stage(trig.at(p + 0.5 * h * v1), v2, v1, d.middle).acceleration;
  const Vec2 v3 = v1 + 0.5 * h * a2;
  const Vec2 a3 = stage(trig.at(p + 0.5 * h * v2), v3, v1, d.middle).acceleration;
  const Vec2 v4 = v1 + h * a3;
  const Vec2 a4 = stage(trig.at(p + h * v3), v4, v1, d.end).acceleration;
  state_.head<2>() = p + (h / 6.0) * (v1 + 2.0 * v2 + 2.0 * v3 + v4);
  Vec2 v = v1 + (h / 6.0) * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
  applied_sum_ += d.integral;
  stiction_.stop_where_velocity_crosses_zero(effects_.coulomb, v1, v);
  state_.tail<2>() = v;
}

void PhysicalPlant::set_gravity(const Vec2& gravity) noexcept {
  if (!gravity.allFinite() || gravity == effects_.gravity) return;
  if (ideal_only_) {
    state_ = ideal_.state();
    start_time_ = ideal_.time();
    period_ = 0;
    ideal_only_ = false;
  }
  effects_.gravity = gravity;
  has_gravity_ = !gravity.isZero(0.0);
}

Vec2 PhysicalPlant::acceleration(const Vec4& state, const Vec2& tau) const noexcept {
  if (ideal_only_) return ideal_.acceleration(state, tau);
  const Vec2 delivered = actuator_.limited(tau, ideal_.fault_gains());
  return stage(trig_from(state.head<2>()).at(state.head<2>()), state.tail<2>(), state.tail<2>(), delivered).acceleration;
}

ANMPC_NAMESPACE_END
