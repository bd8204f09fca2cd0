#include "anmpc/simulator.hpp"

#include "anmpc/joint_limits.hpp"
#include "anmpc/validation_messages.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

ANMPC_NAMESPACE_BEGIN

namespace {

constexpr Real nan = std::numeric_limits<Real>::quiet_NaN();

// The first control period k with k dt >= time, tolerating the rounding of a
// time given as a multiple of dt.
std::int64_t first_step_at(Real time, Real dt) {
  return static_cast<std::int64_t>(std::ceil(time / dt - 1e-9));
}

template <class Event>
std::int64_t step_of(const Event& e, Real dt) {
  return first_step_at(e.time, dt);
}

void store(LogColumn<Real>& column, std::int64_t k, const Vec2& x) {
  column[static_cast<std::size_t>(2 * k)] = x(0);
  column[static_cast<std::size_t>(2 * k + 1)] = x(1);
}

template <int N>
void store(LogColumn<Real>& column, std::int64_t k, const Eigen::Matrix<Real, N, 1>& x,
           bool valid) {
  for (int i = 0; i < N; ++i) column[static_cast<std::size_t>(N * k + i)] = valid ? x(i) : nan;
}

Eigen::Matrix<Real, 5, 1> as_vector(const ArmParams& p) {
  Eigen::Matrix<Real, 5, 1> x;
  x << p.c1, p.c2, p.c3, p.mu1, p.mu2;
  return x;
}

// The controller's outcome of step k, whole.
void log_step(SimulationLog& log, std::int64_t k, const StepInfo& info) {
  store<5>(log.estimate, k, as_vector(info.estimate), true);
  log.armature2[static_cast<std::size_t>(k)] = info.terms.armature2;
  store<4>(log.gravity, k, info.terms.gravity, true);
  store(log.coulomb, k, info.terms.coulomb);
  store(log.statistic, k, info.statistic);
  store(log.h_hat, k, info.h_hat);
  if (const auto* paper = std::get_if<PaperOutput>(&info.output)) {
    store(log.v, k, paper->v);
  } else if (const auto* momentum = std::get_if<MomentumOutput>(&info.output)) {
    store(log.residual, k, momentum->residual);
    store(log.residual_spread, k, momentum->residual_spread);
    store(log.tested_gain, k, momentum->tested_gain);
  }
  store<4>(log.raw_p1, k, info.raw_p1, info.status_p1 == EstimateStatus::ok);
  store<3>(log.raw_p2, k, info.raw_p2, info.status_p2 == EstimateStatus::ok);
  for (std::size_t i = 0; i < 2; ++i) {
    log.fault[static_cast<std::size_t>(2 * k) + i] = info.fault[i];
    log.fault_kind[static_cast<std::size_t>(2 * k) + i] = static_cast<std::uint8_t>(info.fault_kind[i]);
  }
  log.mode[static_cast<std::size_t>(k)] = static_cast<std::uint8_t>(info.mode);
  log.reason[static_cast<std::size_t>(k)] = static_cast<std::uint8_t>(info.reason);
}

// The plant's events, applied as their periods come (each kind in time order).
struct PlantEvents {
  const SimulationSetup& s;
  std::size_t next_change = 0;
  std::size_t next_fault = 0;

  void apply(std::int64_t k, PhysicalPlant& plant) {
    while (next_change < s.param_changes.size() && step_of(s.param_changes[next_change], s.dt) <= k) {
      const ParamChangeEvent& change = s.param_changes[next_change++];
      plant.set_params(change.params);
      if (change.sets_gravity) plant.set_gravity(change.gravity);
    }
    while (next_fault < s.faults.size() && step_of(s.faults[next_fault], s.dt) <= k) {
      const ActuatorFaultEvent& f = s.faults[next_fault++];
      Vec2 gains = plant.fault_gains();
      gains(f.joint - 1) = f.gain;
      plant.set_fault_gains(gains);
    }
  }
};

// The sensor faults: over its window a joint's reading is the angle it froze
// at (stuck) or NaN (dropout).
class SensorFaults {
 public:
  explicit SensorFaults(const SimulationSetup& s) : s_(s) {
    for (const auto& f : s.sensor_faults) {
      windows_.push_back({step_of(f, s.dt), first_step_at(f.time + f.duration, s.dt)});
    }
  }

  Vec2 apply(std::int64_t k, Vec2 measured) {
    for (std::size_t i = 0; i < windows_.size(); ++i) {
      Window& w = windows_[i];
      const int j = s_.sensor_faults[i].joint - 1;
      if (k == w.begin) w.held = measured(j);
      if (k < w.begin || k >= w.end) continue;
      measured(j) = s_.sensor_faults[i].kind == SensorFault::stuck ? w.held : nan;
    }
    return measured;
  }

