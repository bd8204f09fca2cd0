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
#include "anmpc/plant.hpp"
#include "anmpc/precision.hpp"
#include "anmpc/trajectory.hpp"

ANMPC_NAMESPACE_BEGIN

// An event takes effect at the first control step k with k dt >= time.
struct ParamChangeEvent {
  Real time;
  ArmParams params;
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
// What the log holds per control period: 42 doubles and 6 bytes.
constexpr std::int64_t log_bytes_per_step = 42 * 8 + 6;
// The log size refused unless the caller allows more (4 GiB: 12.6 M periods).
constexpr std::int64_t default_max_log_bytes = std::int64_t{4} << 30;

struct SimulationSetup {
  std::int64_t steps = 0;  // control periods to run
  Real dt = 1e-3;
  std::int64_t substeps = 4;
  ArmParams plant_params = ArmParams::nominal();
  ArmParams initial_estimate = ArmParams::nominal();
  ControllerConfig controller{};
  EncoderConfig sensor{};  // the default reads the exact angle
  std::shared_ptr<const Trajectory> desired;
  std::vector<ParamChangeEvent> param_changes;  // sorted by time
  std::vector<ActuatorFaultEvent> faults;       // sorted by time
  std::vector<SensorFaultEvent> sensor_faults;  // per joint sorted by time, not overlapping
  std::int64_t max_log_bytes = default_max_log_bytes;
  // Polled every few thousand RK4 substeps (a few ms); true ends the run
  // early, with SimulationLog::steps_run < steps rows in the log.
  std::function<bool()> interrupted;
};

// One row per control step; 2-vectors are stored row-major (k * 2 + i).
struct SimulationLog {
  // theta is the arm's true angle; theta_measured what the controller was given
  // (the encoder's reading, then any sensor fault).
  LogColumn<Real> t, theta, theta_measured, theta_des, velocity, tau, estimate /*k*5*/, true_params /*k*5*/,
      gains, v, raw_p1 /*k*4, NaN when skipped*/, raw_p2 /*k*3*/, statistic, h_hat, residual,
      residual_spread, tested_gain;
  LogColumn<std::uint8_t> fault, fault_kind, mode, reason;
  std::int64_t steps_run = 0;

  // Rows for `steps` periods; the entries of new rows hold no value until written.
  void resize(std::int64_t steps);
};

// Empty when the setup is valid; otherwise "field: rule", with the field named as
// the Python Scenario names it. Every rule of a scenario is here.
std::string validation_error(const SimulationSetup& setup);

// Runs the whole scenario; throws std::invalid_argument(validation_error) first.
SimulationLog simulate(const SimulationSetup& setup);

ANMPC_NAMESPACE_END
