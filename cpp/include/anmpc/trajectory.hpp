// Desired joint trajectories theta_s(t).
#pragma once

#include <vector>

#include "anmpc/types.hpp"

namespace anmpc {

class Trajectory {
 public:
  virtual ~Trajectory() = default;
  virtual Vec2 at(double t) const noexcept = 0;
};

// theta_s_i(t) = offset_i + A_i (1 - cos(2 pi f_i t)): the paper scenario's path.
class CosineTrajectory final : public Trajectory {
 public:
  // Throws std::invalid_argument on a non-finite entry.
  CosineTrajectory(const Vec2& amplitude, const Vec2& frequency, const Vec2& offset);
  Vec2 at(double t) const noexcept override;

  const Vec2& amplitude() const noexcept { return amplitude_; }
  const Vec2& frequency() const noexcept { return frequency_; }
  const Vec2& offset() const noexcept { return offset_; }

 private:
  Vec2 amplitude_, frequency_, offset_;
};

// Linear interpolation in a table of samples; held constant outside its span.
class SampledTrajectory final : public Trajectory {
 public:
  // times strictly increasing and finite, at least 2; theta rows (theta1, theta2) finite.
  SampledTrajectory(std::vector<double> times, std::vector<Vec2> theta);
  Vec2 at(double t) const noexcept override;

  const std::vector<double>& times() const noexcept { return times_; }
  const std::vector<Vec2>& theta() const noexcept { return theta_; }

 private:
  std::vector<double> times_;
  std::vector<Vec2> theta_;
};

}  // namespace anmpc