 private:
  // A fault's first and one-past-last step, and the angle it froze at.
  struct Window {
    std::int64_t begin, end;
    Real held = 0.0;
  };
  const SimulationSetup& s_;
  std::vector<Window> windows_;
};

}  // namespace

void SimulationLog::resize(std::int64_t steps) {
  const auto n = static_cast<std::size_t>(steps);
#define ANMPC_LOG_RESIZE(name, scalar, width, whose) name.resize(keeps(LogOf::whose) ? std::size_t{width} * n : 0);
  ANMPC_LOG_COLUMNS(ANMPC_LOG_RESIZE)
#undef ANMPC_LOG_RESIZE
}

// The first period whose desired angle leaves the controller's position
// limits, if any: a path the controller would stop on at run time is refused
// here, before any work.
std::string desired_beyond_limits(const SimulationSetup& s) {
  const JointLimits limits(s.controller);
  if ((limits.theta_min.array() == -ControllerConfig::unbounded).all() &&
      (limits.theta_max.array() == ControllerConfig::unbounded).all()) {
    return {};
  }
  for (std::int64_t k = 0; k < s.steps; ++k) {
    const Real t = static_cast<Real>(k) * s.dt;
    const Vec2 desired = s.desired->at(t);
    if (limits.inside(desired)) continue;
    std::ostringstream out;
    out.precision(12);
    out << "desired: leaves the controller's position limits [theta_min, theta_max] at t=" << t
        << " (theta = " << desired(0) << ", " << desired(1) << ")";
    return out.str();
  }
  return {};
}

std::string validation_error(const SimulationSetup& s) {
  std::ostringstream out;
  out.precision(12);
  if (!(std::isfinite(s.dt) && s.dt > 0.0)) {
    out << "dt: must be finite and > 0 (got " << s.dt << ")";
  } else if (s.steps < 1) {
    out << "duration: must be at least one control period";
  } else if (s.steps > s.max_log_bytes / log_bytes_per_step(s.controller.chain)) {
    out << "duration: the log of " << s.steps << " periods needs " << s.steps * log_bytes_per_step(s.controller.chain)
        << " bytes, above max_log_bytes=" << s.max_log_bytes << "; simulate(..., max_log_bytes=N) allows more";
  } else if (s.substeps < 1 || s.substeps > max_substeps) {
    out << "substeps: must be in [1, " << max_substeps << "] (got " << s.substeps << ")";
  } else if (!s.desired) {
    out << "desired: no trajectory";
  } else if (s.controller.dt != s.dt) {
    out << "controller.dt: must equal dt=" << s.dt << " (got " << s.controller.dt << ")";
  } else if (const std::string e = validation_error(s.controller); !e.empty()) {
    out << "controller." << e;
  } else if (const std::string e = validation_error(s.sensor); !e.empty()) {
    out << "sensor." << e;
  } else if (const std::string e = message(check(s.effects)); !e.empty()) {
    out << "effects." << e;
  } else if (const std::string e = validation_error(s.plant_params); !e.empty()) {
    out << "plant_params." << e;
  } else if (const std::string e = validation_error(s.initial_estimate); !e.empty()) {
    out << "initial_estimate." << e;
  } else if (const std::string e = validation_error(s.model); !e.empty()) {
    out << "model." << e;
  } else if (const std::string e = validation_error(s.controller, s.model); !e.empty()) {
    out << "model." << e;
  }
  if (out.tellp() > 0) return out.str();

  const Real duration = static_cast<Real>(s.steps) * s.dt;
  const auto in_run = [&](Real t) { return std::isfinite(t) && t >= 0.0 && t < duration; };
  // Per kind: sorted by time, never two of a kind (and joint) at once; a joint's
  // sensor fault ends before its next begins.
  Real last_change = -1.0;
  for (const auto& e : s.param_changes) {
    if (!in_run(e.time)) out << "events: time must be in [0, duration=" << duration << ") (got " << e.time << ")";
    else if (e.time <= last_change) out << "events: must be sorted by time, without two of a kind at once (ParamChange at t=" << e.time << ")";
    else if (const std::string err = validation_error(e.params); !err.empty()) out << "events: ParamChange.params." << err;
    else if (e.sets_gravity && !e.gravity.allFinite()) out << "events: ParamChange.gravity: must be finite";
    if (out.tellp() > 0) return out.str();
    last_change = e.time;
  }
  Real last_fault[2] = {-1.0, -1.0};
  Real last_any_fault = -1.0;
  for (const auto& e : s.faults) {
    if (!in_run(e.time)) out << "events: time must be in [0, duration=" << duration << ") (got " << e.time << ")";
    else if (e.joint != 1 && e.joint != 2) out << "events: ActuatorFault.joint must be 1 or 2 (got " << e.joint << ")";
    else if (!(e.gain >= 0.0 && e.gain <= 1.0)) out << "events: ActuatorFault.gain must be in [0, 1] (got " << e.gain << ")";
    else if (e.time < last_any_fault || e.time <= last_fault[e.joint - 1]) {
      out << "events: must be sorted by time, without two of a kind at once (ActuatorFault at t=" << e.time << ")";
    }
    if (out.tellp() > 0) return out.str();
    last_fault[e.joint - 1] = last_any_fault = e.time;
  }
  Real sensor_start[2] = {-1.0, -1.0};
  Real sensor_end[2] = {-1.0, -1.0};
  for (const auto& e : s.sensor_faults) {
    if (!in_run(e.time)) out << "events: time must be in [0, duration=" << duration << ") (got " << e.time << ")";
    else if (e.joint != 1 && e.joint != 2) out << "events: SensorFault.joint must be 1 or 2 (got " << e.joint << ")";
    else if (!(std::isfinite(e.duration) && e.duration > 0.0)) out << "events: SensorFault.duration must be > 0 (got " << e.duration << ")";
    else if (e.time + e.duration > duration + 1e-12) out << "events: SensorFault must end by duration=" << duration;
    else if (e.time <= sensor_start[e.joint - 1]) out << "events: must be sorted by time, without two of a kind at once (SensorFault at t=" << e.time << ")";
    else if (e.time < sensor_end[e.joint - 1]) out << "events: SensorFault on joint " << e.joint << " at t=" << e.time << " overlaps the previous one";
    if (out.tellp() > 0) return out.str();
    sensor_start[e.joint - 1] = e.time;
    sensor_end[e.joint - 1] = e.time + e.duration;
  }
  return desired_beyond_limits(s);
}

