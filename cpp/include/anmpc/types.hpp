// Fixed-size vector types shared by every stage of the core.
#pragma once

#include <limits>

#include <Eigen/Core>

#include "anmpc/precision.hpp"

ANMPC_NAMESPACE_BEGIN

using Vec2 = Eigen::Matrix<Real, 2, 1>;
using Vec3 = Eigen::Matrix<Real, 3, 1>;
using Vec4 = Eigen::Matrix<Real, 4, 1>;
using Mat2 = Eigen::Matrix<Real, 2, 2>;

// A count of consecutive periods that stops at the largest int instead of
// overflowing (2^31 periods is 25 days at 1 kHz).
constexpr int saturating_increment(int count) noexcept {
  return count < std::numeric_limits<int>::max() ? count + 1 : count;
}

ANMPC_NAMESPACE_END
