#include "anmpc/delivered_torque.hpp"

#include <cmath>

ANMPC_NAMESPACE_BEGIN

namespace {

struct LagOverPeriod {
  Real decay;        // e^(-dt / lag)
  Real mean_weight;  // (lag / dt) (1 - e^(-dt / lag))
};

LagOverPeriod lag_over_period(Real lag, Real dt) noexcept {
  if (!(lag > 0.0)) return {0.0, 0.0};
  return {std::exp(-dt / lag), lag / dt * -std::expm1(-dt / lag)};
}

}  // namespace

DeliveredTorque::DeliveredTorque(const ArmModel& model, Real dt) noexcept : delay_(model.torque_delay) {
  const LagOverPeriod lag = lag_over_period(model.actuator_lag, dt);
  decay_ = lag.decay;
  mean_weight_ = lag.mean_weight;
  reset();
}

void DeliveredTorque::reset() noexcept {
  pending_.fill(Vec2::Zero());
  next_ = 0;
  delivered_.setZero();
}

Vec2 DeliveredTorque::delayed_and_lagged(const Vec2& command) noexcept {
  Vec2 input = command;
  if (delay_ > 0) {
    auto& slot = pending_[static_cast<std::size_t>(next_)];
    input = slot;
    slot = command;
    next_ = next_ + 1 == delay_ ? 0 : next_ + 1;
  }
  if (mean_weight_ == 0.0) return input;  // no lag (for any lag > 0 the weight is > 0)
  const Vec2 gap = delivered_ - input;
  delivered_ = input + decay_ * gap;
  return input + mean_weight_ * gap;
}

ANMPC_NAMESPACE_END
