#include "anmpc/controller_config.hpp"

#include <cmath>
#include <limits>

ANMPC_NAMESPACE_BEGIN

namespace {

constexpr Real pi = 3.14159265358979323846;


// The rules by part of the config, in the order check() applies them (the
// first rule broken is the one reported).
void check_law(const ControllerConfig& c, Checker& rules) noexcept {
  rules.require(finite_positive(c.dt), "dt", "must be finite and > 0", c.dt);
  rules.require(c.horizon >= 1, "horizon", "must be >= 1", c.horizon);
  rules.require_pair(std::isfinite(c.t_min(0)) && c.t_min(0) >= 0.0,
                     std::isfinite(c.t_min(1)) && c.t_min(1) >= 0.0, "t_min",
                     "must be finite and >= 0", c.t_min);
  rules.require_pair(std::isfinite(c.t_max(0)) && c.t_max(0) >= c.t_min(0),
                     std::isfinite(c.t_max(1)) && c.t_max(1) >= c.t_min(1), "t_max",
                     "must be finite and >= t_min", c.t_max);
  rules.require_pair(finite_positive(c.beta(0)), finite_positive(c.beta(1)), "beta",
                     "must be finite and > 0", c.beta);
  rules.require(std::isfinite(c.tau_min) && c.tau_min >= 0.0, "tau_min",
                "must be finite and >= 0", c.tau_min);
  rules.require(c.cond_max >= 1.0 && !std::isnan(c.cond_max), "cond_max", "must be >= 1",
                c.cond_max);
}

void check_mode_filter(const ControllerConfig& c, Checker& rules) noexcept {
  const ModeFilterConfig& m = c.mode_filter;
  // The bound keeps a typo from allocating gigabytes (7 filters x 2 x window doubles).
  rules.require(m.window >= 1 && m.window <= 1000000, "mode_window", "must be in [1, 1000000]",
                m.window);
  rules.require(m.min_fill >= 1 && m.min_fill <= m.window, "mode_min_fill",
                "must be in [1, mode_window]", m.min_fill);
  rules.require(m.trim >= 0.0 && m.trim < 0.5, "mode_trim", "must be in [0, 0.5)", m.trim);
  rules.require(m.bins >= 1 && m.bins <= 1024, "mode_bins", "must be in [1, 1024]", m.bins);
  rules.require(m.levels >= 1 && m.levels <= 16, "mode_levels", "must be in [1, 16]", m.levels);
  rules.require(m.stride >= 1 && m.stride <= m.window, "mode_stride", "must be in [1, mode_window]",
                m.stride);
#if defined(ANMPC_STATIC_WINDOW)
  // The buffers' capacities are fixed at build time (storage.hpp); the
  // momentum chain uses no mode filter.
  const bool filtered = c.chain == ChainKind::paper;
  rules.require(!filtered || m.window <= static_cast<int>(static_window), "mode_window",
                "must be <= ANMPC_STATIC_WINDOW, the capacity this build was made with", m.window);
  rules.require(!filtered || (m.method == ModeMethod::grid ? m.grid_cells() <= 65536 &&
                                                                m.grid_counts() <= static_cast<long>(static_grid_counts) &&
                                                                m.levels <= static_cast<int>(grid_levels_capacity)
                                                          : m.window <= static_cast<int>(static_sorted)),
                "mode_method", "this build keeps storage for the other method only (ANMPC_STATIC_GRID)",
                static_cast<Real>(m.method));
#endif
  // The grid's counts are 16-bit, and its cells few enough to keep in RAM.
  const bool grid = m.method == ModeMethod::grid;
  rules.require(!grid || m.window <= std::numeric_limits<GridCount>::max(), "mode_window",
                "must fit the grid's counts with mode_method='grid' (65535; 255 in builds of a smaller capacity)",
                m.window);
  rules.require(!grid || m.grid_cells() <= 65536, "mode_levels",
                "must keep mode_bins ** mode_levels <= 65536 with mode_method='grid'", m.levels);
}

// The paper's detector, the supervisor and the torque's bounds.
void check_supervision(const ControllerConfig& c, Checker& rules) noexcept {
  rules.require_pair(finite_positive(c.v_threshold(0)), finite_positive(c.v_threshold(1)),
                     "v_threshold", "must be finite and > 0", c.v_threshold);
  rules.require(c.confirm_steps >= 1, "confirm_steps", "must be >= 1", c.confirm_steps);
  rules.require(positive_or_unbounded(c.trip_error), "trip_error", "must be > 0 (inf disables)",
                c.trip_error);
  rules.require(positive_or_unbounded(c.trip_velocity), "trip_velocity",
                "must be > 0 (inf disables)", c.trip_velocity);
  rules.require_pair(std::isfinite(c.excitation_amplitude(0)),
                     std::isfinite(c.excitation_amplitude(1)), "excitation_amplitude",
                     "must be finite", c.excitation_amplitude);
  rules.require(std::isfinite(c.excitation_frequency), "excitation_frequency", "must be finite",
                c.excitation_frequency);
  rules.require(std::isfinite(c.excitation_duration) && c.excitation_duration >= 0.0,
                "excitation_duration", "must be finite and >= 0", c.excitation_duration);
  rules.require_pair(positive_or_unbounded(c.tau_max(0)), positive_or_unbounded(c.tau_max(1)),
                     "tau_max", "must be > 0 (inf for none)", c.tau_max);
  rules.require(std::isfinite(c.hold_horizon) && c.hold_horizon >= 0.0, "hold_horizon",
                "must be finite and >= 0", c.hold_horizon);
  rules.require(ANMPC_LAW_PREDICTION || c.law_actuator == LawActuator::ignore, "law_actuator",
                "predict is not built in this image", static_cast<Real>(c.law_actuator));
}

// The joints' limits and the stops.
void check_limits(const ControllerConfig& c, Checker& rules) noexcept {
  rules.require_pair(c.theta_min(0) < ControllerConfig::unbounded, c.theta_min(1) < ControllerConfig::unbounded,
                     "theta_min", "must be a number or -inf", c.theta_min);
  rules.require_pair(c.theta_max(0) > c.theta_min(0), c.theta_max(1) > c.theta_min(1), "theta_max",
                     "must be > theta_min (inf for none)", c.theta_max);
  rules.require_pair(positive_or_unbounded(c.velocity_max(0)), positive_or_unbounded(c.velocity_max(1)),
                     "velocity_max", "must be > 0 (inf for none)", c.velocity_max);
  rules.require(finite_positive(c.stop_deceleration), "stop_deceleration", "must be finite and > 0",
                c.stop_deceleration);
}

// The chain's own needs.
void check_chain(const ControllerConfig& c, Checker& rules) noexcept {
  rules.require(c.chain != ChainKind::momentum || c.differentiation == Differentiation::backward,
                "differentiation", "the momentum chain estimates velocity itself: needs 'backward'",
                static_cast<Real>(c.differentiation));
}

void check_momentum(const ControllerConfig& c, Checker& rules) noexcept {
#if defined(ANMPC_STATIC_MOMENTUM_BLOCKS)
  // A build's block ring bounds only the chain that uses it.
  const bool ring_used = c.chain == ChainKind::momentum;
#else
  const bool ring_used = true;
#endif
  const MomentumConfig& mo = c.momentum;
  rules.require(finite_positive(mo.velocity_bandwidth) && mo.velocity_bandwidth * c.dt < 20.0,
                "momentum_velocity_bandwidth", "must be finite, > 0 and below 20 / dt", mo.velocity_bandwidth);
  rules.require(finite_positive(mo.block) && mo.block >= c.dt, "momentum_block",
                "must be finite and >= dt", mo.block);
  // The first bound keeps the block count's rounding far from overflow.
  rules.require(finite_positive(mo.span) && mo.span >= mo.block &&
                    (!ring_used || (mo.span <= (MomentumConfig::max_blocks + 1) * mo.block &&
                                    momentum_interval_blocks(mo, c.dt) <= MomentumConfig::max_blocks)),
                "momentum_span", "must be finite, >= momentum_block and <= 64 blocks (a build's ANMPC_STATIC_MOMENTUM_BLOCKS)", mo.span);
  rules.require(finite_positive(mo.memory), "momentum_memory", "must be finite and > 0", mo.memory);
  rules.require(mo.min_pivot > 0.0 && mo.min_pivot < 1.0, "momentum_min_pivot", "must be in (0, 1)",
                mo.min_pivot);
  rules.require(finite_positive(mo.max_relative_error), "momentum_max_relative_error",
                "must be finite and > 0", mo.max_relative_error);
  rules.require(std::isfinite(mo.min_speed) && mo.min_speed >= 0.0, "momentum_min_speed",
                "must be finite and >= 0", mo.min_speed);
  rules.require(std::isfinite(mo.min_rows) && mo.min_rows >= 0.0, "momentum_min_rows",
                "must be finite and >= 0", mo.min_rows);
  rules.require(finite_positive(mo.change_window), "momentum_change_window", "must be finite and > 0",
                mo.change_window);
  rules.require(finite_positive(mo.change_threshold), "momentum_change_threshold", "must be finite and > 0",
                mo.change_threshold);
  rules.require(std::isfinite(mo.change_floor) && mo.change_floor >= 0.0, "momentum_change_floor",
                "must be finite and >= 0", mo.change_floor);
  rules.require(finite_positive(mo.change_ratio) && mo.change_ratio >= 1.0, "momentum_change_ratio",
                "must be finite and >= 1", mo.change_ratio);
  rules.require(finite_positive(mo.change_history), "momentum_change_history", "must be finite and > 0",
                mo.change_history);
  rules.require(std::isfinite(mo.prior) && mo.prior >= 0.0, "momentum_prior", "must be finite and >= 0",
                mo.prior);
  rules.require(std::isfinite(mo.armature_sd) && mo.armature_sd >= 0.0, "momentum_armature_sd",
                "must be finite and >= 0", mo.armature_sd);
}


void check_residual(const ControllerConfig& c, Checker& rules) noexcept {
  const ResidualConfig& r = c.residual;
  rules.require(finite_positive(r.bandwidth), "residual_bandwidth", "must be finite and > 0",
                r.bandwidth);
  rules.require(finite_positive(r.window), "residual_window", "must be finite and > 0", r.window);
  rules.require(std::isfinite(r.confirm_time) && r.confirm_time >= 0.0, "residual_confirm_time",
                "must be finite and >= 0", r.confirm_time);
  rules.require(r.partial_threshold > 0.0 && r.partial_threshold < 1.0, "residual_partial_threshold",
                "must be in (0, 1)", r.partial_threshold);
  rules.require(r.total_threshold >= 0.0 && r.total_threshold <= r.partial_threshold,
                "residual_total_threshold", "must be in [0, residual_partial_threshold]", r.total_threshold);
  rules.require(std::isfinite(r.min_torque) && r.min_torque >= 0.0, "residual_min_torque",
                "must be finite and >= 0", r.min_torque);
  rules.require_pair(finite_positive(r.noise(0)), finite_positive(r.noise(1)), "residual_noise",
                     "must be finite and > 0", r.noise);
  rules.require(finite_positive(r.noise_time), "residual_noise_time", "must be finite and > 0", r.noise_time);
  rules.require(std::isfinite(r.model_error) && r.model_error >= 0.0, "residual_model_error",
                "must be finite and >= 0", r.model_error);
  rules.require(std::isfinite(r.significance) && r.significance >= 0.0, "residual_significance",
                "must be finite and >= 0", r.significance);
  rules.require(r.explained >= 0.0 && r.explained <= 1.0, "residual_explained", "must be in [0, 1]",
                r.explained);
  rules.require(finite_positive(r.quiet), "residual_quiet", "must be finite and > 0", r.quiet);
  rules.require(std::isfinite(r.payload_margin) && r.payload_margin >= 1.0, "residual_payload_margin",
                "must be finite and >= 1", r.payload_margin);
  rules.require(std::isfinite(r.friction_width) && r.friction_width >= 0.0, "residual_friction_width",
                "must be finite and >= 0", r.friction_width);
  rules.require_pair(finite_non_negative(r.static_torque(0)), finite_non_negative(r.static_torque(1)),
                     "residual_static_torque", "must be finite and >= 0", r.static_torque);
  rules.require(finite_non_negative(r.static_speed), "residual_static_speed", "must be finite and >= 0",
                r.static_speed);
  rules.require(finite_positive(r.refine_time), "residual_refine_time", "must be finite and > 0",
                r.refine_time);
  rules.require(std::isfinite(r.refit_wait) && r.refit_wait >= 0.0, "residual_refit_wait",
                "must be finite and >= 0", r.refit_wait);
  rules.require(finite_positive(r.ratio_agreement), "residual_ratio_agreement", "must be finite and > 0",
                r.ratio_agreement);
}

}  // namespace

