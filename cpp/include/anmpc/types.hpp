// Fixed-size vector types shared by every stage of the core.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Core>

#include "anmpc/precision.hpp"

ANMPC_NAMESPACE_BEGIN

using Vec2 = Eigen::Matrix<Real, 2, 1>;
using Vec3 = Eigen::Matrix<Real, 3, 1>;
using Vec4 = Eigen::Matrix<Real, 4, 1>;
using Mat2 = Eigen::Matrix<Real, 2, 2>;

constexpr Real two_pi = 6.283185307179586;

// A count of consecutive periods that stops at the largest int instead of
// overflowing (2^31 periods is 25 days at 1 kHz).
constexpr int saturating_increment(int count) noexcept {
  return count < std::numeric_limits<int>::max() ? count + 1 : count;
}

// A time in periods, rounded, at least 1 and at most 10^9 (11.6 days at
// 1 kHz): bounded first, so that the rounding stays defined for any config
// the validation is still to refuse (a zero dt, a huge span or confirm time).
inline int periods_at_least_one(Real periods) noexcept {
  return std::max(1, static_cast<int>(std::lround(std::fmin(periods, 1e9))));
}

// Whether every entry is finite, as Eigen's allFinite() tells, with one sum
// instead of a compare and a branch per entry: x * 0 is (+-)0 for a finite x
// and NaN for an infinite or NaN one. It pays on matrices (the estimators'
// 3x3 and 4x4); on a Vec2, allFinite() is as cheap. (Like allFinite(), it
// needs IEEE arithmetic: not under -ffinite-math-only, which the core is never
// built with.)
template <typename Derived>
bool all_finite(const Eigen::DenseBase<Derived>& x) noexcept {
  return (x.derived().array() * Real(0)).sum() == Real(0);
}

ANMPC_NAMESPACE_END
