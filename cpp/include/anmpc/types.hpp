// Fixed-size vector types shared by every stage of the core.
#pragma once

#include <limits>

#include <Eigen/Core>

namespace anmpc {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Vec4 = Eigen::Vector4d;
using Mat2 = Eigen::Matrix2d;

// A count of consecutive periods that stops at the largest int instead of
// overflowing (2^31 periods is 25 days at 1 kHz).
constexpr int saturating_increment(int count) noexcept {
  return count < std::numeric_limits<int>::max() ? count + 1 : count;
}

}  // namespace anmpc
