#include "anmpc/supervisor.hpp"

#include <cmath>

ANMPC_NAMESPACE_BEGIN

Supervisor::Supervisor(const ControllerConfig& c, int estimates_needed) noexcept
    : trip_error_(c.trip_error),
      trip_velocity_(c.trip_velocity),
      duration_(c.excitation_duration),
      estimates_needed_(estimates_needed),
      amplitude_(c.excitation_amplitude),
      frequency_(c.excitation_frequency),
      stop_when_lost_(c.on_lost_tracking == OnLostTracking::stop) {}

void Supervisor::reset() noexcept {
  mode_ = Mode::anmpc;
  reason_ = StopReason::none;
  trip_armed_ = true;
  excitation_start_ = 0.0;
  estimates_at_start_ = 0;
}

void Supervisor::stop(StopReason reason) noexcept {
  if (mode_ == Mode::safe_stop) return;  // keep the first reason
  mode_ = Mode::safe_stop;
  reason_ = reason;
}

void Supervisor::deactivate() noexcept {
  mode_ = Mode::safe_stop;
  reason_ = StopReason::inactive;
}

bool Supervisor::tracking_lost(const Vec2& error, const Vec2& velocity) const noexcept {
  return error.cwiseAbs().maxCoeff() > trip_error_ ||
         velocity.cwiseAbs().maxCoeff() > trip_velocity_;
}

Mode Supervisor::update(Real t, const Vec2& error, const Vec2& velocity, bool fault_stop,
                        bool fault_flagged, std::int64_t estimates_produced) noexcept {
  if (mode_ == Mode::safe_stop) return mode_;
  if (fault_stop) {
    stop(StopReason::actuator_fault);
    return mode_;
  }
  const bool lost = tracking_lost(error, velocity);
  if (mode_ == Mode::excitation) {
    // Leave on time and data, not on tracking error: the excitation itself
    // drives the arm away from the desired path.
    const bool long_enough = t - excitation_start_ >= duration_;
    const bool enough_data = estimates_produced - estimates_at_start_ >= estimates_needed_;
    if (long_enough && enough_data) {
      mode_ = Mode::anmpc;
      // ANMPC starts far from the path; the trip re-arms once it is back.
      trip_armed_ = false;
    }
    return mode_;
  }
  if (!lost) trip_armed_ = true;
  if (lost && (fault_flagged || stop_when_lost_)) {
    stop(fault_flagged ? StopReason::actuator_fault : StopReason::tracking_lost);
    return mode_;
  }
  if (lost && trip_armed_) {
    mode_ = Mode::excitation;
    excitation_start_ = t;
    estimates_at_start_ = estimates_produced;
  }
  return mode_;
}

Vec2 Supervisor::excitation_torque(Real t) const noexcept {
  return -amplitude_ * std::sin(frequency_ * t);
}

ANMPC_NAMESPACE_END
