// A whole closed-loop run in C++: the plant, the controller and the desired
// trajectory, with timed parameter changes, actuator faults and sensor faults,
// logged into arrays sized once for the run.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "anmpc/controller.hpp"
#include "anmpc/encoder.hpp"
#include "anmpc/log_storage.hpp"
#include "anmpc/physical_plant.hpp"
#include "anmpc/plant.hpp"
#include "anmpc/precision.hpp"
#include "anmpc/trajectory.hpp"

ANMPC_NAMESPACE_BEGIN

// An event takes effect at the first control step k with k dt >= time.
struct ParamChangeEvent {
  Real time;
  ArmParams params;
  // A payload's weight on a tilted base: the plant's gravity (G1, G2) [N m]
  // becomes `gravity` too, when set.
  bool sets_gravity = false;
  Vec2 gravity = Vec2::Zero();
};
struct ActuatorFaultEvent {
  Real time;
  int joint;  // 1 or 2
  Real gain;
};

// What a faulty encoder reports at the periods k with time <= k dt < time + duration.
enum class SensorFault : std::uint8_t {
  stuck,    // the angle it read at `time`, frozen
  dropout,  // NaN: no sample
};
constexpr const char* sensor_fault_names[] = {"stuck", "dropout"};
struct SensorFaultEvent {
  Real time;
  Real duration;
  int joint;  // 1 or 2
  SensorFault kind;
};

// RK4 substeps per period: enough for any period these arms run at; the bound
// keeps one period from running for minutes.
constexpr std::int64_t max_substeps = 10000;
// The log size refused unless the caller allows more (4 GiB: 12.6 M periods).
constexpr std::int64_t default_max_log_bytes = std::int64_t{4} << 30;

struct SimulationSetup {
  std::int64_t steps = 0;  // control periods to run
  Real dt = 1e-3;
  std::int64_t substeps = 4;
  ArmParams plant_params = ArmParams::nominal();
  ArmParams initial_estimate = ArmParams::nominal();
  ArmModel model{};  // the controller's model of the arm's fixed part
  ControllerConfig controller{};
  EncoderConfig sensor{};  // the default reads the exact angle
  PlantEffects effects{};  // the default is the ideal plant, bit for bit
  std::shared_ptr<const Trajectory> desired;
  std::vector<ParamChangeEvent> param_changes;  // sorted by time
  std::vector<ActuatorFaultEvent> faults;       // sorted by time
  std::vector<SensorFaultEvent> sensor_faults;  // per joint sorted by time, not overlapping
  std::int64_t max_log_bytes = default_max_log_bytes;
  // Polled every few thousand RK4 substeps (a few ms); true ends the run
  // early, with SimulationLog::steps_run < steps rows in the log.
  std::function<bool()> interrupted;
};

// Which chain's runs a log column is kept for: every chain's, or one
// chain's own output (StepInfo::output); the other chains' runs leave it
// empty.
enum class LogOf { every_chain, paper, momentum };

// The log's columns, each declared once here: X(name, scalar, values per
// row, whose). SimulationLog's members, its sizes, its bytes per period and
// the arrays Python receives are made from this list; the rows are filled in
// simulator.cpp (log_step and the plant's columns). theta is the arm's true
// angle, theta_measured what the controller was given (the encoder's reading,
// then any sensor fault); raw_p1, raw_p2 are NaN where no estimate was made.
#define ANMPC_LOG_COLUMNS(X)                  \
  X(t, Real, 1, every_chain)                  \
  X(theta, Real, 2, every_chain)              \
  X(theta_measured, Real, 2, every_chain)     \
  X(theta_des, Real, 2, every_chain)          \
  X(velocity, Real, 2, every_chain)           \
  X(tau, Real, 2, every_chain)                \
  X(tau_applied, Real, 2, every_chain)        \
  X(estimate, Real, 5, every_chain)           \
  X(armature2, Real, 1, every_chain)          \
  X(gravity, Real, 4, every_chain)            \
  X(coulomb, Real, 2, every_chain)            \
  X(true_params, Real, 5, every_chain)        \
  X(gains, Real, 2, every_chain)              \
  X(v, Real, 2, paper)                        \
  X(raw_p1, Real, 4, every_chain)             \
  X(raw_p2, Real, 3, every_chain)             \
  X(statistic, Real, 2, every_chain)          \
  X(h_hat, Real, 2, every_chain)              \
  X(residual, Real, 2, momentum)              \
  X(residual_spread, Real, 2, momentum)       \
  X(tested_gain, Real, 2, momentum)           \
  X(fault, std::uint8_t, 2, every_chain)      \
  X(fault_kind, std::uint8_t, 2, every_chain) \
  X(mode, std::uint8_t, 1, every_chain)       \
  X(reason, std::uint8_t, 1, every_chain)

// Whether a run of `chain` keeps a column of `whose`.
constexpr bool log_keeps(LogOf whose, ChainKind chain) noexcept {
  return whose == LogOf::every_chain || (whose == LogOf::paper) == (chain == ChainKind::paper);
}

// What the log of a run of `chain` holds per control period, in bytes.
constexpr std::int64_t log_bytes_per_step(ChainKind chain) noexcept {
  return 0
#define ANMPC_LOG_BYTES(name, scalar, width, whose) \
  +(log_keeps(LogOf::whose, chain) ? std::int64_t{width} * std::int64_t{sizeof(scalar)} : 0)
      ANMPC_LOG_COLUMNS(ANMPC_LOG_BYTES);
#undef ANMPC_LOG_BYTES
}

// One row per control step; a row's values are stored together (k * width + i).
struct SimulationLog {
#define ANMPC_LOG_MEMBER(name, scalar, width, whose) LogColumn<scalar> name;
  ANMPC_LOG_COLUMNS(ANMPC_LOG_MEMBER)
#undef ANMPC_LOG_MEMBER
  std::int64_t steps_run = 0;
  ChainKind chain = ChainKind::paper;  // the run's: whose own columns it keeps

  bool keeps(LogOf whose) const noexcept { return log_keeps(whose, chain); }
  // Rows for `steps` periods in the columns it keeps; the entries of new
  // rows hold no value until written.
  void resize(std::int64_t steps);
};

// Empty when the setup is valid; otherwise "field: rule", with the field named as
// the Python Scenario names it. Every rule of a scenario is here.
std::string validation_error(const SimulationSetup& setup);

// Runs the whole scenario; throws std::invalid_argument(validation_error) first.
SimulationLog simulate(const SimulationSetup& setup);

ANMPC_NAMESPACE_END
