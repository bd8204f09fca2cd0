#include "anmpc/physical_plant.hpp"

#include <algorithm>
#include <cmath>

#include "anmpc/encoder.hpp"

ANMPC_NAMESPACE_BEGIN

namespace {

constexpr std::uint64_t plant_stream = std::uint64_t{1} << 63;  // the noise counters' top bit


Real sign(Real x) noexcept { return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0); }

}  // namespace

// The lag's decay over half and a whole substep h, and its mean over the
// substep, (lag / h)(1 - e^(-h / lag)) times h: constants of the plant.
PhysicalPlant::LagFactors PhysicalPlant::lag_over(Real lag, Real h) noexcept {
  if (!(lag > 0.0)) return LagFactors{0.0, 0.0, 0.0};
  const Real half = std::exp(-0.5 * h / lag);
  return LagFactors{half, half * half, lag * -std::expm1(-h / lag)};
}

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
      lag_(lag_over(effects_.actuator_lag, ideal_.dt() / ideal_.substeps())) {}

void PhysicalPlant::reset(const Vec4& state, Real time) {
  ideal_.reset(state, time);
  state_ = ideal_.state();
  delivered_.setZero();
  applied_.setZero();
  std::fill_n(commands_.begin(), effects_.torque_delay + 1, Vec2::Zero());
  // A joint at rest starts held by its friction, until a torque breaks it away.
  for (int j = 0; j < 2; ++j) stuck_[static_cast<std::size_t>(j)] = effects_.coulomb(j) > 0.0 && state_(2 + j) == 0.0;
  start_time_ = time;
  period_ = 0;
}

const Vec4& PhysicalPlant::step(const Vec2& tau) noexcept {
  if (ideal_only_) {
    applied_ = ideal_.fault_gains().cwiseProduct(tau);
    return ideal_.step(tau);
  }
  const Vec2 input = actuator_input(tau);
  const Real h = ideal_.dt() / ideal_.substeps();
  // One sincos per angle a period: the stages' angles lie within a few mrad
  // of the period's first, and angle addition gives their trig (as Plant does).
  const Trig trig = trig_from(state_.head<2>());
  applied_sum_.setZero();
  for (int i = 0; i < ideal_.substeps(); ++i) substep(h, input, trig);
  applied_ = effects_.actuator_lag > 0.0 ? Vec2(applied_sum_ / ideal_.dt()) : input;
  ++period_;
  return state_;
}

Vec2 PhysicalPlant::actuator_input(const Vec2& tau) noexcept {
  Vec2 command = tau;
  if (const int d = effects_.torque_delay; d > 0) {
    const auto slots = static_cast<std::int64_t>(d + 1);
    commands_[static_cast<std::size_t>(period_ % slots)] = tau;
    command = commands_[static_cast<std::size_t>((period_ + 1) % slots)];  // the command of period k - d
  }
  if (effects_.torque_noise > 0.0) {
    command += effects_.torque_noise * standard_normal_pair(effects_.seed, static_cast<std::uint64_t>(period_) | plant_stream);
  }
  command = command.cwiseMax(-effects_.torque_limit).cwiseMin(effects_.torque_limit);
  return ideal_.fault_gains().cwiseProduct(command);
}

PhysicalPlant::Trig PhysicalPlant::trig_from(const Vec2& position) const noexcept {
  const Real phi = effects_.gravity_direction;
  return Trig{ElbowShift(ElbowAngle(position(1))), ElbowShift(ElbowAngle(position(0) - phi)), position, phi};
}

