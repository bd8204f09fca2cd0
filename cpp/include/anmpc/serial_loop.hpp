// One closed-loop run of the n-joint chain on the simulated arm (host only;
// docs/nlink.md, "The closed loop"): each period the encoders read the
// plant's angles, the chain computes the torque, the plant moves under it;
// events change the arm (a payload) or an actuator's gain (a fault) at their
// periods. Every period's outcome is logged.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "anmpc/serial_chain.hpp"
#include "anmpc/serial_plant.hpp"

ANMPC_NAMESPACE_BEGIN

template <int N>
struct SerialEvent {
  using Vector = Eigen::Matrix<Real, N, 1>;
  using Parameters = typename SerialArm<N>::Parameters;
  std::int64_t period = 0;        // it acts from this period's step on
  bool changes_arm = false;       // true: the arm's parameters become `parameters`
  Parameters parameters = Parameters::Zero();
  Vector gains = Vector::Ones();  // otherwise: the actuators' gains
};

// Per period (rows) and joint (columns).
struct SerialLog {
  using Table = Eigen::Matrix<Real, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  Table theta, velocity, torque, residual, spread, statistic, h_hat;
  Eigen::Matrix<std::int8_t, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> fault;  // FaultKind
  std::vector<std::int64_t> payload_changes;
  std::vector<bool> waiting;

  void resize(Eigen::Index periods, Eigen::Index joints) {
    for (Table* t : {&theta, &velocity, &torque, &residual, &spread, &statistic, &h_hat}) t->resize(periods, joints);
    fault.resize(periods, joints);
    payload_changes.resize(static_cast<std::size_t>(periods));
    waiting.resize(static_cast<std::size_t>(periods));
  }
};

// An encoder of `counts_per_rev` counts (0: exact), read at one period.
inline Real encoder_reading(Real angle, Real counts_per_rev) noexcept {
  if (!(counts_per_rev > 0.0)) return angle;
  const Real step = two_pi / counts_per_rev;
  return step * std::round(angle / step);
}

// Runs `desired.rows()` periods from the plant's state as reset; `desired`
// and `desired_ahead` hold the path per period (and a horizon on), `events`
// sorted by period.
template <int N>
SerialLog run_serial_loop(SerialPlant<N>& plant, SerialChain<N>& chain, const SerialLog::Table& desired,
                          const SerialLog::Table& desired_ahead, const std::vector<SerialEvent<N>>& events,
                          Real counts_per_rev) {
  using Vector = Eigen::Matrix<Real, N, 1>;
  SerialLog log;
  log.resize(desired.rows(), N);
  std::size_t next_event = 0;
  for (Eigen::Index k = 0; k < desired.rows(); ++k) {
    for (; next_event < events.size() && events[next_event].period <= k; ++next_event) {
      const SerialEvent<N>& e = events[next_event];
      if (e.changes_arm) {
        plant.set_parameters(e.parameters);
      } else {
        plant.set_fault_gains(e.gains);
      }
    }
    Vector reading;
    for (int j = 0; j < N; ++j) reading(j) = encoder_reading(plant.position()(j), counts_per_rev);
    log.theta.row(k) = plant.position().transpose();
    log.velocity.row(k) = plant.velocity().transpose();
    const Vector torque = chain.update(reading, desired.row(k).transpose(), desired_ahead.row(k).transpose());
    plant.step(torque);
    const SerialVerdict<N>& v = chain.verdict();
    log.torque.row(k) = torque.transpose();
    log.residual.row(k) = v.residual.transpose();
    log.spread.row(k) = v.spread.transpose();
    log.statistic.row(k) = v.statistic.transpose();
    log.h_hat.row(k) = v.h_hat.transpose();
    for (int j = 0; j < N; ++j) log.fault(k, j) = static_cast<std::int8_t>(v.fault[static_cast<std::size_t>(j)]);
    log.payload_changes[static_cast<std::size_t>(k)] = v.payload_changes;
    log.waiting[static_cast<std::size_t>(k)] = v.waiting;
  }
  return log;
}

ANMPC_NAMESPACE_END
