// Parameter estimation (13)-(18): an exact solve of the last N regressor rows
// against the torques paired with them, on fixed-size types (N = 4 for joint 1,
// N = 3 for joint 2).
#pragma once

#include <cmath>

#include <Eigen/Core>

#include "anmpc/precision.hpp"
#include "anmpc/small_lu.hpp"
#include "anmpc/types.hpp"

ANMPC_NAMESPACE_BEGIN

enum class EstimateStatus {
  ok,
  filling,          // fewer than N rows since reset
  low_torque,       // every |u| in the window below tau_min
  ill_conditioned,  // singular, or the Hadamard proxy of the condition number above cond_max
  non_finite,
  low_excitation,   // momentum chain: the fit's rows hold too little motion
  uncertain,        // momentum chain: some parameter's standard error is too large
  stopped,          // SAFE_STOP: the step estimated nothing
};
constexpr const char* estimate_status_names[] = {"ok", "filling", "low_torque", "ill_conditioned",
                                                 "non_finite", "low_excitation", "uncertain", "stopped"};

template <int N>
class WindowEstimator {
 public:
  using Row = Eigen::Matrix<Real, 1, N>;
  using Vector = Eigen::Matrix<Real, N, 1>;
  using Matrix = Eigen::Matrix<Real, N, N>;

  WindowEstimator(Real tau_min, Real cond_max) noexcept
      : tau_min_(tau_min), cond_max_(cond_max) {}

  void reset() noexcept { rows_seen_ = 0; }

  // Rows live in a circular buffer: row order does not change the solution.
  void push(const Row& row, Real torque) noexcept {
    rows_.row(next_) = row;
    torques_(next_) = torque;
    next_ = (next_ + 1) % N;
    if (rows_seen_ < N) ++rows_seen_;
  }

  // Solves the window into `estimate` (P_i of (15), (18)); leaves it untouched
  // unless the status is ok.
  EstimateStatus solve(Vector& estimate) const noexcept {
    if (rows_seen_ < N) return EstimateStatus::filling;
    if (!all_finite(rows_) || !all_finite(torques_)) return EstimateStatus::non_finite;
    if (torques_.cwiseAbs().maxCoeff() < tau_min_) return EstimateStatus::low_torque;
    // Hadamard's inequality: |det A| <= prod ||row_i||, with equality for
    // orthogonal rows. The ratio is a scale-free proxy for 1 / cond(A).
    const Real row_norms = rows_.rowwise().norm().prod();
    const SmallLU<N> lu(rows_);
    const Real det = lu.abs_determinant();
    if (!(det > 0.0) || row_norms > cond_max_ * det) return EstimateStatus::ill_conditioned;
    const Vector solution = lu.solve(torques_);
    if (!all_finite(solution)) return EstimateStatus::non_finite;
    estimate = solution;
    return EstimateStatus::ok;
  }

 private:
  Real tau_min_;
  Real cond_max_;
  Matrix rows_ = Matrix::Zero();
  Vector torques_ = Vector::Zero();
  int next_ = 0;
  int rows_seen_ = 0;
};

ANMPC_NAMESPACE_END