PhysicalPlant::Stage PhysicalPlant::stage(const Pose& pose, const Vec2& velocity,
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
  // away, the torque that moves it); a stuck joint's friction is whatever
  // holds it, and its acceleration zero.
  for (int j = 0; j < 2; ++j) {
    if (!stuck_[static_cast<std::size_t>(j)]) {
      rhs(j) -= effects_.coulomb(j) * sign(velocity(j) != 0.0 ? velocity(j) : rhs(j));
    }
  }
  Stage s{Vec2::Zero(), Vec2::Zero()};
  if (!stuck_[0] && !stuck_[1]) {
    const Real det = m(0, 0) * m(1, 1) - m(0, 1) * m(1, 0);
    s.acceleration = Vec2(m(1, 1) * rhs(0) - m(0, 1) * rhs(1), m(0, 0) * rhs(1) - m(1, 0) * rhs(0)) / det;
  } else if (stuck_[0] != stuck_[1]) {
    const int free = stuck_[0] ? 1 : 0;
    const int held = 1 - free;
    s.acceleration(free) = rhs(free) / m(free, free);
    s.hold(held) = rhs(held) - m(held, free) * s.acceleration(free);
  } else {
    s.hold = rhs;
  }
  return s;
}

void PhysicalPlant::unstick_what_slips(const Pose& pose, const Vec2& delivered) noexcept {
  // Twice: a joint that breaks away changes what holds the other.
  for (int pass = 0; pass < 2 && (stuck_[0] || stuck_[1]); ++pass) {
    const Stage s = stage(pose, state_.tail<2>(), delivered);
    for (int j = 0; j < 2; ++j) {
      if (stuck_[static_cast<std::size_t>(j)] && std::fabs(s.hold(j)) > effects_.coulomb(j)) {
        stuck_[static_cast<std::size_t>(j)] = false;
      }
    }
  }
}

void PhysicalPlant::substep(Real h, const Vec2& input, const Trig& trig) noexcept {
  // The lag is linear under the held input, so it is solved exactly, d(s) =
  // u + (d0 - u) e^(-s / lag), at RK4's stage times: an explicit step would
  // be unstable for a lag under about h / 2.8, and a real actuator's can be.
  const Vec2 gap = effects_.actuator_lag > 0.0 ? Vec2(delivered_ - input) : Vec2::Zero();
  const Vec2 d1 = input + gap, d2 = input + lag_.half * gap, d4 = input + lag_.whole * gap;
  const Vec2 p = state_.head<2>();
  const Vec2 v1 = state_.tail<2>();
  const Pose start = trig.at(p);
  unstick_what_slips(start, d1);
  // Classical RK4 on (position, velocity).
  const Vec2 a1 = stage(start, v1, d1).acceleration;
  const Vec2 v2 = v1 + 0.5 * h * a1;
  const Vec2 a2 = stage(trig.at(p + 0.5 * h * v1), v2, d2).acceleration;
  const Vec2 v3 = v1 + 0.5 * h * a2;
  const Vec2 a3 = stage(trig.at(p + 0.5 * h * v2), v3, d2).acceleration;
  const Vec2 v4 = v1 + h * a3;
  const Vec2 a4 = stage(trig.at(p + h * v3), v4, d4).acceleration;
  state_.head<2>() = p + (h / 6.0) * (v1 + 2.0 * v2 + 2.0 * v3 + v4);
  Vec2 v = v1 + (h / 6.0) * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
  // The substep's mean delivered torque, exactly: u + (d0 - u) (lag / h) (1 - e^(-h / lag)).
  applied_sum_ += h * input + lag_.mean * gap;
  delivered_ = d4;
  // A sliding joint whose velocity passed through zero comes to rest there,
  // held by friction until the torque on it exceeds its friction again.
  for (int j = 0; j < 2; ++j) {
    if (effects_.coulomb(j) > 0.0 && v1(j) != 0.0 && v1(j) * v(j) <= 0.0) {
      v(j) = 0.0;
      stuck_[static_cast<std::size_t>(j)] = true;
    }
  }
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
  const Vec2 delivered = ideal_.fault_gains().cwiseProduct(
      tau.cwiseMax(-effects_.torque_limit).cwiseMin(effects_.torque_limit));
  return stage(trig_from(state.head<2>()).at(state.head<2>()), state.tail<2>(), delivered).acceleration;
}

ANMPC_NAMESPACE_END
