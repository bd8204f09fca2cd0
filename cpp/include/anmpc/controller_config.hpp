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

// The paper chain's own settings (PaperChain takes these; the momentum
// chain's are MomentumConfig and ResidualConfig, its two stages'). Each
// member's unit and meaning: ANMPC_CONFIG_FIELDS, below.
struct PaperChainConfig {
  Vec2 v_threshold{1.0, 0.5};
  Real tau_min = 1e-9;
  Real cond_max = 1e18;
  ModeFilterConfig mode_filter{};
  Pairing pairing = Pairing::average;
  int confirm_steps = 1;
};

// Each member's unit and meaning: ANMPC_CONFIG_FIELDS, below.
struct ControllerConfig {
  static constexpr Real unbounded = std::numeric_limits<Real>::infinity();

  Real dt = 1e-3;
  int horizon = 10;
  Vec2 t_max{10.0, 10.0};
  Vec2 t_min{0.0, 0.0};
  Vec2 beta{0.1, 0.1};
  PaperChainConfig paper{};
  Sigmoid sigmoid = Sigmoid::bipolar;
  Differentiation differentiation = Differentiation::backward;

  OnFault on_fault = OnFault::stop_all;
  OnLostTracking on_lost_tracking = OnLostTracking::excite;

  Real trip_error = 0.5;
  Real trip_velocity = unbounded;
  Vec2 excitation_amplitude{10.0, 6.0};
  Real excitation_frequency = 5.0;
  Real excitation_duration = 1.0;

  Vec2 tau_max{unbounded, unbounded};
  // Joint limits (docs/design.md §7, "Limits"); unbounded = none.
  Vec2 theta_min{-unbounded, -unbounded};
  Vec2 theta_max{unbounded, unbounded};
  Vec2 velocity_max{unbounded, unbounded};
  Real stop_deceleration = 40.0;

  Real hold_horizon = 0.0;
  LawActuator law_actuator = LawActuator::ignore;

  ChainKind chain = ChainKind::paper;
  OnPartial on_partial = OnPartial::compensate;
  StopCategory stop = StopCategory::torque_off;
  // (The one-byte choices side by side: the microcontroller image's 8 KB of
  // RAM has no bytes to pad between them.)
  MomentumConfig momentum{};
  ResidualConfig residual{};

  Real horizon_time() const noexcept { return horizon * dt; }
};

