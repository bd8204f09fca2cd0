// Every parameter of the controller (SPEC.md §2-§8, Table III), with its default.
#pragma once

#include <limits>
#include <string>

#include "anmpc/mode_filter.hpp"
#include "anmpc/reference.hpp"
#include "anmpc/types.hpp"

namespace anmpc {

enum class Differentiation { backward, exact };
// Which torque is paired with regressor row j (SPEC.md §5).
enum class Pairing { average, lag1 };
enum class OnFault { stop_all, stop_faulted };

struct ControllerConfig {
  static constexpr double unbounded = std::numeric_limits<double>::infinity();

  double dt = 1e-3;
  int horizon = 10;  // H, in control periods; 1 is the paper's (unstable) law
  Vec2 t_max{10.0, 10.0};
  Vec2 t_min{0.0, 0.0};
  Vec2 beta{0.1, 0.1};
  Sigmoid sigmoid = Sigmoid::bipolar;
  Differentiation differentiation = Differentiation::backward;

  Pairing pairing = Pairing::average;
  double tau_min = 1e-9;   // skip a window whose torques are all below this
  double cond_max = 1e18;  // skip a window whose Hadamard proxy of cond() exceeds this
  ModeFilterConfig mode_filter{};

  Vec2 v_threshold{1.0, 0.5};
  int confirm_steps = 1;
  OnFault on_fault = OnFault::stop_all;

  double trip_error = 0.5;           // rad; any |eps_i| above it starts excitation
  double trip_velocity = unbounded;  // rad/s; off by default
  Vec2 excitation_amplitude{10.0, 6.0};
  double excitation_frequency = 5.0;  // rad/s: tau_i = -A_i sin(w t)
  double excitation_duration = 1.0;   // s

  Vec2 tau_max{unbounded, unbounded};  // per-joint saturation; unbounded = none

  double horizon_time() const noexcept { return horizon * dt; }
};

// Empty when valid; otherwise "field: rule (got value)".
std::string validation_error(const ControllerConfig& config);

}  // namespace anmpc
