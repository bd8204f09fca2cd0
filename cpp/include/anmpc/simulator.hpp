// A whole closed-loop run in C++: the plant, the controller and the desired
// trajectory, with timed parameter changes, actuator faults and sensor faults,
// logged into arrays sized once for the run.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "anmpc/controller.hpp"
#include "anmpc/encoder.hpp"
#include "anmpc/plant.hpp"
#include "anmpc/trajectory.hpp"

namespace anmpc {

// An event takes effect at the first control step k with k dt >= time.
struct ParamChangeEvent {
  double time;
  ArmParams params;
};
struct ActuatorFaultEvent {
  double time;
  int joint;  // 1 or 2
  double gain;
};

// What a faulty encoder reports at the periods k with time <= k dt < time + duration.
enum class SensorFault : std::uint8_t {
  stuck,    // the angle it read at `time`, frozen
  dropout,  // NaN: no sample
};
struct SensorFaultEvent {
  double time;
  double duration;
  int joint;  // 1 or 2
  SensorFault kind;
};

struct SimulationSetup {
  std::int64_t steps = 0;  // control periods to run
  double dt = 1e-3;
  int substeps = 4;
  ArmParams plant_params = ArmParams::nominal();
  ArmParams initial_estimate = ArmParams::nominal();
  ControllerConfig controller{};
  EncoderConfig sensor{};  // the default reads the exact angle
  std::shared_ptr<const Trajectory> desired;
  std::vector<ParamChangeEvent> param_changes;  // sorted by time
  std::vector<ActuatorFaultEvent> faults;       // sorted by time
  std::vector<SensorFaultEvent> sensor_faults;  // any order; may overlap
};

// One row per control step; 2-vectors are stored row-major (k * 2 + i).
struct SimulationLog {
  // theta is the arm's true angle; theta_measured what the controller was given
  // (the encoder's reading, then any sensor fault).
  std::vector<double> t, theta, theta_measured, theta_des, velocity, tau, estimate /*k*5*/, true_params /*k*5*/,
      gains, v, raw_p1 /*k*4, NaN when skipped*/, raw_p2 /*k*3*/, statistic, h_hat, residual;
  std::vector<std::uint8_t> fault, fault_kind, mode, reason;

  void resize(std::int64_t steps);
};

// Runs the whole scenario; throws std::invalid_argument on an invalid setup.
SimulationLog simulate(const SimulationSetup& setup);

}  // namespace anmpc
