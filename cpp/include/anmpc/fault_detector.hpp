// Fault detection (21)-(23): P_i carries 1/h_i, so a failed actuator makes the
// sum of the filtered estimates' magnitudes blow up.
#pragma once

#include <array>

#include "anmpc/precision.hpp"
#include "anmpc/types.hpp"

ANMPC_NAMESPACE_BEGIN

class FaultDetector {
 public:
  FaultDetector(const Vec2& thresholds, int confirm_steps) noexcept
      : thresholds_(thresholds), confirm_steps_(confirm_steps) {}

  void reset() noexcept {
    v_.setZero();
    streak_ = {0, 0};
    fault_ = {false, false};
  }

  // p1 = (c1, c2, c3, mu1) / h1 and p2 = (c2, c3, mu2) / h2, mode-filtered.
  // A flag rises after confirm_steps consecutive exceedances and latches.
  void update(const Vec4& p1, const Vec3& p2) noexcept {
    v_ << p1.cwiseAbs().sum(), p2.cwiseAbs().sum();
    for (int i = 0; i < 2; ++i) {
      streak_[i] = v_(i) > thresholds_(i) ? saturating_increment(streak_[i]) : 0;
      if (streak_[i] >= confirm_steps_) fault_[i] = true;
    }
  }

  const Vec2& v() const noexcept { return v_; }
  const Vec2& thresholds() const noexcept { return thresholds_; }
  bool fault(int joint_index) const noexcept { return fault_[joint_index]; }
  bool any_fault() const noexcept { return fault_[0] || fault_[1]; }

 private:
  Vec2 thresholds_;
  int confirm_steps_;
  Vec2 v_ = Vec2::Zero();
  std::array<int, 2> streak_{0, 0};
  std::array<bool, 2> fault_{false, false};
};

ANMPC_NAMESPACE_END
