#include "anmpc/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

ANMPC_NAMESPACE_BEGIN

namespace {

// 10 s^3 - 15 s^4 + 6 s^5: the minimum-jerk blend from 0 to 1 over s in [0, 1].
Real minimum_jerk(Real s) noexcept { return s * s * s * (10.0 + s * (-15.0 + 6.0 * s)); }

bool all_finite(const std::vector<Vec2>& rows) {
  for (const Vec2& row : rows) {
    if (!row.allFinite()) return false;
  }
  return true;
}

}  // namespace

KnotTable::KnotTable(std::vector<Real> times, std::vector<Vec2> theta)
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
  }
  if (!all_finite(theta_)) throw std::invalid_argument("theta: must be finite");
}

void KnotTable::locate(Real t, std::size_t& i, Real& w) const noexcept {
  if (!(t > times_.front())) {
    i = 0;
    w = 0.0;
    return;
  }
  if (!(t < times_.back())) {
    i = times_.size() - 2;
    w = 1.0;
    return;
  }
  const auto upper = std::upper_bound(times_.begin(), times_.end(), t);
  i = static_cast<std::size_t>(upper - times_.begin()) - 1;
  w = (t - times_[i]) / (times_[i + 1] - times_[i]);
}

Vec2 SampledTrajectory::at(Real t) const noexcept {
  std::size_t i;
  Real w;
  knots_.locate(t, i, w);
  const std::vector<Vec2>& theta = knots_.theta();
  return (1.0 - w) * theta[i] + w * theta[i + 1];
}

Vec2 WaypointTrajectory::at(Real t) const noexcept {
  std::size_t i;
  Real w;
  knots_.locate(t, i, w);
  const std::vector<Vec2>& theta = knots_.theta();
  return theta[i] + minimum_jerk(w) * (theta[i + 1] - theta[i]);
}

SineSumTrajectory::SineSumTrajectory(const Vec2& offset, std::vector<Vec2> amplitude,
                                     std::vector<Vec2> frequency, std::vector<Vec2> phase,
                                     Real ramp_time)
    : offset_(offset),
      amplitude_(std::move(amplitude)),
      frequency_(std::move(frequency)),
      phase_(std::move(phase)),
      ramp_time_(ramp_time) {
  if (!offset_.allFinite()) throw std::invalid_argument("offset: must be finite");
  if (amplitude_.empty()) throw std::invalid_argument("amplitude: needs at least one sine");
  if (frequency_.size() != amplitude_.size() || phase_.size() != amplitude_.size()) {
    throw std::invalid_argument("frequency: amplitude, frequency and phase need one row per sine");
  }
  if (!all_finite(amplitude_)) throw std::invalid_argument("amplitude: must be finite");
  if (!all_finite(frequency_)) throw std::invalid_argument("frequency: must be finite");
  for (const Vec2& f : frequency_) {
    if ((f.array() < 0.0).any()) throw std::invalid_argument("frequency: must be >= 0");
  }
  if (!all_finite(phase_)) throw std::invalid_argument("phase: must be finite");
  if (!(std::isfinite(ramp_time_) && ramp_time_ >= 0.0)) {
    throw std::invalid_argument("ramp_time: must be finite and >= 0");
  }
}

Vec2 SineSumTrajectory::at(Real t) const noexcept {
  const Real ramp =
      !(t < ramp_time_) ? 1.0 : (t > 0.0 ? minimum_jerk(t / ramp_time_) : 0.0);
  Vec2 sum = Vec2::Zero();
  for (std::size_t k = 0; k < amplitude_.size(); ++k) {
    for (int i = 0; i < 2; ++i) {
      sum(i) += amplitude_[k](i) *
                (std::sin(two_pi * frequency_[k](i) * t + phase_[k](i)) - std::sin(phase_[k](i)));
    }
  }
  return offset_ + ramp * sum;
}

ANMPC_NAMESPACE_END
