// The flow of decision of the control input (Fig. 6, docs/design.md §7): ANMPC, the
// excitation fallback (19), (20) when tracking is lost, and the safe stop.
#pragma once

#include <cstdint>

#include "anmpc/controller_config.hpp"
#include "anmpc/precision.hpp"

ANMPC_NAMESPACE_BEGIN

enum class Mode : std::uint8_t { anmpc, excitation, safe_stop };
// Each enum's names, in its order, as Python, the logs and the tables show them.
constexpr const char* mode_names[] = {"ANMPC", "EXCITATION", "SAFE_STOP"};

// Why the controller is in SAFE_STOP.
enum class StopReason : std::uint8_t {
  none,
  actuator_fault,
  non_finite_measurement,
  angle_out_of_range,  // |theta| > 1e3 rad
  non_finite_desired,
  time_not_advancing,  // non-finite, or not after the previous step's
  non_finite_torque,
  wrong_step,  // step() on a config with exact differentiation, or step_exact() on a backward one
  invalid_config,  // built from an invalid config or estimate (builds without exceptions)
  inactive,        // configured but not (or no longer) activated: Controller::activate starts it
  tracking_lost,   // the error passed trip_error (or trip_velocity), with on_lost_tracking = stop
  desired_beyond_limits,     // a desired angle outside [theta_min, theta_max]: followed clipped, then stopped
  angle_beyond_limits,       // a measured angle outside [theta_min, theta_max]
  excitation_beyond_limits,  // excitation would leave the position or velocity limits
};
constexpr const char* stop_reason_names[] = {
    "none", "actuator_fault", "non_finite_measurement", "angle_out_of_range",
    "non_finite_desired", "time_not_advancing", "non_finite_torque", "wrong_step",
    "invalid_config", "inactive", "tracking_lost", "desired_beyond_limits",
    "angle_beyond_limits", "excitation_beyond_limits"};

// Where each joint is in a safe stop (docs/design.md §7, "Stops"): braking
// along the stop path, holding its pose (StopCategory::hold), or with its
// torque off (a torque_off stop, a controlled stop at rest, a flagged joint).
enum class StopPhase : std::uint8_t { none, braking, holding, off };
constexpr const char* stop_phase_names[] = {"none", "braking", "holding", "off"};

class Supervisor {
 public:
  // `estimates_needed`: the estimates an excitation waits for (its chain's
  // estimates_needed(), counted from the excitation's start), with its time.
  Supervisor(const ControllerConfig& config, int estimates_needed) noexcept;

  void reset() noexcept;

  // Chooses the mode of this step. `estimates_produced` counts, since reset,
  // the steps in which both estimators produced an estimate.
  // `fault_stop`: a flagged fault that stops the arm. `fault_flagged`: a joint
  // is flagged but the arm goes on (a partial fault is compensated); then
  // lost tracking stops the arm instead of exciting it: excitation needs both
  // joints' estimators, and would drive the arm on a joint it cannot trust.
  Mode update(Real t, const Vec2& error, const Vec2& velocity, bool fault_stop,
              bool fault_flagged, std::int64_t estimates_produced) noexcept;

  // Latches SAFE_STOP (bad input); only reset() leaves it.
  void stop(StopReason reason) noexcept;
  // SAFE_STOP because the host stopped the controller (reason inactive,
  // whatever stopped it before); only reset() leaves it.
  void deactivate() noexcept;

  Vec2 excitation_torque(Real t) const noexcept;
  Mode mode() const noexcept { return mode_; }
  StopReason reason() const noexcept { return reason_; }

 private:
  bool tracking_lost(const Vec2& error, const Vec2& velocity) const noexcept;

  Real trip_error_;
  Real trip_velocity_;
  Real duration_;
  int estimates_needed_;
  Vec2 amplitude_;
  Real frequency_;
  bool stop_when_lost_;

  Mode mode_ = Mode::anmpc;
  StopReason reason_ = StopReason::none;
  bool trip_armed_ = true;
  Real excitation_start_ = 0.0;
  std::int64_t estimates_at_start_ = 0;
};

ANMPC_NAMESPACE_END
