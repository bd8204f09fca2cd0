// Every parameter of the controller (docs/design.md §2-§8, Table III), with its default.
#pragma once

#include <limits>

#include "anmpc/arm_model.hpp"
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
// The estimation and detection chain, chosen once (docs/design.md): the
// paper's (backward differences, window solve, mode filter, V test) or the
// momentum chain (kinematic filter, momentum regressor, residual test).
enum class ChainKind { paper, momentum };
constexpr const char* chain_kind_names[] = {"paper", "momentum"};
// How the law treats the actuator the arm's model holds (ArmModel's lag and
// delay; docs/design.md §12, "The law through the actuator"): as if the
// torque acted at once, or steering from the state predicted through the
// actuator's delay and lag.
enum class LawActuator { ignore, predict };
constexpr const char* law_actuator_names[] = {"ignore", "predict"};
// Whether this build holds the law through the actuator: the paper chain's
// microcontroller image leaves it out for flash (cmake/mcu.cmake), and there
// law_actuator = predict is refused.
#ifndef ANMPC_LAW_PREDICTION
#define ANMPC_LAW_PREDICTION 1
#endif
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

// Each member's unit and meaning: ANMPC_CONFIG_FIELDS, below.
struct ControllerConfig {
  static constexpr Real unbounded = std::numeric_limits<Real>::infinity();

  Real dt = 1e-3;
  int horizon = 10;
  Vec2 t_max{10.0, 10.0};
  Vec2 t_min{0.0, 0.0};
  Vec2 beta{0.1, 0.1};
  Sigmoid sigmoid = Sigmoid::bipolar;
  Differentiation differentiation = Differentiation::backward;

  Pairing pairing = Pairing::average;
  Real tau_min = 1e-9;
  Real cond_max = 1e18;
  ModeFilterConfig mode_filter{};

  Vec2 v_threshold{1.0, 0.5};
  int confirm_steps = 1;
  OnFault on_fault = OnFault::stop_all;

  Real trip_error = 0.5;
  Real trip_velocity = unbounded;
  Vec2 excitation_amplitude{10.0, 6.0};
  Real excitation_frequency = 5.0;
  Real excitation_duration = 1.0;
  OnLostTracking on_lost_tracking = OnLostTracking::excite;

  Vec2 tau_max{unbounded, unbounded};
  // Joint limits (docs/design.md §7, "Limits"); unbounded = none.
  Vec2 theta_min{-unbounded, -unbounded};
  Vec2 theta_max{unbounded, unbounded};
  Vec2 velocity_max{unbounded, unbounded};
  StopCategory stop = StopCategory::torque_off;
  Real stop_deceleration = 40.0;

  Real hold_horizon = 0.0;
  LawActuator law_actuator = LawActuator::ignore;

  ChainKind chain = ChainKind::paper;
  OnPartial on_partial = OnPartial::compensate;
  MomentumConfig momentum{};
  ResidualConfig residual{};

  Real horizon_time() const noexcept { return horizon * dt; }
};

