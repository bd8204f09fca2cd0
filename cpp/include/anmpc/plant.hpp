// The simulated arm: torque held over each control period (zero-order hold),
// state advanced by classical RK4 with a fixed number of substeps.
#pragma once

#include <cstdint>

#include "anmpc/arm_model.hpp"
#include "anmpc/precision.hpp"

ANMPC_NAMESPACE_BEGIN

class Plant {
 public:
  // Throws std::invalid_argument naming the field on bad parameters, dt or substeps.
  Plant(const ArmParams& params, Real dt, int substeps = 4);

  // State (theta1, theta2, dtheta1, dtheta2); throws on a non-finite entry.
  void reset(const Vec4& state, Real time = 0.0);
  // Advance one control period under the constant torque `tau`.
  const Vec4& step(const Vec2& tau) noexcept;

  // Both take effect at the next period boundary (the next step call).
  void set_params(const ArmParams& params);
  void set_fault_gains(const Vec2& gains);

  // The joints' acceleration under `tau` with the current parameters and fault gains.
  Vec2 acceleration(const Vec4& state, const Vec2& tau) const noexcept;

  const Vec4& state() const noexcept { return state_; }
  Real time() const noexcept { return start_time_ + static_cast<Real>(steps_) * dt_; }
  const ArmParams& params() const noexcept { return params_; }
  const Vec2& fault_gains() const noexcept { return gains_; }
  Real dt() const noexcept { return dt_; }
  int substeps() const noexcept { return substeps_; }

 private:
  ArmParams params_;
  Vec2 gains_ = Vec2::Ones();
  Real dt_;
  int substeps_;
  Vec4 state_ = Vec4::Zero();
  Real start_time_ = 0.0;
  std::int64_t steps_ = 0;  // time from a step count, so it does not drift
};

ANMPC_NAMESPACE_END