SimulationLog simulate(const SimulationSetup& s) {
  if (const std::string error = validation_error(s); !error.empty()) throw std::invalid_argument(error);

  PhysicalPlant plant(s.plant_params, s.dt, static_cast<int>(s.substeps), s.effects);
  Encoder encoder(s.sensor);
  Controller controller(s.controller, s.initial_estimate, s.model);
  const Trajectory& desired = *s.desired;
  const Real horizon_time = s.controller.horizon_time();
  const bool exact = s.controller.differentiation == Differentiation::exact;

  Vec4 start;
  start << desired.at(0.0), 0.0, 0.0;
  plant.reset(start);

  SimulationLog log;
  log.chain = s.controller.chain;
  log.resize(s.steps);
  PlantEvents events{s};
  SensorFaults sensor_faults(s);
  Vec2 last_tau = Vec2::Zero();
  const std::int64_t poll_every = std::max<std::int64_t>(1, 16384 / s.substeps);
  for (std::int64_t k = 0; k < s.steps; ++k) {
    if (s.interrupted && k % poll_every == poll_every - 1 && s.interrupted()) {
      log.resize(k);
      return log;
    }
    events.apply(k, plant);
    const Real t = static_cast<Real>(k) * s.dt;
    const Vec4& x = plant.state();
    const Vec2 theta = x.head<2>();
    const Vec2 measured = sensor_faults.apply(k, encoder.read(k, theta));
    const Vec2 des = desired.at(t);
    const Vec2 ahead = desired.at(t + horizon_time);
    Vec2 tau;
    if (exact) {
      const Measurement m{measured, x.tail<2>(), plant.acceleration(x, last_tau)};
      tau = controller.step_exact(t, m, des, ahead);
    } else {
      tau = controller.step(t, measured, des, ahead);
    }

    log.t[static_cast<std::size_t>(k)] = t;
    store(log.theta, k, theta);
    store(log.theta_measured, k, measured);
    store(log.theta_des, k, des);
    store(log.velocity, k, Vec2(x.tail<2>()));
    store(log.tau, k, tau);
    store<5>(log.true_params, k, as_vector(plant.params()), true);
    store(log.gains, k, plant.fault_gains());
    log_step(log, k, controller.info());

    plant.step(tau);
    store(log.tau_applied, k, plant.applied_torque());
    last_tau = tau;
    log.steps_run = k + 1;
  }
  return log;
}

ANMPC_NAMESPACE_END
