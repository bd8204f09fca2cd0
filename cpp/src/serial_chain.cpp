#include "anmpc/serial_chain.hpp"

ANMPC_NAMESPACE_BEGIN

Issue check(const SerialChainConfig& c) noexcept {
  // The settings the two-link controller shares, by its own rules and names.
  ControllerConfig shared;
  shared.dt = c.dt;
  shared.horizon = c.horizon;
  shared.t_min.setConstant(c.t_min);
  shared.t_max.setConstant(c.t_max);
  shared.beta.setConstant(c.beta);
  shared.sigmoid = c.sigmoid;
  shared.chain = ChainKind::momentum;
  shared.momentum.velocity_bandwidth = c.velocity_bandwidth;
  shared.momentum.coulomb_width = c.coulomb_width;
  shared.residual = c.residual;
  shared.law_actuator = c.law_actuator;
  if (const Issue issue = check(shared)) return issue;
  // The actuator, by the two-link model's rules and names.
  ArmModel actuator;
  actuator.actuator_lag = c.actuator_lag;
  actuator.torque_delay = c.torque_delay;
  if (const Issue issue = check(actuator)) return issue;
  if (const Issue issue = check(shared, actuator)) return issue;
  Checker rules;
  rules.require(finite_positive(c.noise_floor), "noise_floor", "must be finite and > 0", c.noise_floor);
  rules.require(std::isfinite(c.payload_window) && c.payload_window >= c.dt, "payload_window",
                "must be finite and >= dt", c.payload_window);
  rules.require(finite_positive(c.payload_mass), "payload_mass", "must be finite and > 0", c.payload_mass);
  rules.require(finite_positive(c.payload_radius), "payload_radius", "must be finite and > 0", c.payload_radius);
  return rules.issue();
}

Issue serial_chain_config(const ControllerConfig& shared, SerialChainConfig& out) noexcept {
  Checker rules;
  const auto one_value = [&](const Vec2& pair, const char* field) {
    rules.require(pair(0) == pair(1), field, "the n-joint chain takes one value for every joint", pair(1));
  };
  one_value(shared.t_min, "t_min");
  one_value(shared.t_max, "t_max");
  one_value(shared.beta, "beta");
  if (rules.issue()) return rules.issue();
  out.dt = shared.dt;
  out.horizon = shared.horizon;
  out.t_min = shared.t_min(0);
  out.t_max = shared.t_max(0);
  out.beta = shared.beta(0);
  out.sigmoid = shared.sigmoid;
  out.velocity_bandwidth = shared.momentum.velocity_bandwidth;
  out.coulomb_width = shared.momentum.coulomb_width;
  out.residual = shared.residual;
  out.law_actuator = shared.law_actuator;
  return check(out);
}

ANMPC_NAMESPACE_END
