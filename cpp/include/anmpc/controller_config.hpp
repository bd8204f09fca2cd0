// Every parameter of the controller (docs/design.md §2-§8, Table III), with its default.
#pragma once

#include <limits>

#include "anmpc/mode_filter.hpp"
#include "anmpc/momentum_estimator.hpp"
#include "anmpc/precision.hpp"
#include "anmpc/reference.hpp"
#include "anmpc/residual_detector.hpp"
#include "anmpc/types.hpp"
#include "anmpc/validation.hpp"

ANMPC_NAMESPACE_BEGIN

// Each enum is followed by its names, in its order, as Python and the scenario files spell them.
enum class Differentiation { backward, exact };
constexpr const char* differentiation_names[] = {"backward", "exact"};
// Which torque is paired with regressor row j (docs/design.md §5).
enum class Pairing { average, lag1 };
constexpr const char* pairing_names[] = {"average", "lag1"};
enum class OnFault { stop_all, stop_faulted };
constexpr const char* on_fault_names[] = {"stop_all", "stop_faulted"};
// The two estimation and detection chains (docs/design.md): the paper's
// (backward differences, window solve, mode filter, V test) and the momentum
// chain (kinematic filter, momentum regressor, residual test).
enum class Estimator { paper, momentum };
constexpr const char* estimator_names[] = {"paper", "momentum"};
enum class Detector { paper, residual };
constexpr const char* detector_names[] = {"paper", "residual"};
// What a partial fault (residual detector) leads to.
enum class OnPartial { compensate, stop };
constexpr const char* on_partial_names[] = {"compensate", "stop"};

struct ControllerConfig {
  static constexpr Real unbounded = std::numeric_limits<Real>::infinity();

  Real dt = 1e-3;
  int horizon = 10;  // H, in control periods; 1 is the paper's (unstable) law
  Vec2 t_max{10.0, 10.0};
  Vec2 t_min{0.0, 0.0};
  Vec2 beta{0.1, 0.1};
  Sigmoid sigmoid = Sigmoid::bipolar;
  Differentiation differentiation = Differentiation::backward;

  Pairing pairing = Pairing::average;
  Real tau_min = 1e-9;   // skip a window whose torques are all below this
  Real cond_max = 1e18;  // skip a window whose Hadamard proxy of cond() exceeds this
  ModeFilterConfig mode_filter{};

  Vec2 v_threshold{1.0, 0.5};
  int confirm_steps = 1;
  OnFault on_fault = OnFault::stop_all;

  Real trip_error = 0.5;           // rad; any |eps_i| above it starts excitation
  Real trip_velocity = unbounded;  // rad/s; off by default
  Vec2 excitation_amplitude{10.0, 6.0};
  Real excitation_frequency = 5.0;  // rad/s: tau_i = -A_i sin(w t)
  Real excitation_duration = 1.0;   // s

  Vec2 tau_max{unbounded, unbounded};  // per-joint saturation; unbounded = none

  // s; > 0: while the desired path is still, the law's horizon is this long
  // instead of horizon * dt. 0 (the paper's law) keeps one horizon.
  Real hold_horizon = 0.0;

  Estimator estimator = Estimator::paper;
  Detector detector = Detector::paper;
  OnPartial on_partial = OnPartial::compensate;
  MomentumConfig momentum{};
  ResidualConfig residual{};

  Real horizon_time() const noexcept { return horizon * dt; }
};

// The momentum chain: the momentum estimator with the residual detector, for
// real encoders, and a softer hold at standstill; every other setting at its
// default. Python's ControllerConfig.momentum_chain() makes the same.
ControllerConfig momentum_chain_config() noexcept;

// The first rule the config breaks, if any.
Issue check(const ControllerConfig& config) noexcept;

ANMPC_NAMESPACE_END
