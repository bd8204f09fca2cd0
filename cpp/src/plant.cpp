#include "anmpc/plant.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace anmpc {

namespace {
void require_physical(const ArmParams& params) {
  const std::string error = validation_error(params);
  if (!error.empty()) throw std::invalid_argument(error);
}
}  // namespace

Plant::Plant(const ArmParams& params, double dt, int substeps)
    : params_(params), dt_(dt), substeps_(substeps) {
  require_physical(params);
  if (!(std::isfinite(dt) && dt > 0.0)) {
    throw std::invalid_argument("dt: must be finite and > 0 (got " + std::to_string(dt) + ")");
  }
  if (substeps < 1) {
    throw std::invalid_argument("substeps: must be >= 1 (got " + std::to_string(substeps) + ")");
  }
}

void Plant::reset(const Vec4& state, double time) {
  if (!state.allFinite()) throw std::invalid_argument("state: every entry must be finite");
  if (!std::isfinite(time)) throw std::invalid_argument("time: must be finite");
  state_ = state;
  start_time_ = time;
  steps_ = 0;
}

void Plant::set_params(const ArmParams& params) {
  require_physical(params);
  params_ = params;
}

void Plant::set_fault_gains(const Vec2& gains) {
  for (int i = 0; i < 2; ++i) {
    if (!(gains(i) >= 0.0 && gains(i) <= 1.0)) {
      throw std::invalid_argument("h" + std::to_string(i + 1) + ": fault gain must be in [0, 1] (got " +
                                  std::to_string(gains(i)) + ")");
    }
  }
  gains_ = gains;
}

Vec2 Plant::acceleration(const Vec4& x, const Vec2& tau) const noexcept {
  return forward_dynamics(params_, ElbowAngle(x(1)), x.tail<2>(), gains_.cwiseProduct(tau));
}

Vec4 Plant::derivative(const Vec4& x, const Vec2& tau) const noexcept {
  Vec4 dx;
  dx << x.tail<2>(), acceleration(x, tau);
  return dx;
}

const Vec4& Plant::step(const Vec2& tau) noexcept {
  const double h = dt_ / substeps_;
  Vec4 x = state_;
  for (int i = 0; i < substeps_; ++i) {
    const Vec4 k1 = derivative(x, tau);
    const Vec4 k2 = derivative(x + 0.5 * h * k1, tau);
    const Vec4 k3 = derivative(x + 0.5 * h * k2, tau);
    const Vec4 k4 = derivative(x + h * k3, tau);
    x += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  state_ = x;
  ++steps_;
  return state_;
}

}  // namespace anmpc