// Every setting, declared here once with its name (as Python, scenario
// files and validation messages spell it), where it lives in
// ControllerConfig, its unit, its rule and one line of doc:
// X(name, member, unit, rule, doc). A rule is (text, test): the test, an
// expression in x (the value; each of a per-joint pair's, i its index) and c
// (the config), must hold, else the text is what the Issue says; it reads
// only settings declared above it, so that the first rule broken names the
// setting at fault (check() applies them in this order). Python's
// ControllerConfig has these fields in this order (a test holds it to
// that); check(), the bindings' properties, the core's field docs and the
// settings page (docs/settings.md, `anmpc settings`) are made from this
// list. Types and defaults are the structs' members. What a build or a
// storage method can hold is not a setting's rule: check() adds those.
#define ANMPC_POSITIVE ("must be finite and > 0", finite_positive(x))
#define ANMPC_NON_NEGATIVE ("must be finite and >= 0", finite_non_negative(x))
#define ANMPC_FINITE ("must be finite", std::isfinite(x))
#define ANMPC_POSITIVE_OR_INF ("must be > 0 (inf for none)", positive_or_unbounded(x))
#define ANMPC_NAMED(names) ("must be one of its names", named(x, names))
// A rule's parts.
#define ANMPC_RULE_TEXT(text, test) text
#define ANMPC_RULE_TEST(text, test) test
#define ANMPC_CONFIG_FIELDS(X) \
  X(dt, dt, "s", ANMPC_POSITIVE, "control period Δ") \
  X(horizon, horizon, "periods", ("must be >= 1", x >= 1), "H: the law's prediction horizon (1 is the paper's, unstable)") \
  X(t_min, t_min, "s", ANMPC_NON_NEGATIVE, "the time coefficient's smallest value per joint, (7)") \
  X(t_max, t_max, "s", ("must be finite and >= t_min", std::isfinite(x) && x >= c.t_min(i)), "the time coefficient's largest value per joint, (7)") \
  X(beta, beta, "rad", ANMPC_POSITIVE, "the sigmoid's width β per joint, (7)") \
  X(sigmoid, sigmoid, "", ANMPC_NAMED(sigmoid_names), "the sigmoid of (7): bipolar (0 at zero error) or logistic") \
  X(differentiation, differentiation, "", ANMPC_NAMED(differentiation_names), "velocity and acceleration: backward differences (3), (4), or measured (step_exact)") \
  X(pairing, paper.pairing, "", ANMPC_NAMED(pairing_names), "which torque a window row is paired with (docs/design.md §5)") \
  X(tau_min, paper.tau_min, "N m", ANMPC_NON_NEGATIVE, "the paper's estimator skips a window whose torques are all below this") \
  X(cond_max, paper.cond_max, "", ("must be >= 1", x >= 1.0), "the paper's estimator skips a window whose Hadamard proxy of cond() exceeds this") \
  X(mode_window, paper.mode_filter.window, "estimates", ("must be in [1, 1000000]", x >= 1 && x <= 1000000), "N: the mode filter's window") \
  X(mode_min_fill, paper.mode_filter.min_fill, "estimates", ("must be in [1, mode_window]", x >= 1 && x <= c.paper.mode_filter.window), "estimates a mode filter needs before it reports (until then its prior)") \
  X(mode_trim, paper.mode_filter.trim, "", ("must be in [0, 0.5)", x >= 0.0 && x < 0.5), "quantile cut at each end of the mode filter's window") \
  X(mode_bins, paper.mode_filter.bins, "", ("must be in [1, 1024]", x >= 1 && x <= 1024), "bins per level of the mode's histogram") \
  X(mode_levels, paper.mode_filter.levels, "", ("must be in [1, 16]", x >= 1 && x <= 16), "levels of refinement of the mode's histogram") \
  X(mode_stride, paper.mode_filter.stride, "estimates", ("must be in [1, mode_window]", x >= 1 && x <= c.paper.mode_filter.window), "the mode is recomputed every this many estimates") \
  X(mode_method, paper.mode_filter.method, "", ANMPC_NAMED(mode_method_names), "exact (the paper's refinement) or grid (incremental counts)") \
  X(v_threshold, paper.v_threshold, "", ANMPC_POSITIVE, "V_i^s: the paper's detector flags joint i when V_i exceeds it, (21)-(23)") \
  X(confirm_steps, paper.confirm_steps, "periods", ("must be >= 1", x >= 1), "exceedances of V_i^s in a row before a flag") \
  X(on_fault, on_fault, "", ANMPC_NAMED(on_fault_names), "after a flag: stop_all (the stop `stop` says) or stop_faulted (the others hold)") \
  X(trip_error, trip_error, "rad", ANMPC_POSITIVE_OR_INF, "tracking lost when any error exceeds it") \
  X(trip_velocity, trip_velocity, "rad/s", ANMPC_POSITIVE_OR_INF, "tracking lost when any velocity exceeds it (inf: off)") \
  X(excitation_amplitude, excitation_amplitude, "N m", ANMPC_FINITE, "A_i of the excitation τ_i = −A_i sin ωt, (19)") \
  X(excitation_frequency, excitation_frequency, "rad/s", ANMPC_FINITE, "ω of the excitation") \
  X(excitation_duration, excitation_duration, "s", ANMPC_NON_NEGATIVE, "the excitation's least duration") \
  X(on_lost_tracking, on_lost_tracking, "", ANMPC_NAMED(on_lost_tracking_names), "lost tracking: excite (the paper's fallback) or stop (reason tracking_lost)") \
  X(tau_max, tau_max, "N m", ANMPC_POSITIVE_OR_INF, "torque limit per joint (inf: none)") \
  X(theta_min, theta_min, "rad", ("must be a number or -inf", x < ControllerConfig::unbounded), "lower position limit per joint (−inf: none)") \
  X(theta_max, theta_max, "rad", ("must be > theta_min (inf for none)", x > c.theta_min(i)), "upper position limit per joint (inf: none)") \
  X(velocity_max, velocity_max, "rad/s", ANMPC_POSITIVE_OR_INF, "velocity limit of the law's reference per joint (inf: none)") \
  X(stop, stop, "", ANMPC_NAMED(stop_category_names), "how a safe stop stops the working joints: torque_off, controlled or hold") \
  X(stop_deceleration, stop_deceleration, "rad/s²", ANMPC_POSITIVE, "a powered stop's deceleration to rest") \
  X(hold_horizon, hold_horizon, "s", ANMPC_NON_NEGATIVE, "the law's horizon while the desired path is still (0: one horizon)") \
  X(law_actuator, law_actuator, "", ANMPC_NAMED(law_actuator_names), "the model's actuator in the law: ignore, or predict the state through its delay and lag") \
  X(chain, chain, "", ANMPC_NAMED(chain_kind_names), "the estimation and detection chain: paper or momentum (the real-sensor chain)") \
  X(on_partial, on_partial, "", ANMPC_NAMED(on_partial_names), "a partial fault (residual detector): compensate (τ / ĥ) or stop") \
  X(momentum_velocity_bandwidth, momentum.velocity_bandwidth, "rad/s", ("must be finite, > 0 and below 20 / dt", finite_positive(x) && x * c.dt < 20.0), "the kinematic filter's triple pole") \
  X(momentum_block, momentum.block, "s", ("must be finite and >= dt", finite_positive(x) && x >= c.dt), "the interval's granularity") \
  X(momentum_span, momentum.span, "s", ("must be finite, >= momentum_block and <= 64 blocks (a build's ANMPC_STATIC_MOMENTUM_BLOCKS)", span_fits(c)), "length of a momentum row's interval") \
  X(momentum_memory, momentum.memory, "s", ANMPC_POSITIVE, "time constant of the least squares' forgetting") \
  X(momentum_min_pivot, momentum.min_pivot, "", ("must be in (0, 1)", x > 0.0 && x < 1.0), "smallest Jacobi-scaled Cholesky pivot accepted") \
  X(momentum_max_relative_error, momentum.max_relative_error, "", ANMPC_POSITIVE, "largest relative standard error of an accepted parameter") \
  X(momentum_min_speed, momentum.min_speed, "rad/s", ANMPC_NON_NEGATIVE, "RMS row norm below which a fit is not trusted (a still arm)") \
  X(momentum_min_rows, momentum.min_rows, "s", ANMPC_NON_NEGATIVE, "rows a fit needs after a (re)start") \
  X(momentum_change_window, momentum.change_window, "s", ANMPC_POSITIVE, "time constant of the rows' prediction-error test (a change of the arm)") \
  X(momentum_change_threshold, momentum.change_threshold, "", ANMPC_POSITIVE, "relative RMS prediction error, on both joints, that restarts the fits") \
  X(momentum_change_floor, momentum.change_floor, "N m", ANMPC_NON_NEGATIVE, "a row's torque integral counts as at least this times its span") \
  X(momentum_change_ratio, momentum.change_ratio, "", ("must be finite and >= 1", std::isfinite(x) && x >= 1.0), "the prediction error must also be this many times its usual level") \
  X(momentum_change_history, momentum.change_history, "s", ANMPC_POSITIVE, "time constant of the prediction error's usual level") \
  X(momentum_prior, momentum.prior, "", ANMPC_NON_NEGATIVE, "relative standard deviation of the initial estimate as the fits' prior (0: none)") \
  X(momentum_armature_sd, momentum.armature_sd, "kg m²", ANMPC_NON_NEGATIVE, "prior standard deviation of joint 2's rotor inertia (0: not in the model)") \
  X(momentum_gravity_sd, momentum.gravity_sd, "N m", ANMPC_NON_NEGATIVE, "prior standard deviation of each of a tilted base's four gravity coefficients (0: not in the model)") \
  X(momentum_coulomb_sd, momentum.coulomb_sd, "N m", ANMPC_NON_NEGATIVE, "prior standard deviation of each joint's Coulomb friction (0: not in the model)") \
  X(momentum_coulomb_width, momentum.coulomb_width, "rad/s", ANMPC_POSITIVE, "width of the smooth sign of the velocity in the model's Coulomb friction") \
  X(residual_bandwidth, residual.bandwidth, "1/s", ANMPC_POSITIVE, "the momentum observer's gain K") \
  X(residual_window, residual.window, "s", ANMPC_POSITIVE, "time constant of the hypothesis test's weighting") \
  X(residual_confirm_time, residual.confirm_time, "s", ANMPC_NON_NEGATIVE, "how long the test must hold before a flag") \
  X(residual_partial_threshold, residual.partial_threshold, "", ("must be in (0, 1)", x > 0.0 && x < 1.0), "a fitted gain below it is a fault") \
  X(residual_total_threshold, residual.total_threshold, "", ("must be in [0, residual_partial_threshold]", x >= 0.0 && x <= c.residual.partial_threshold), "a fitted gain below it is a total fault") \
  X(residual_min_torque, residual.min_torque, "N m", ANMPC_NON_NEGATIVE, "filtered torque below which a joint is not tested") \
  X(residual_noise, residual.noise, "N m", ANMPC_POSITIVE, "the residual's noise floor per joint") \
  X(residual_noise_time, residual.noise_time, "s", ANMPC_POSITIVE, "time constant of the residual's measured noise level") \
  X(residual_model_error, residual.model_error, "", ANMPC_NON_NEGATIVE, "the residual's expected spread grows by this times |τ|") \
  X(residual_significance, residual.significance, "", ANMPC_NON_NEGATIVE, "the fault fit's least mean square, in units of the noise") \
  X(residual_explained, residual.explained, "", ("must be in [0, 1]", x >= 0.0 && x <= 1.0), "share of the joint's residual energy the fault must explain") \
  X(residual_quiet, residual.quiet, "", ANMPC_POSITIVE, "the other joint's residual mean square allowed, in units of its noise") \
  X(residual_payload_margin, residual.payload_margin, "", ("must be finite and >= 1", std::isfinite(x) && x >= 1.0), "the fault fit must leave this many times less energy than a payload or a friction change") \
  X(residual_friction_width, residual.friction_width, "rad/s", ANMPC_NON_NEGATIVE, "the friction hypothesis' smooth-sign width (0: no such hypothesis)") \
  X(residual_static_torque, residual.static_torque, "N m", ANMPC_NON_NEGATIVE, "per joint: the most unmodelled static forces (static friction, a tilted base's weight) may hold a joint at rest with; a residual within it is no fault there (0: none)") \
  X(residual_static_speed, residual.static_speed, "rad/s", ANMPC_NON_NEGATIVE, "a joint slower than this is at rest for residual_static_torque") \
  X(residual_refine_time, residual.refine_time, "s", ANMPC_POSITIVE, "time constant of the fault-size fit after a flag") \
  X(residual_refit_wait, residual.refit_wait, "s", ANMPC_NON_NEGATIVE, "the longest the test waits for both re-fits after a restart of the fits") \
  X(residual_ratio_agreement, residual.ratio_agreement, "", ANMPC_POSITIVE, "structural test: relative agreement of the fits' c2 and c3 ratios")

// The momentum chain: the momentum estimator with the residual detector, for
// real encoders, and a softer hold at standstill; every other setting at its
// default. Python's ControllerConfig.momentum_chain() makes the same.
ControllerConfig momentum_chain_config() noexcept;

// The first rule the config breaks, if any.
Issue check(const ControllerConfig& config) noexcept;
// The rule a config and a (valid) model break together, if any.
Issue check(const ControllerConfig& config, const ArmModel& model) noexcept;

ANMPC_NAMESPACE_END
