// Reference trajectory with a time-variant time coefficient (5)-(7).
#pragma once

#include <cmath>

#include "anmpc/precision.hpp"

ANMPC_NAMESPACE_BEGIN

enum class Sigmoid { bipolar, logistic };
constexpr const char* sigmoid_names[] = {"bipolar", "logistic"};

// sigma of (7): bipolar tanh(e / (2 beta)) is 0 at zero error; logistic is 1/2 there.
inline Real sigmoid(Sigmoid kind, Real error_magnitude, Real beta) noexcept {
  if (kind == Sigmoid::bipolar) return std::tanh(error_magnitude / (2.0 * beta));
  return 1.0 / (1.0 + std::exp(-error_magnitude / beta));
}

// T_i(k) of (7).
inline Real time_coefficient(Sigmoid kind, Real error, Real t_min, Real t_max,
                               Real beta) noexcept {
  return (t_max - t_min) * sigmoid(kind, std::fabs(error), beta) + t_min;
}

// R_i(k+H) of (5) with the erratum: it leads to the desired value at k+H.
// T = 0 means the reference jumps to the desired value (exp(-inf) = 0), with no division.
inline Real reference_point(Real desired_ahead, Real error, Real time_coeff,
                              Real horizon_time) noexcept {
  const Real decay = time_coeff > 0.0 ? std::exp(-horizon_time / time_coeff) : 0.0;
  return desired_ahead - decay * error;
}

ANMPC_NAMESPACE_END
