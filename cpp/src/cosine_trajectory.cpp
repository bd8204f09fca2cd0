// The paper's desired path; apart from the other trajectories (trajectory.cpp),
// which keep their knots on the heap, so that a microcontroller build has it alone.
#include <cmath>

#include "anmpc/trajectory.hpp"
#include "anmpc/validation.hpp"

ANMPC_NAMESPACE_BEGIN

CosineTrajectory::CosineTrajectory(const Vec2& amplitude, const Vec2& frequency,
                                   const Vec2& offset)
    : amplitude_(amplitude), frequency_(frequency), offset_(offset) {
  // Refused (validation.hpp): host builds throw; builds without exceptions hold still at 0.
  const bool bad = refused(amplitude.allFinite() ? Issue{} : Issue{"amplitude", "must be finite", amplitude.sum()}) ||
                   refused(frequency.allFinite() ? Issue{} : Issue{"frequency", "must be finite", frequency.sum()}) ||
                   refused(offset.allFinite() ? Issue{} : Issue{"offset", "must be finite", offset.sum()});
  if (bad) amplitude_ = frequency_ = offset_ = Vec2::Zero();
}

Vec2 CosineTrajectory::at(Real t) const noexcept {
  Vec2 out;
  for (int i = 0; i < 2; ++i) {
    out(i) = offset_(i) + amplitude_(i) * (1.0 - std::cos(two_pi * frequency_(i) * t));
  }
  return out;
}

ANMPC_NAMESPACE_END
