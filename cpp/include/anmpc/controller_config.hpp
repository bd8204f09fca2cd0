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
// A flagged joint's torque goes off either way; stop_all stops the other
// joints as `stop` says, stop_faulted brings them to rest and holds the pose.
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
// What lost tracking (trip_error, trip_velocity) does: the paper's excitation
// fallback, (19) and (20), or a safe stop (reason tracking_lost), which an arm
// whose model lacks what drives it off the path needs: excitation then only
// drives it further, at full amplitude, for as long as it runs.
enum class OnLostTracking { excite, stop };
constexpr const char* on_lost_tracking_names[] = {"excite", "stop"};
// How a safe stop stops the joints whose actuator still works, in IEC
// 60204-1's terms (docs/design.md §7, "Stops"): torque_off is category 0 (the
// paper's: the arm coasts), controlled category 1 (to rest at a bounded
// deceleration, then torque off) and hold category 2 (to rest, then the pose
// is held). A stop whose measurement cannot be trusted is always torque_off.
enum class StopCategory { torque_off, controlled, hold };
constexpr const char* stop_category_names[] = {"torque_off", "controlled", "hold"};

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
  OnLostTracking on_lost_tracking = OnLostTracking::excite;

  Vec2 tau_max{unbounded, unbounded};  // per-joint saturation; unbounded = none
  // Joint limits, rad and rad/s (docs/design.md §7, "Limits"): the law
  // follows the desired path clipped to [theta_min, theta_max] and moving no
  // faster than velocity_max; unbounded = none.
  Vec2 theta_min{-unbounded, -unbounded};
  Vec2 theta_max{unbounded, unbounded};
  Vec2 velocity_max{unbounded, unbounded};
  StopCategory stop = StopCategory::torque_off;
  Real stop_deceleration = 40.0;  // rad/s^2: a powered stop's deceleration to rest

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

// Every setting as Python, scenario files and validation messages name it,
// with where it lives in ControllerConfig: X(name, member). Python's
// ControllerConfig has these fields in this order (a test holds it to that),
// and the bindings' properties are made from this list.
#define ANMPC_CONFIG_FIELDS(X)                                  \
  X(dt, dt)                                                     \
  X(horizon, horizon)                                           \
  X(t_max, t_max)                                               \
  X(t_min, t_min)                                               \
  X(beta, beta)                                                 \
  X(sigmoid, sigmoid)                                           \
  X(differentiation, differentiation)                           \
  X(pairing, pairing)                                           \
  X(tau_min, tau_min)                                           \
  X(cond_max, cond_max)                                         \
  X(window, mode_filter.window)                                 \
  X(min_fill, mode_filter.min_fill)                             \
  X(mode_trim, mode_filter.trim)                                \
  X(mode_bins, mode_filter.bins)                                \
  X(mode_levels, mode_filter.levels)                            \
  X(mode_stride, mode_filter.stride)                            \
  X(mode_method, mode_filter.method)                            \
  X(v_threshold, v_threshold)                                   \
  X(confirm_steps, confirm_steps)                               \
  X(on_fault, on_fault)                                         \
  X(trip_error, trip_error)                                     \
  X(trip_velocity, trip_velocity)                               \
  X(excitation_amplitude, excitation_amplitude)                 \
  X(excitation_frequency, excitation_frequency)                 \
  X(excitation_duration, excitation_duration)                   \
  X(on_lost_tracking, on_lost_tracking)                         \
  X(tau_max, tau_max)                                           \
  X(theta_min, theta_min)                                       \
  X(theta_max, theta_max)                                       \
  X(velocity_max, velocity_max)                                 \
  X(stop, stop)                                                 \
  X(stop_deceleration, stop_deceleration)                       \
  X(hold_horizon, hold_horizon)                                 \
  X(estimator, estimator)                                       \
  X(detector, detector)                                         \
  X(on_partial, on_partial)                                     \
  X(velocity_bandwidth, momentum.velocity_bandwidth)            \
  X(momentum_span, momentum.span)                               \
  X(momentum_block, momentum.block)                             \
  X(momentum_memory, momentum.memory)                           \
  X(momentum_min_pivot, momentum.min_pivot)                     \
  X(max_relative_error, momentum.max_relative_error)            \
  X(momentum_min_speed, momentum.min_speed)                     \
  X(momentum_min_rows, momentum.min_rows)                       \
  X(change_window, momentum.change_window)                      \
  X(change_threshold, momentum.change_threshold)                \
  X(change_floor, momentum.change_floor)                        \
  X(change_ratio, momentum.change_ratio)                        \
  X(change_history, momentum.change_history)                    \
  X(momentum_prior, momentum.prior)                             \
  X(momentum_armature_sd, momentum.armature_sd)                 \
  X(residual_bandwidth, residual.bandwidth)                     \
  X(residual_window, residual.window)                           \
  X(confirm_time, residual.confirm_time)                        \
  X(partial_threshold, residual.partial_threshold)              \
  X(total_threshold, residual.total_threshold)                  \
  X(residual_min_torque, residual.min_torque)                   \
  X(residual_noise, residual.noise)                             \
  X(noise_time, residual.noise_time)                            \
  X(model_error, residual.model_error)                          \
  X(residual_significance, residual.significance)               \
  X(residual_explained, residual.explained)                     \
  X(residual_quiet, residual.quiet)                             \
  X(payload_margin, residual.payload_margin)                    \
  X(friction_width, residual.friction_width)                    \
  X(refine_time, residual.refine_time)                          \
  X(refit_wait, residual.refit_wait)                            \
  X(ratio_agreement, residual.ratio_agreement)

// The momentum chain: the momentum estimator with the residual detector, for
// real encoders, and a softer hold at standstill; every other setting at its
// default. Python's ControllerConfig.momentum_chain() makes the same.
ControllerConfig momentum_chain_config() noexcept;

// The first rule the config breaks, if any.
Issue check(const ControllerConfig& config) noexcept;

ANMPC_NAMESPACE_END
