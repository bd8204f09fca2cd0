// Reference trajectory with a time-variant time coefficient (5)-(7).
#pragma once

#include <cmath>

namespace anmpc {

enum class Sigmoid { bipolar, logistic };
constexpr const char* sigmoid_names[] = {"bipolar", "logistic"};

// sigma of (7): bipolar tanh(e / (2 beta)) is 0 at zero error; logistic is 1/2 there.
inline double sigmoid(Sigmoid kind, double error_magnitude, double beta) noexcept {
  if (kind == Sigmoid::bipolar) return std::tanh(error_magnitude / (2.0 * beta));
  return 1.0 / (1.0 + std::exp(-error_magnitude / beta));
}

// T_i(k) of (7).
inline double time_coefficient(Sigmoid kind, double error, double t_min, double t_max,
                               double beta) noexcept {
  return (t_max - t_min) * sigmoid(kind, std::fabs(error), beta) + t_min;
}

// R_i(k+H) of (5) with the erratum: it leads to the desired value at k+H.
// T = 0 means the reference jumps to the desired value (exp(-inf) = 0), with no division.
inline double reference_point(double desired_ahead, double error, double time_coeff,
                              double horizon_time) noexcept {
  const double decay = time_coeff > 0.0 ? std::exp(-horizon_time / time_coeff) : 0.0;
  return desired_ahead - decay * error;
}

}  // namespace anmpc
