// The controller's safe stop (docs/design.md §7, "Stops"): which joints stop
// powered, the path they brake along, and when a controlled stop's torque
// goes off.
#include <cmath>
#include <limits>

#include "anmpc/controller.hpp"

ANMPC_NAMESPACE_BEGIN

namespace {

// rad/s: a braked joint whose path is still and whose speed is below this is at rest.
constexpr Real rest_speed = 0.02;
// s: how long the whole arm must stay at rest before a braked joint's phase moves on.
constexpr Real rest_hold = 0.2;
// s: how long after its path comes to rest a braked joint may wait for the
// arm to settle before its phase moves on regardless (a controlled stop's
// torque goes off).
constexpr Real settle_limit = 2.0;

// Reasons whose step had a trusted measurement, which a powered stop brakes by.
bool measurement_trusted(StopReason reason) noexcept {
  switch (reason) {
    case StopReason::actuator_fault:
    case StopReason::tracking_lost:
    case StopReason::non_finite_desired:
    case StopReason::desired_beyond_limits:
    case StopReason::angle_beyond_limits:
    case StopReason::excitation_beyond_limits:
      return true;
    default:
      return false;
  }
}

}  // namespace

void Controller::begin_stop(Real t) noexcept {
  // stop_faulted keeps the healthy joint's actuator on: it comes to rest and
  // holds the pose instead of tracking a path the limp link makes impossible.
  const bool faulted_only = supervisor_.reason() == StopReason::actuator_fault &&
                            config_.on_fault == OnFault::stop_faulted;
  stop_category_ = faulted_only ? StopCategory::hold : config_.stop;
  const bool powered = stop_category_ != StopCategory::torque_off && measurement_trusted(supervisor_.reason());
  for (int i = 0; i < 2; ++i) {
    info_.stop_phase[static_cast<std::size_t>(i)] = powered && !joint_off(i) ? StopPhase::braking : StopPhase::off;
  }
  stop_path_.start(t, measurement_.theta, measurement_.velocity, config_.stop_deceleration);
  last_moving_ = t;
}

void Controller::settle_stop(Real t) noexcept {
  // The whole arm: a joint let go while a limp link still swings would be
  // pushed on by its coupling.
  if (measurement_.velocity.cwiseAbs().maxCoeff() > rest_speed) last_moving_ = t;
  const bool arm_still = t - last_moving_ >= rest_hold;
  for (int i = 0; i < 2; ++i) {
    StopPhase& phase = info_.stop_phase[static_cast<std::size_t>(i)];
    if (phase != StopPhase::braking) continue;
    const Real rest = stop_path_.rest_time(i);
    const bool at_rest = t >= rest && arm_still;
    if (at_rest || t >= rest + settle_limit) {
      phase = stop_category_ == StopCategory::hold ? StopPhase::holding : StopPhase::off;
    }
  }
}

bool Controller::powered_stop() const noexcept {
  for (const StopPhase phase : info_.stop_phase) {
    if (phase == StopPhase::braking || phase == StopPhase::holding) return true;
  }
  return false;
}

void Controller::end_powered_stop() noexcept {
  info_.stop_phase = {StopPhase::off, StopPhase::off};
}

Vec2 Controller::stop_torque(Real t, const ElbowAngle& elbow) noexcept {
  if (!stop_begun()) begin_stop(t);
  settle_stop(t);
  const bool off0 = info_.stop_phase[0] == StopPhase::off;
  const bool off1 = info_.stop_phase[1] == StopPhase::off;
  if (off0 && off1) {
    info_.reference.setConstant(std::numeric_limits<Real>::quiet_NaN());
    return Vec2::Zero();
  }
  const Vec2 desired = stop_path_.at(t, limits());
  info_.reference = desired;
  const int free_joint = off0 ? 0 : (off1 ? 1 : -1);
  Vec2 torque = law_torque(desired, stop_path_.at(t + config_.horizon_time(), limits()), elbow, free_joint, false);
  if (free_joint >= 0) torque(free_joint) = 0.0;
  return torque;
}

ANMPC_NAMESPACE_END
