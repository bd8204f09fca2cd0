// The torque the actuator delivers, as the controller's model holds it
// (docs/design.md §12, "The actuator in the model"): the command through the
// model's whole-period delay and first-order lag, as each period's mean, the
// torque the joints received while the motion just measured happened.
#pragma once

#include <array>

#include "anmpc/arm_model.hpp"
#include "anmpc/precision.hpp"
#include "anmpc/types.hpp"

ANMPC_NAMESPACE_BEGIN

class DeliveredTorque {
 public:
  DeliveredTorque(const ArmModel& model, Real dt) noexcept;
  // As constructed: no command emitted yet, nothing delivered.
  void reset() noexcept;
  // The mean torque delivered over the period that `command` (emitted at its
  // start) began: the command `torque_delay` periods older, lagged. Exactly
  // the command for the ideal actuator.
  Vec2 over_period(const Vec2& command) noexcept {
    // Inline for the ideal actuator, which every step of the paper's arm takes.
    if (ideal()) return command;
    return delayed_and_lagged(command);
  }
  // No delay and no lag: the command is what the joints receive.
  bool ideal() const noexcept { return delay_ == 0 && mean_weight_ == 0.0; }

 private:
  Vec2 delayed_and_lagged(const Vec2& command) noexcept;

  int delay_;
  // The lag over one period under a held input u, solved exactly: the
  // delivered torque d goes to u + (d - u) decay_, its mean over the period
  // is u + (d - u) mean_weight_.
  Real decay_;
  Real mean_weight_;
  std::array<Vec2, ArmModel::max_torque_delay> pending_;  // the commands not yet acting, oldest at next_
  int next_ = 0;
  Vec2 delivered_ = Vec2::Zero();  // the lag's state at the start of the next period
};

ANMPC_NAMESPACE_END
