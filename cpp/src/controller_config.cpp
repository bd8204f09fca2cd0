#include "anmpc/controller_config.hpp"

#include <cmath>
#include <limits>
#include <type_traits>

ANMPC_NAMESPACE_BEGIN

namespace {

constexpr Real pi = 3.14159265358979323846;


// momentum_span's rule: within the block ring, where a build's ring bounds
// it only for the chain that uses it (the first bound keeps the block
// count's rounding far from overflow).
bool span_fits(const ControllerConfig& c) noexcept {
#if defined(ANMPC_STATIC_MOMENTUM_BLOCKS)
  const bool ring_used = c.chain == ChainKind::momentum;
#else
  const bool ring_used = true;
#endif
  const MomentumConfig& mo = c.momentum;
  return finite_positive(mo.span) && mo.span >= mo.block &&
         (!ring_used || (mo.span <= (MomentumConfig::max_blocks + 1) * mo.block &&
                         momentum_interval_blocks(mo, c.dt) <= MomentumConfig::max_blocks));
}

// One setting's rule on its value, or on each of a per-joint pair's.
template <class T, class Test>
void require_setting(Checker& rules, const T& value, const char* field, const char* rule, Test test) noexcept {
  if constexpr (std::is_same_v<T, Vec2>) {
    rules.require(test(value(0), 0), field, rule, value(0));
    rules.require(test(value(1), 1), field, rule, value(1));
  } else {
    rules.require(test(value, 0), field, rule, static_cast<Real>(value));
  }
}

// Every setting's own rule, in the declaration's order (ANMPC_CONFIG_FIELDS).
void check_settings(const ControllerConfig& c, Checker& rules) noexcept {
#define ANMPC_REQUIRE_SETTING(name, member, unit, rule, doc)                     \
  require_setting(rules, c.member, #name, ANMPC_RULE_TEXT rule,                 \
                  [&](const auto& x, int i) noexcept -> bool {                  \
                    static_cast<void>(x), static_cast<void>(i);                 \
                    return ANMPC_RULE_TEST rule;                                \
                  });
  ANMPC_CONFIG_FIELDS(ANMPC_REQUIRE_SETTING)
#undef ANMPC_REQUIRE_SETTING
}

// What the settings' rules leave to the chain, the mode filter's storage
// method and the build: limits of how the controller was made, not of a
// setting alone.
void check_limits(const ControllerConfig& c, Checker& rules) noexcept {
  rules.require(c.chain != ChainKind::momentum || c.differentiation == Differentiation::backward,
                "differentiation", "the momentum chain estimates velocity itself: needs 'backward'",
                static_cast<Real>(c.differentiation));
  const ModeFilterConfig& m = c.paper.mode_filter;
  // The grid's counts are 16-bit, and its cells few enough to keep in RAM.
  const bool grid = m.method == ModeMethod::grid;
  rules.require(!grid || m.window <= std::numeric_limits<GridCount>::max(), "mode_window",
                "must fit the grid's counts with mode_method='grid' (65535; 255 in builds of a smaller capacity)",
                m.window);
  rules.require(!grid || m.grid_cells() <= 65536, "mode_levels",
                "must keep mode_bins ** mode_levels <= 65536 with mode_method='grid'", m.levels);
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
  rules.require(ANMPC_LAW_PREDICTION || c.law_actuator == LawActuator::ignore, "law_actuator",
                "predict is not built in this image", static_cast<Real>(c.law_actuator));
  rules.require(ANMPC_ARM_TERMS || c.momentum.gravity_sd == 0.0, "momentum_gravity_sd",
                "must be 0: gravity is not built in this image (ANMPC_ARM_TERMS)", c.momentum.gravity_sd);
  rules.require(ANMPC_ARM_TERMS || c.momentum.coulomb_sd == 0.0, "momentum_coulomb_sd",
                "must be 0: Coulomb friction is not built in this image (ANMPC_ARM_TERMS)", c.momentum.coulomb_sd);
}

}  // namespace

Issue check(const ControllerConfig& c) noexcept {
  Checker rules;
  check_settings(c, rules);
  check_limits(c, rules);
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
  // Coulomb friction in the model (rows, residual and the law's feed-forward
  // at the path's velocity), each joint's with a zero prior mean and sd
  // 0.3 N m: on realistic arms from +-30 %, 1,000 runs each, false alarms
  // 166 -> 106 (seeds 10000-10999), 176 -> 118 (0-999) and 172 -> 119
  // (20000-20999, not looked at while choosing); on the ideal arm 6 -> 6,
  // and 56 -> 63 of 582 partial faults missed (docs/momentum.md). Not in a
  // build without the real arm's terms (the microcontroller images').
  config.momentum.coulomb_sd = ANMPC_ARM_TERMS ? 0.3 : 0.0;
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
