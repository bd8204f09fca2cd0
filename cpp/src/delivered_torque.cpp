#include "anmpc/delivered_torque.hpp"

#include <cmath>

ANMPC_NAMESPACE_BEGIN

LagOverPeriod lag_over_period(Real lag, Real dt) noexcept {
  if (!(lag > 0.0)) return {0.0, 0.0};
  return {std::exp(-dt / lag), lag / dt * -std::expm1(-dt / lag)};
}

ANMPC_NAMESPACE_END
