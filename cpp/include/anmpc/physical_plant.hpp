// The simulated arm with what a real arm has and the controller's model does
// not (docs/design.md §1, "A real arm's effects"): Coulomb friction with
// stiction, rotor inertia (armature), gravity of a tilted base, a first-order
// actuator lag, a whole-period delay of the command, torque noise and an
// actuator torque limit. With no effect it is exactly Plant, which it then
// steps. Host builds only (the microcontroller images keep Plant).
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#include "anmpc/actuator_line.hpp"
#include "anmpc/arm_model.hpp"
#include "anmpc/plant.hpp"
#include "anmpc/precision.hpp"
#include "anmpc/validation.hpp"

ANMPC_NAMESPACE_BEGIN

struct PlantEffects {
  static constexpr int max_torque_delay = ActuatorLine<2>::max_delay;  // periods
  static constexpr Real unbounded = std::numeric_limits<Real>::infinity();

  Vec2 coulomb = Vec2::Zero();   // N m per joint: sliding friction, and the most it holds at rest
  Vec2 armature = Vec2::Zero();  // kg m^2 per joint, on M11 and M22
  Vec2 gravity = Vec2::Zero();   // N m, (G1, G2) of a tilted base
  Real gravity_direction = 0.0;  // rad from the x axis (theta1 = 0), of gravity's in-plane pull
  Real actuator_lag = 0.0;       // s, first-order lag from command to delivered torque
  int torque_delay = 0;          // periods: the command computed at k acts over period k + delay
  Real torque_noise = 0.0;       // N m, Gaussian, drawn per period and joint and held
  Vec2 torque_limit{unbounded, unbounded};  // N m per joint: the actuator saturates
  std::uint64_t seed = 0;        // of the noise (a stream of its own, apart from an encoder's)

  // True when it is the ideal plant: Plant exactly.
  bool none() const noexcept;
};

// The first rule the effects break, if any, named as Python names them.
Issue check(const PlantEffects& effects) noexcept;

class PhysicalPlant {
 public:
  // Throws std::invalid_argument naming the field (host builds).
  PhysicalPlant(const ArmParams& params, Real dt, int substeps = 4, const PlantEffects& effects = {});

  void reset(const Vec4& state, Real time = 0.0);
  // One control period under the command `tau`, as the actuators deliver it.
  const Vec4& step(const Vec2& tau) noexcept;
  void set_params(const ArmParams& params) { ideal_.set_params(params); }
  void set_fault_gains(const Vec2& gains) { ideal_.set_fault_gains(gains); }
  // The gravity (G1, G2) of effects().gravity_direction from now on (a
  // payload's weight); an ideal plant leaves Plant's path for good.
  void set_gravity(const Vec2& gravity) noexcept;

  // The joints' acceleration with the torque `delivered` at the joints (after
  // the actuator), in the plant's state now (its stiction included).
  Vec2 acceleration(const Vec4& state, const Vec2& delivered) const noexcept;

  const Vec4& state() const noexcept { return ideal_only_ ? ideal_.state() : state_; }
  Real time() const noexcept {
    return ideal_only_ ? ideal_.time() : start_time_ + static_cast<Real>(period_) * ideal_.dt();
  }
  const ArmParams& params() const noexcept { return ideal_.params(); }
  const Vec2& fault_gains() const noexcept { return ideal_.fault_gains(); }
  Real dt() const noexcept { return ideal_.dt(); }
  int substeps() const noexcept { return ideal_.substeps(); }
  const PlantEffects& effects() const noexcept { return effects_; }
  // The torque the joints received over the last period, its mean (after the
  // delay, noise, limit, fault gain and lag).
  const Vec2& applied_torque() const noexcept { return applied_; }

 private:
  using Stage = Stiction<2>::Stage;
  struct Pose {
    ElbowAngle elbow;  // theta2
    ElbowAngle base;   // theta1 - gravity_direction
  };
  // The trig of positions near `origin`, from that of origin itself.
  struct Trig {
    ElbowShift elbow, base;
    Vec2 origin;
    Real direction;
    Pose at(const Vec2& position) const noexcept {
      const Vec2 shift = position - origin;
      return Pose{near(elbow, shift(1), position(1)), near(base, shift(0), position(0) - direction)};
    }
    static ElbowAngle near(const ElbowShift& from, Real delta, Real absolute) noexcept {
      return std::fabs(delta) <= ElbowShift::max_shift ? from.at(delta) : ElbowAngle(absolute);
    }
  };
  Trig trig_from(const Vec2& position) const noexcept;
  // `sliding`: the velocity whose direction Coulomb friction opposes (the
  // substep's first, held over its stages).
  Stage stage(const Pose& pose, const Vec2& velocity, const Vec2& sliding, const Vec2& delivered) const noexcept;
  void substep(Real h, const Vec2& input, const Trig& trig) noexcept;

  Plant ideal_;  // the parameters and gains; and the whole plant when there is no effect
  PlantEffects effects_;
  bool ideal_only_;  // effects_.none(), decided once
  bool has_gravity_;
  ActuatorLine<2> actuator_;
  Stiction<2> stiction_;
  Vec4 state_ = Vec4::Zero();
  Vec2 applied_ = Vec2::Zero();
  Vec2 applied_sum_ = Vec2::Zero();
  Real start_time_ = 0.0;
  std::int64_t period_ = 0;  // time from a period count, so it does not drift
};

ANMPC_NAMESPACE_END
