// libFuzzer harness: a ControllerConfig (either chain, the period and the
// momentum chain's time scales included), an ArmModel and a
// sequence of Controller::step inputs, all from raw bytes. Invalid configs must be rejected by
// validation_error (never by a crash); for valid ones, every torque must be
// finite and within tau_max, and SAFE_STOP must latch. Both step kinds are
// called on both differentiation modes: the wrong kind must stop the arm.
#include <cmath>
#include <cstdint>
#include <cstring>

#include <fuzzer/FuzzedDataProvider.h>

#include "anmpc/controller.hpp"
#include "anmpc/validation_messages.hpp"

namespace {

using namespace anmpc;

// Any bit pattern, NaN and infinities included.
double raw_double(FuzzedDataProvider& in) {
  const std::uint64_t bits = in.ConsumeIntegral<std::uint64_t>();
  double x;
  std::memcpy(&x, &bits, sizeof x);
  return x;
}

// Mostly plausible values, sometimes any bit pattern.
double value(FuzzedDataProvider& in, double lo, double hi) {
  return in.ConsumeBool() ? raw_double(in) : in.ConsumeFloatingPointInRange(lo, hi);
}

Vec2 pair(FuzzedDataProvider& in, double lo, double hi) {
  const double a = value(in, lo, hi);
  return Vec2(a, value(in, lo, hi));
}

void check(bool ok) {
  if (!ok) __builtin_trap();
}

// The arm's fixed part, its actuator included.
ArmModel make_model(FuzzedDataProvider& in) {
  ArmModel model;
  model.link1_length = value(in, -0.1, 0.5);
  model.actuator_lag = value(in, -1e-3, 5e-3);
  model.torque_delay = in.ConsumeIntegralInRange(-1, ArmModel::max_torque_delay + 1);
  return model;
}

ControllerConfig make_config(FuzzedDataProvider& in) {
  // Either chain: the momentum chain with its static-force allowance drawn too.
  ControllerConfig c = in.ConsumeBool() ? momentum_chain_config() : ControllerConfig{};
  if (c.chain == ChainKind::momentum) {
    c.residual.static_torque = pair(in, -0.1, 0.5);
    c.residual.static_speed = value(in, -0.1, 1.0);
    // The real arm's terms: each of the fits' sizes (4 and 4, 5 and 5, 9 and 7).
    c.momentum.coulomb_sd = value(in, -0.1, 1.0);
    c.momentum.gravity_sd = in.ConsumeBool() ? value(in, -0.1, 1.0) : 0.0;
  }
  // The stages' time scales, which the period and the block ring bound; in
  // half the momentum configs only, so that the rest keep the preset's and
  // pass the rules often enough to exercise the chain.
  if (c.chain == ChainKind::momentum && in.ConsumeBool()) {
    c.momentum.velocity_bandwidth = value(in, -1.0, 2000.0);
    c.momentum.span = value(in, -0.01, 1.0);
    c.momentum.block = value(in, -0.001, 0.05);
    c.momentum.memory = value(in, -0.1, 5.0);
    c.momentum.prior = value(in, -0.1, 1.0);
    c.momentum.armature_sd = value(in, -0.01, 0.05);
    c.momentum.coulomb_width = value(in, -0.01, 0.2);
    c.residual.bandwidth = value(in, -1.0, 500.0);
    c.residual.window = value(in, -0.01, 0.2);
    c.residual.confirm_time = value(in, -0.01, 0.05);
  }
  // The period too: every rate and count the stages derive from it.
  if (in.ConsumeBool()) c.dt = value(in, -1e-3, 0.02);
  c.horizon = in.ConsumeIntegralInRange(-2, 40);
  c.t_max = pair(in, -1.0, 20.0);
  c.t_min = pair(in, -1.0, 5.0);
  c.beta = pair(in, -0.1, 1.0);
  c.sigmoid = in.ConsumeBool() ? Sigmoid::bipolar : Sigmoid::logistic;
  c.differentiation = in.ConsumeBool() ? Differentiation::backward : Differentiation::exact;
  c.paper.pairing = in.ConsumeBool() ? Pairing::average : Pairing::lag1;
  c.paper.tau_min = value(in, -1.0, 1.0);
  c.paper.cond_max = value(in, 0.0, 1e20);
  c.paper.mode_filter.window = in.ConsumeIntegralInRange(-1, 64);
  c.paper.mode_filter.min_fill = in.ConsumeIntegralInRange(-1, 64);
  c.paper.mode_filter.trim = value(in, -0.1, 0.6);
  c.paper.mode_filter.bins = in.ConsumeIntegralInRange(-1, 40);
  c.paper.mode_filter.levels = in.ConsumeIntegralInRange(-1, 8);
  c.paper.mode_filter.stride = in.ConsumeIntegralInRange(-1, 9);
  c.paper.mode_filter.method = in.ConsumeBool() ? ModeMethod::exact : ModeMethod::grid;
  c.paper.v_threshold = pair(in, -1.0, 2.0);
  c.paper.confirm_steps = in.ConsumeIntegralInRange(-1, 5);
  c.on_fault = in.ConsumeBool() ? OnFault::stop_all : OnFault::stop_faulted;
  c.trip_error = value(in, -1.0, 2.0);
  c.trip_velocity = in.ConsumeBool() ? ControllerConfig::unbounded : value(in, -1.0, 100.0);
  c.excitation_amplitude = pair(in, -20.0, 20.0);
  c.excitation_frequency = value(in, -10.0, 10.0);
  c.excitation_duration = value(in, -1.0, 0.2);
  c.tau_max = in.ConsumeBool() ? Vec2::Constant(ControllerConfig::unbounded) : pair(in, -1.0, 5.0);
  if (in.ConsumeBool()) {
    c.theta_min = pair(in, -3.0, 1.0);
    c.theta_max = pair(in, -1.0, 3.0);
    c.velocity_max = pair(in, -1.0, 10.0);
  }
  c.stop = static_cast<StopCategory>(in.ConsumeIntegralInRange(0, 2));
  c.stop_deceleration = value(in, -1.0, 100.0);
  c.law_actuator = in.ConsumeBool() ? LawActuator::predict : LawActuator::ignore;
  return c;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider in(data, size);
  const ControllerConfig config = make_config(in);
  const ArmParams estimate{value(in, -0.1, 0.2), value(in, -0.1, 0.1), value(in, -0.1, 0.1),
                           value(in, -0.1, 0.1), value(in, -0.1, 0.1)};
  const ArmModel model = make_model(in);
  if (!validation_error(config).empty() || !validation_error(estimate).empty() || !validation_error(model).empty() ||
      !validation_error(config, model).empty()) {
    return 0;
  }

  Controller controller(config, estimate, model);
  double t = 0.0;
  bool stopped = false;
  while (in.remaining_bytes() > 0) {
    t += in.ConsumeBool() ? config.dt : value(in, -1.0, 1.0);
    const Vec2 theta = pair(in, -3.0, 3.0);
    const Vec2 desired = pair(in, -3.0, 3.0);
    const Vec2 ahead = pair(in, -3.0, 3.0);
    const bool exact_step = in.ConsumeBool();
    Vec2 tau;
    if (exact_step) {
      const Measurement m{theta, pair(in, -10.0, 10.0), pair(in, -100.0, 100.0)};
      tau = controller.step_exact(t, m, desired, ahead);
    } else {
      tau = controller.step(t, theta, desired, ahead);
    }
    if (exact_step != (config.differentiation == Differentiation::exact)) {
      check(controller.mode() == Mode::safe_stop && tau.isZero(0.0));
      check(stopped || controller.reason() == StopReason::wrong_step);
    }
    check(tau.allFinite());
    check((tau.cwiseAbs().array() <= config.tau_max.array()).all());
    const StepInfo& info = controller.info();
    const bool powered = info.stop_phase[0] == StopPhase::braking || info.stop_phase[0] == StopPhase::holding ||
                         info.stop_phase[1] == StopPhase::braking || info.stop_phase[1] == StopPhase::holding;
    if (stopped) check(controller.mode() == Mode::safe_stop && (powered || tau.isZero(0.0)));
    if (info.reference.allFinite()) check(JointLimits(config).inside(info.reference));
    stopped = controller.mode() == Mode::safe_stop;
  }
  return 0;
}
