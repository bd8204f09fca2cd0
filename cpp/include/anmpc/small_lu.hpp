// LU factorization with partial pivoting for the estimators' 4x4 and 3x3
// windows. It performs the operations of Eigen's PartialPivLU, in the same
// order (the same pivot choice, elimination, pairwise products and sums), so
// its determinant and solution are bit-identical to Eigen's: the windows are
// often near-singular and amplify any change of rounding (docs/design.md §5).
// It leaves out what the estimators never use (the matrix's L1 norm, the
// permutation matrix) and Eigen's generic dispatch, which cost about half of
// the estimator's instructions.
#pragma once

#include <cmath>
#include <utility>

#include <Eigen/Core>

#include "anmpc/precision.hpp"

ANMPC_NAMESPACE_BEGIN

namespace detail {

// Eigen's reduction order for a fixed-size sum or product of n <= 4 terms: the
// two halves reduced apart (n / 2 terms in the first), then combined.
template <bool Product>
inline Real reduce(const Real* t, int n) noexcept {
  const auto op = [](Real a, Real b) { return Product ? a * b : a + b; };
  switch (n) {
    case 1: return t[0];
    case 2: return op(t[0], t[1]);
    case 3: return op(t[0], op(t[1], t[2]));
    default: return op(op(t[0], t[1]), op(t[2], t[3]));
  }
}

}  // namespace detail

template <int N>
class SmallLU {
  static_assert(N >= 2 && N <= 4, "the reduction order is written out for up to 4 terms");

 public:
  using Matrix = Eigen::Matrix<Real, N, N>;
  using Vector = Eigen::Matrix<Real, N, 1>;

  explicit SmallLU(const Matrix& a) noexcept : lu_(a) {
    for (int k = 0; k + 1 < N; ++k) {
      // The first row of the largest |entry| at or below the diagonal.
      int pivot = k;
      Real biggest = std::fabs(lu_(k, k));
      for (int i = k + 1; i < N; ++i) {
        const Real score = std::fabs(lu_(i, k));
        if (score > biggest) {
          biggest = score;
          pivot = i;
        }
      }
      pivot_[k] = pivot;
      if (biggest != 0.0) {
        if (pivot != k) lu_.row(k).swap(lu_.row(pivot));
        for (int i = k + 1; i < N; ++i) lu_(i, k) /= lu_(k, k);
      }
      // A zero pivot column is eliminated unscaled, as Eigen does.
      for (int j = k + 1; j < N; ++j) {
        for (int i = k + 1; i < N; ++i) lu_(i, j) -= lu_(i, k) * lu_(k, j);
      }
    }
  }

  // |det A|: the product of U's diagonal (the row swaps change only the sign).
  Real abs_determinant() const noexcept {
    Real diagonal[N];
    for (int i = 0; i < N; ++i) diagonal[i] = lu_(i, i);
    return std::fabs(detail::reduce<true>(diagonal, N));
  }

  // A x = b: the row swaps applied to b, then L (unit diagonal) and U
  // substituted row by row.
  Vector solve(const Vector& b) const noexcept {
    Vector x = b;
    for (int k = 0; k + 1 < N; ++k) std::swap(x(k), x(pivot_[k]));
    Real terms[N];
    for (int i = 1; i < N; ++i) {
      for (int j = 0; j < i; ++j) terms[j] = lu_(i, j) * x(j);
      x(i) -= detail::reduce<false>(terms, i);
    }
    for (int i = N - 1; i >= 0; --i) {
      if (i + 1 < N) {
        for (int j = i + 1; j < N; ++j) terms[j - i - 1] = lu_(i, j) * x(j);
        x(i) -= detail::reduce<false>(terms, N - 1 - i);
      }
      x(i) /= lu_(i, i);
    }
    return x;
  }

 private:
  Matrix lu_;
  int pivot_[N > 1 ? N - 1 : 1] = {};
};

ANMPC_NAMESPACE_END
