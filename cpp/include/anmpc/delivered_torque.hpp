// The torque the actuator delivers, as the controller's model holds it
// (docs/design.md §12, "The actuator in the model"): the command through the
// model's whole-period delay and first-order lag, as each period's mean, the
// torque the joints received while the motion just measured happened. A
// template on the joint count: the two-link controller's (DeliveredTorque)
// and the n-joint chain's.
#pragma once

#include <array>

#include <Eigen/Core>

#include "anmpc/arm_model.hpp"
#include "anmpc/precision.hpp"

ANMPC_NAMESPACE_BEGIN

// A first-order lag over one period under a held input u, solved exactly:
// the delivered torque d goes to u + (d - u) decay, its mean over the period
// is u + (d - u) mean_weight. Both zero for no lag.
struct LagOverPeriod {
  Real decay;        // e^(-dt / lag)
  Real mean_weight;  // (lag / dt) (1 - e^(-dt / lag))
};
LagOverPeriod lag_over_period(Real lag, Real dt) noexcept;

template <int N>
class JointDeliveredTorque {
 public:
  using Vector = Eigen::Matrix<Real, N, 1>;

  // `torque_delay` in [0, ArmModel::max_torque_delay] periods, `actuator_lag`
  // [s] finite and >= 0: checked by the owner's config (check(ArmModel)).
  JointDeliveredTorque(int torque_delay, Real actuator_lag, Real dt) noexcept
      : delay_(torque_delay), lag_(lag_over_period(actuator_lag, dt)) {
    reset();
  }
  // As constructed: no command emitted yet, nothing delivered.
  void reset() noexcept {
    pending_.fill(Vector::Zero());
    next_ = 0;
    delivered_.setZero();
  }
  // The mean torque delivered over the period that `command` (emitted at its
  // start) began: the command `torque_delay` periods older, lagged. Exactly
  // the command for the ideal actuator.
  Vector over_period(const Vector& command) noexcept {
    // Inline for the ideal actuator, which every step of the paper's arm takes.
    if (ideal()) return command;
    return delayed_and_lagged(command);
  }
  // No delay and no lag: the command is what the joints receive.
  bool ideal() const noexcept { return delay_ == 0 && lag_.mean_weight == 0.0; }

 private:
  Vector delayed_and_lagged(const Vector& command) noexcept {
    Vector input = command;
    if (delay_ > 0) {
      auto& slot = pending_[static_cast<std::size_t>(next_)];
      input = slot;
      slot = command;
      next_ = next_ + 1 == delay_ ? 0 : next_ + 1;
    }
    if (lag_.mean_weight == 0.0) return input;  // no lag (for any lag > 0 the weight is > 0)
    const Vector gap = delivered_ - input;
    delivered_ = input + lag_.decay * gap;
    return input + lag_.mean_weight * gap;
  }

  int delay_;
  LagOverPeriod lag_;
  std::array<Vector, ArmModel::max_torque_delay> pending_;  // the commands not yet acting, oldest at next_
  int next_ = 0;
  Vector delivered_ = Vector::Zero();  // the lag's state at the start of the next period
};

// The two-link controller's.
using DeliveredTorque = JointDeliveredTorque<2>;

ANMPC_NAMESPACE_END
