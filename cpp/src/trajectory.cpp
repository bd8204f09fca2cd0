#include "anmpc/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace anmpc {

CosineTrajectory::CosineTrajectory(const Vec2& amplitude, const Vec2& frequency,
                                   const Vec2& offset)
    : amplitude_(amplitude), frequency_(frequency), offset_(offset) {
  if (!amplitude.allFinite()) throw std::invalid_argument("amplitude: must be finite");
  if (!frequency.allFinite()) throw std::invalid_argument("frequency: must be finite");
  if (!offset.allFinite()) throw std::invalid_argument("offset: must be finite");
}

Vec2 CosineTrajectory::at(double t) const noexcept {
  constexpr double two_pi = 6.283185307179586;
  Vec2 out;
  for (int i = 0; i < 2; ++i) {
    out(i) = offset_(i) + amplitude_(i) * (1.0 - std::cos(two_pi * frequency_(i) * t));
  }
  return out;
}

SampledTrajectory::SampledTrajectory(std::vector<double> times, std::vector<Vec2> theta)
    : times_(std::move(times)), theta_(std::move(theta)) {
  if (times_.size() < 2) throw std::invalid_argument("t: needs at least 2 samples");
  if (theta_.size() != times_.size()) {
    throw std::invalid_argument("theta: needs one row (theta1, theta2) per time (" +
                                std::to_string(times_.size()) + " times, " +
                                std::to_string(theta_.size()) + " rows)");
  }
  for (std::size_t i = 0; i < times_.size(); ++i) {
    if (!std::isfinite(times_[i])) throw std::invalid_argument("t: must be finite");
    if (i > 0 && !(times_[i] > times_[i - 1])) {
      throw std::invalid_argument("t: must be strictly increasing");
    }
    if (!theta_[i].allFinite()) throw std::invalid_argument("theta: must be finite");
  }
}

Vec2 SampledTrajectory::at(double t) const noexcept {
  if (!(t > times_.front())) return theta_.front();
  if (!(t < times_.back())) return theta_.back();
  const auto upper = std::upper_bound(times_.begin(), times_.end(), t);
  const std::size_t i = static_cast<std::size_t>(upper - times_.begin());
  const double w = (t - times_[i - 1]) / (times_[i] - times_[i - 1]);
  return (1.0 - w) * theta_[i - 1] + w * theta_[i];
}

}  // namespace anmpc