// Every setting, declared here once with its name (as Python, scenario
// files and validation messages spell it), where it lives in
// ControllerConfig, its unit and one line of doc: X(name, member, unit, doc).
// Python's ControllerConfig has these fields in this order (a test holds it
// to that); the bindings' properties, the core's field docs and the
// settings page (docs/settings.md, `anmpc settings`) are made from this
// list. Types and defaults are the structs' members, the rules check()'s.
#define ANMPC_CONFIG_FIELDS(X) \
  X(dt, dt, "s", "control period Δ") \
  X(horizon, horizon, "periods", "H: the law's prediction horizon (1 is the paper's, unstable)") \
  X(t_max, t_max, "s", "the time coefficient's largest value per joint, (7)") \
  X(t_min, t_min, "s", "the time coefficient's smallest value per joint, (7)") \
  X(beta, beta, "rad", "the sigmoid's width β per joint, (7)") \
  X(sigmoid, sigmoid, "", "the sigmoid of (7): bipolar (0 at zero error) or logistic") \
  X(differentiation, differentiation, "", "velocity and acceleration: backward differences (3), (4), or measured (step_exact)") \
  X(pairing, pairing, "", "which torque a window row is paired with (docs/design.md §5)") \
  X(tau_min, tau_min, "N m", "the paper's estimator skips a window whose torques are all below this") \
  X(cond_max, cond_max, "", "the paper's estimator skips a window whose Hadamard proxy of cond() exceeds this") \
  X(mode_window, mode_filter.window, "estimates", "N: the mode filter's window") \
  X(mode_min_fill, mode_filter.min_fill, "estimates", "estimates a mode filter needs before it reports (until then its prior)") \
  X(mode_trim, mode_filter.trim, "", "quantile cut at each end of the mode filter's window") \
  X(mode_bins, mode_filter.bins, "", "bins per level of the mode's histogram") \
  X(mode_levels, mode_filter.levels, "", "levels of refinement of the mode's histogram") \
  X(mode_stride, mode_filter.stride, "estimates", "the mode is recomputed every this many estimates") \
  X(mode_method, mode_filter.method, "", "exact (the paper's refinement) or grid (incremental counts)") \
  X(v_threshold, v_threshold, "", "V_i^s: the paper's detector flags joint i when V_i exceeds it, (21)-(23)") \
  X(confirm_steps, confirm_steps, "periods", "exceedances of V_i^s in a row before a flag") \
  X(on_fault, on_fault, "", "after a flag: stop_all (the stop `stop` says) or stop_faulted (the others hold)") \
  X(trip_error, trip_error, "rad", "tracking lost when any error exceeds it") \
  X(trip_velocity, trip_velocity, "rad/s", "tracking lost when any velocity exceeds it (inf: off)") \
  X(excitation_amplitude, excitation_amplitude, "N m", "A_i of the excitation τ_i = −A_i sin ωt, (19)") \
  X(excitation_frequency, excitation_frequency, "rad/s", "ω of the excitation") \
  X(excitation_duration, excitation_duration, "s", "the excitation's least duration") \
  X(on_lost_tracking, on_lost_tracking, "", "lost tracking: excite (the paper's fallback) or stop (reason tracking_lost)") \
  X(tau_max, tau_max, "N m", "torque limit per joint (inf: none)") \
  X(theta_min, theta_min, "rad", "lower position limit per joint (−inf: none)") \
  X(theta_max, theta_max, "rad", "upper position limit per joint (inf: none)") \
  X(velocity_max, velocity_max, "rad/s", "velocity limit of the law's reference per joint (inf: none)") \
  X(stop, stop, "", "how a safe stop stops the working joints: torque_off, controlled or hold") \
  X(stop_deceleration, stop_deceleration, "rad/s²", "a powered stop's deceleration to rest") \
  X(hold_horizon, hold_horizon, "s", "the law's horizon while the desired path is still (0: one horizon)") \
  X(law_actuator, law_actuator, "", "the model's actuator in the law: ignore, or predict the state through its delay and lag") \
  X(chain, chain, "", "the estimation and detection chain: paper or momentum (the real-sensor chain)") \
  X(on_partial, on_partial, "", "a partial fault (residual detector): compensate (τ / ĥ) or stop") \
  X(momentum_velocity_bandwidth, momentum.velocity_bandwidth, "rad/s", "the kinematic filter's triple pole") \
  X(momentum_span, momentum.span, "s", "length of a momentum row's interval") \
  X(momentum_block, momentum.block, "s", "the interval's granularity") \
  X(momentum_memory, momentum.memory, "s", "time constant of the least squares' forgetting") \
  X(momentum_min_pivot, momentum.min_pivot, "", "smallest Jacobi-scaled Cholesky pivot accepted") \
  X(momentum_max_relative_error, momentum.max_relative_error, "", "largest relative standard error of an accepted parameter") \
  X(momentum_min_speed, momentum.min_speed, "rad/s", "RMS row norm below which a fit is not trusted (a still arm)") \
  X(momentum_min_rows, momentum.min_rows, "s", "rows a fit needs after a (re)start") \
  X(momentum_change_window, momentum.change_window, "s", "time constant of the rows' prediction-error test (a change of the arm)") \
  X(momentum_change_threshold, momentum.change_threshold, "", "relative RMS prediction error, on both joints, that restarts the fits") \
  X(momentum_change_floor, momentum.change_floor, "N m", "a row's torque integral counts as at least this times its span") \
  X(momentum_change_ratio, momentum.change_ratio, "", "the prediction error must also be this many times its usual level") \
  X(momentum_change_history, momentum.change_history, "s", "time constant of the prediction error's usual level") \
  X(momentum_prior, momentum.prior, "", "relative standard deviation of the initial estimate as the fits' prior (0: none)") \
  X(momentum_armature_sd, momentum.armature_sd, "kg m²", "prior standard deviation of joint 2's rotor inertia (0: not in the model)") \
  X(residual_bandwidth, residual.bandwidth, "1/s", "the momentum observer's gain K") \
  X(residual_window, residual.window, "s", "time constant of the hypothesis test's weighting") \
  X(residual_confirm_time, residual.confirm_time, "s", "how long the test must hold before a flag") \
  X(residual_partial_threshold, residual.partial_threshold, "", "a fitted gain below it is a fault") \
  X(residual_total_threshold, residual.total_threshold, "", "a fitted gain below it is a total fault") \
  X(residual_min_torque, residual.min_torque, "N m", "filtered torque below which a joint is not tested") \
  X(residual_noise, residual.noise, "N m", "the residual's noise floor per joint") \
  X(residual_noise_time, residual.noise_time, "s", "time constant of the residual's measured noise level") \
  X(residual_model_error, residual.model_error, "", "the residual's expected spread grows by this times |τ|") \
  X(residual_significance, residual.significance, "", "the fault fit's least mean square, in units of the noise") \
  X(residual_explained, residual.explained, "", "share of the joint's residual energy the fault must explain") \
  X(residual_quiet, residual.quiet, "", "the other joint's residual mean square allowed, in units of its noise") \
  X(residual_payload_margin, residual.payload_margin, "", "the fault fit must leave this many times less energy than a payload or a friction change") \
  X(residual_friction_width, residual.friction_width, "rad/s", "the friction hypothesis' smooth-sign width (0: no such hypothesis)") \
  X(residual_static_torque, residual.static_torque, "N m", "per joint: the most unmodelled static forces (static friction, a tilted base's weight) may hold a joint at rest with; a residual within it is no fault there (0: none)") \
  X(residual_static_speed, residual.static_speed, "rad/s", "a joint slower than this is at rest for residual_static_torque") \
  X(residual_refine_time, residual.refine_time, "s", "time constant of the fault-size fit after a flag") \
  X(residual_refit_wait, residual.refit_wait, "s", "the longest the test waits for both re-fits after a restart of the fits") \
  X(residual_ratio_agreement, residual.ratio_agreement, "", "structural test: relative agreement of the fits' c2 and c3 ratios")

// The momentum chain: the momentum estimator with the residual detector, for
// real encoders, and a softer hold at standstill; every other setting at its
// default. Python's ControllerConfig.momentum_chain() makes the same.
ControllerConfig momentum_chain_config() noexcept;

// The first rule the config breaks, if any.
Issue check(const ControllerConfig& config) noexcept;
// The rule a config and a (valid) model break together, if any.
Issue check(const ControllerConfig& config, const ArmModel& model) noexcept;

ANMPC_NAMESPACE_END