Issue check(const ControllerConfig& c) noexcept {
  Checker rules;
  check_law(c, rules);
  check_mode_filter(c, rules);
  check_supervision(c, rules);
  check_limits(c, rules);
  check_chain(c, rules);
  check_momentum(c, rules);
  check_residual(c, rules);
  return rules.issue();
}

ControllerConfig momentum_chain_config() noexcept {
  ControllerConfig config;
  config.chain = ChainKind::momentum;
  config.hold_horizon = 0.15;  // s
  config.on_lost_tracking = OnLostTracking::stop;
  // The initial estimate as the fits' prior, 20 % per parameter: about the
  // spread of a model known to +-30 % (uniform: 17 %). Judged on seeds
  // 20000-20999 after a choice on 0-199 and 10000-10999 (docs/momentum.md).
  config.momentum.prior = 0.2;
  // The residual test weighs a change of a joint's friction against its
  // fault: realistic arms 251 -> 206 false alarms in 1,000 on held-out seeds
  // (0-999: 278 -> 237); on the ideal arm 9 more of 582 partial faults
  // missed (0-999: 24 more of 592; docs/momentum.md). 0.05 rad/s: a few times the velocity estimate's
  // noise at rest at 2^16 counts/rev; 0.01 and 0.2 did as well on 0-199.
  config.residual.friction_width = 0.05;
  // Static friction and a tilted base's weight hold a joint at rest with a
  // torque the model lacks, and a joint that does not move under it reads as
  // a total fault (r = -tau): on a joint slower than residual_static_speed a
  // residual within 0.3 N m, the realistic draws' largest static friction
  // (0.2) and hold against a 3-degree tilt (0.1), is no fault (docs/design.md
  // §12, "Static forces"; measured in docs/momentum.md).
  config.residual.static_torque = Vec2(0.3, 0.3);
  // The torque limited to the excitation's amplitude, the largest the
  // supervisor drives the arm with: a law made unstable by a wrong model and
  // a lag commanded thousands of N m before the stop on lost tracking
  // (realistic arms from +-30 %, held-out seeds: 109 -> 17 runs in 1,000
  // lost the path; the ideal arm's table unchanged but for a delay tail;
  // docs/momentum.md).
  config.tau_max = config.excitation_amplitude;
  // A real arm's limits (docs/design.md §7, "Limits"): +-pi rad, beyond the
  // random scenarios' paths (+-2 rad), and 10 rad/s, beyond their fastest
  // (8.8 rad/s in 2,000); a stop brings the working joints to rest at the
  // default 40 rad/s^2 (within (10, 6) N m on the Table II arm with its
  // payload) and holds the pose: the arm stays where it stopped, tilted base
  // or not, instead of coasting.
  config.theta_min = Vec2::Constant(-pi);
  config.theta_max = Vec2::Constant(pi);
  config.velocity_max = Vec2::Constant(10.0);
  config.stop = StopCategory::hold;
  return config;
}

// The rule that needs both: the law predicts through a bounded number of
// periods, so its step's cost is bounded.
Issue check(const ControllerConfig& config, const ArmModel& model) noexcept {
  static_assert(ArmModel::max_predicted_periods == 32, "the rule's text below names the bound");
  const bool bounded = config.law_actuator == LawActuator::ignore ||
                       actuator_periods(model, config.dt) <= ArmModel::max_predicted_periods;
  if (!bounded) {
    return {"actuator_lag", "with law_actuator = predict, torque_delay + actuator_lag / dt must be <= 32 periods",
            model.actuator_lag};
  }
  return {};
}

ANMPC_NAMESPACE_END
