#include "anmpc/simulator.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace anmpc {

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// The first control period k with k dt >= time, tolerating the rounding of a
// time given as a multiple of dt.
std::int64_t first_step_at(double time, double dt) {
  return static_cast<std::int64_t>(std::ceil(time / dt - 1e-9));
}

template <class Event>
std::int64_t step_of(const Event& e, double dt) {
  return first_step_at(e.time, dt);
}

template <class Event>
void require_sorted(const std::vector<Event>& events, const char* what) {
  for (std::size_t i = 0; i < events.size(); ++i) {
    if (!std::isfinite(events[i].time) || events[i].time < 0.0) {
      throw std::invalid_argument(std::string(what) + ": event time must be finite and >= 0");
    }
    if (i > 0 && events[i].time < events[i - 1].time) {
      throw std::invalid_argument(std::string(what) + ": events must be sorted by time");
    }
  }
}

void store(std::vector<double>& column, std::int64_t k, const Vec2& x) {
  column[static_cast<std::size_t>(2 * k)] = x(0);
  column[static_cast<std::size_t>(2 * k + 1)] = x(1);
}

template <int N>
void store(std::vector<double>& column, std::int64_t k, const Eigen::Matrix<double, N, 1>& x,
           bool valid) {
  for (int i = 0; i < N; ++i) column[static_cast<std::size_t>(N * k + i)] = valid ? x(i) : nan;
}

Eigen::Matrix<double, 5, 1> as_vector(const ArmParams& p) {
  Eigen::Matrix<double, 5, 1> x;
  x << p.c1, p.c2, p.c3, p.mu1, p.mu2;
  return x;
}

}  // namespace

void SimulationLog::resize(std::int64_t steps) {
  const auto n = static_cast<std::size_t>(steps);
  for (auto* column : {&theta, &theta_measured, &theta_des, &velocity, &tau, &gains, &v, &statistic,
                       &h_hat, &residual}) {
    column->assign(2 * n, 0.0);
  }
  t.assign(n, 0.0);
  estimate.assign(5 * n, 0.0);
  true_params.assign(5 * n, 0.0);
  raw_p1.assign(4 * n, 0.0);
  raw_p2.assign(3 * n, 0.0);
  fault.assign(2 * n, 0);
  fault_kind.assign(2 * n, 0);
  mode.assign(n, 0);
  reason.assign(n, 0);
}

SimulationLog simulate(const SimulationSetup& s) {
  if (s.steps < 1) throw std::invalid_argument("duration: must be at least one control period");
  if (!s.desired) throw std::invalid_argument("desired: no trajectory");
  if (s.controller.dt != s.dt) throw std::invalid_argument("controller.dt: must equal dt");
  require_sorted(s.param_changes, "param_changes");
  require_sorted(s.faults, "faults");
  for (const auto& f : s.faults) {
    if (f.joint != 1 && f.joint != 2) throw std::invalid_argument("joint: must be 1 or 2");
  }
  for (const auto& f : s.sensor_faults) {
    if (f.joint != 1 && f.joint != 2) throw std::invalid_argument("joint: must be 1 or 2");
    if (!std::isfinite(f.time) || f.time < 0.0 || !std::isfinite(f.duration) || !(f.duration > 0.0)) {
      throw std::invalid_argument("sensor_faults: time must be finite and >= 0, duration > 0");
    }
  }

  Plant plant(s.plant_params, s.dt, s.substeps);
  Encoder encoder(s.sensor);
  Controller controller(s.controller, s.initial_estimate);
  const Trajectory& desired = *s.desired;
  const double horizon_time = s.controller.horizon_time();
  const bool exact = s.controller.differentiation == Differentiation::exact;

  Vec4 start;
  start << desired.at(0.0), 0.0, 0.0;
  plant.reset(start);

  SimulationLog log;
  log.resize(s.steps);
  std::size_t next_change = 0;
  std::size_t next_fault = 0;
  // Per sensor fault: its first and one-past-last step, and the angle it froze at.
  struct ActiveSensorFault {
    std::int64_t begin, end;
    double held = 0.0;
  };
  std::vector<ActiveSensorFault> sensor_windows;
  for (const auto& f : s.sensor_faults) {
    sensor_windows.push_back({step_of(f, s.dt), first_step_at(f.time + f.duration, s.dt)});
  }
  Vec2 last_tau = Vec2::Zero();
  for (std::int64_t k = 0; k < s.steps; ++k) {
    while (next_change < s.param_changes.size() &&
           step_of(s.param_changes[next_change], s.dt) <= k) {
      plant.set_params(s.param_changes[next_change++].params);
    }
    while (next_fault < s.faults.size() && step_of(s.faults[next_fault], s.dt) <= k) {
      const ActuatorFaultEvent& f = s.faults[next_fault++];
      Vec2 gains = plant.fault_gains();
      gains(f.joint - 1) = f.gain;
      plant.set_fault_gains(gains);
    }
    const double t = static_cast<double>(k) * s.dt;
    const Vec4& x = plant.state();
    const Vec2 theta = x.head<2>();
    Vec2 measured = encoder.read(k, theta);
    for (std::size_t i = 0; i < sensor_windows.size(); ++i) {
      ActiveSensorFault& w = sensor_windows[i];
      const int j = s.sensor_faults[i].joint - 1;
      if (k == w.begin) w.held = measured(j);
      if (k < w.begin || k >= w.end) continue;
      measured(j) = s.sensor_faults[i].kind == SensorFault::stuck ? w.held : nan;
    }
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
    store<5>(log.estimate, k, as_vector(controller.estimate()), true);
    store<5>(log.true_params, k, as_vector(plant.params()), true);
    store(log.gains, k, plant.fault_gains());
    store(log.v, k, controller.v());
    store(log.statistic, k, controller.statistic());
    store(log.h_hat, k, controller.h_hat());
    store(log.residual, k, controller.residual());
    store<4>(log.raw_p1, k, controller.raw_p1(), controller.status_p1() == EstimateStatus::ok);
    store<3>(log.raw_p2, k, controller.raw_p2(), controller.status_p2() == EstimateStatus::ok);
    for (int i = 0; i < 2; ++i) {
      log.fault[static_cast<std::size_t>(2 * k + i)] = controller.fault(i);
      log.fault_kind[static_cast<std::size_t>(2 * k + i)] =
          static_cast<std::uint8_t>(controller.fault_kind(i));
    }
    log.mode[static_cast<std::size_t>(k)] = static_cast<std::uint8_t>(controller.mode());
    log.reason[static_cast<std::size_t>(k)] = static_cast<std::uint8_t>(controller.reason());

    plant.step(tau);
    last_tau = tau;
  }
  return log;
}

}  // namespace anmpc
