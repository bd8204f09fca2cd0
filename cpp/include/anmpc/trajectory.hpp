// Desired joint trajectories theta_s(t).
#pragma once

#include <cstddef>
#include <vector>

#include "anmpc/precision.hpp"
#include "anmpc/types.hpp"

ANMPC_NAMESPACE_BEGIN

class Trajectory {
 public:
  virtual ~Trajectory() = default;
  virtual Vec2 at(Real t) const noexcept = 0;
};

// theta_s_i(t) = offset_i + A_i (1 - cos(2 pi f_i t)): the paper scenario's path.
class CosineTrajectory final : public Trajectory {
 public:
  // Throws std::invalid_argument on a non-finite entry.
  CosineTrajectory(const Vec2& amplitude, const Vec2& frequency, const Vec2& offset);
  Vec2 at(Real t) const noexcept override;

  const Vec2& amplitude() const noexcept { return amplitude_; }
  const Vec2& frequency() const noexcept { return frequency_; }
  const Vec2& offset() const noexcept { return offset_; }

 private:
  Vec2 amplitude_, frequency_, offset_;
};

// A table of (time, theta) knots: times finite, strictly increasing, at
// least 2; rows finite. Shared by the trajectories that pass through knots.
class KnotTable {
 public:
  // Throws std::invalid_argument naming `t` or `theta`.
  KnotTable(std::vector<Real> times, std::vector<Vec2> theta);

  // The knot interval holding t, as its first index i and the fraction w in
  // [0, 1] of the way to knot i + 1; held at the ends outside the span.
  void locate(Real t, std::size_t& i, Real& w) const noexcept;

  const std::vector<Real>& times() const noexcept { return times_; }
  const std::vector<Vec2>& theta() const noexcept { return theta_; }

 private:
  std::vector<Real> times_;
  std::vector<Vec2> theta_;
};

// Linear interpolation in a table of samples; held constant outside its span.
class SampledTrajectory final : public Trajectory {
 public:
  SampledTrajectory(std::vector<Real> times, std::vector<Vec2> theta)
      : knots_(std::move(times), std::move(theta)) {}
  Vec2 at(Real t) const noexcept override;
  const KnotTable& knots() const noexcept { return knots_; }

 private:
  KnotTable knots_;
};

// Point-to-point motion: from each knot to the next by a minimum-jerk move
// (5th-order polynomial, zero velocity and acceleration at both ends), so the
// arm is at rest at every knot; two equal knots make a rest.
class WaypointTrajectory final : public Trajectory {
 public:
  WaypointTrajectory(std::vector<Real> times, std::vector<Vec2> theta)
      : knots_(std::move(times), std::move(theta)) {}
  Vec2 at(Real t) const noexcept override;
  const KnotTable& knots() const noexcept { return knots_; }

 private:
  KnotTable knots_;
};

// theta_s_i(t) = offset_i + r(t) sum_k A_ki (sin(2 pi f_ki t + phi_ki) - sin phi_ki),
// r a minimum-jerk ramp from 0 to 1 over [0, ramp_time]: the motion starts at
// rest at `offset`. Row k of each table holds sine k for (joint 1, joint 2).
class SineSumTrajectory final : public Trajectory {
 public:
  // Throws std::invalid_argument naming the field: tables of equal, nonzero
  // length, finite; frequencies >= 0; ramp_time finite and >= 0.
  SineSumTrajectory(const Vec2& offset, std::vector<Vec2> amplitude, std::vector<Vec2> frequency,
                    std::vector<Vec2> phase, Real ramp_time);
  Vec2 at(Real t) const noexcept override;

  const Vec2& offset() const noexcept { return offset_; }
  const std::vector<Vec2>& amplitude() const noexcept { return amplitude_; }
  const std::vector<Vec2>& frequency() const noexcept { return frequency_; }
  const std::vector<Vec2>& phase() const noexcept { return phase_; }
  Real ramp_time() const noexcept { return ramp_time_; }

 private:
  Vec2 offset_;
  std::vector<Vec2> amplitude_, frequency_, phase_;
  Real ramp_time_;
};

ANMPC_NAMESPACE_END
