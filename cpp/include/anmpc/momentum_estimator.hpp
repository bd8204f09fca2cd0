// The momentum regressor: parameter estimation without acceleration.
//
// The generalized momentum p = M(theta) dtheta obeys, for this arm,
//   dp1/dt = h1 tau1 - mu1 dtheta1 - g1(theta) - fc1 s(dtheta1)
//   dp2/dt = h2 tau2 - c3 sin(theta2) dtheta1 (dtheta1 + dtheta2) - mu2 dtheta2 - g2(theta) - fc2 s(dtheta2),
// with p2 holding joint 2's rotor inertia too (a2 dtheta2), g a tilted
// base's gravity and fc s Coulomb friction (JointTerms), so over any
// interval [a, b] one row per joint is linear in P1 = (c1, c2, c3, mu1, fc1,
// G) / h1 and P2 = (c2, c3, mu2, a2, fc2, G(2), G(3)) / h2:
//   [D dth1, D dth2, D(cos th2 (2 dth1 + dth2)), D th1, int s(dth1), int s1, int c1, int s12, int c12] P1
//     = int tau1 dt
//   [D(dth1 + dth2), D(cos th2 dth1) + int sin th2 dth1 (dth1 + dth2) dt, D th2, D dth2, int s(dth2),
//    int s12, int c12] P2 = int tau2 dt
// (D: value at b minus value at a; s1, c12: sin th1, cos(th1 + th2), ...).
// Only velocities and angles appear, at the ends of the interval and in
// integrals (trapezoidal rule); see docs/design.md.
//
// Intervals end at the current sample and start at the oldest of a ring of
// block boundaries, so every sum is rebuilt from stored block sums: nothing is
// accumulated and subtracted, and no round-off drifts however long it runs.
// The velocities come from the kinematic filter, which smooths what the arm
// really did; the caller passes the torque through the same filter, so both
// sides of a row see the same smoothing and the identity still holds
// (filtering both sides of a linear relation).
//
// Each row enters an exponentially weighted least-squares fit whose normal
// equations are solved by a Jacobi-scaled Cholesky factorization, the two
// fits on alternate rows; a solution is produced only when the fit's
// information is well conditioned and it holds enough rows. When both joints' rows stop agreeing with the current
// solution at once, the arm has changed (a payload: a fault moves one joint's
// row only), and the fits restart from the rows that begin after the change.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <variant>

#include <Eigen/Core>

#include "anmpc/arm_model.hpp"
#include "anmpc/differentiator.hpp"
#include "anmpc/precision.hpp"
#include "anmpc/types.hpp"
#include "anmpc/window_estimator.hpp"

ANMPC_NAMESPACE_BEGIN

// Each member's unit and meaning: ANMPC_CONFIG_FIELDS (controller_config.hpp).
struct MomentumConfig {
#if defined(ANMPC_STATIC_MOMENTUM_BLOCKS)
  static constexpr int max_blocks = ANMPC_STATIC_MOMENTUM_BLOCKS;  // a microcontroller build's RAM
#else
  static constexpr int max_blocks = 64;
#endif

  Real velocity_bandwidth = 250.0;
  Real span = 0.2;
  Real block = 0.01;
  Real memory = 1.0;
  Real min_pivot = 1e-4;
  Real max_relative_error = 0.1;
  Real min_speed = 0.05;
  Real min_rows = 0.1;
  Real change_window = 0.05;
  Real change_threshold = 0.2;
  Real change_ratio = 10.0;
  Real change_history = 2.0;
  Real change_floor = 0.05;
  // Relative standard deviation of the initial estimate as a prior of the
  // fits, until the first change of the arm; 0: no prior (every parameter
  // must be pinned down by the rows alone, or the fit is not taken).
  Real prior = 0.0;
  // Joint 2's rotor inertia (JointTerms), whose initial estimate is zero:
  // the prior's standard deviation of it [kg m^2] (it has one whatever
  // `prior`: a term the arm may lack cannot be gated on its relative
  // error), 0 leaving it out of the model.
  Real armature_sd = 0.0;
  // A tilted base's gravity and Coulomb friction (JointTerms), likewise:
  // the prior's standard deviation of each of gravity's four coefficients
  // and of each joint's friction [N m], 0 leaving it out; and the width of
  // the friction's smooth sign [rad/s].
  Real gravity_sd = 0.0;
  Real coulomb_sd = 0.0;
  Real coulomb_width = 0.05;

  bool models_gravity() const noexcept { return ANMPC_ARM_TERMS && gravity_sd > 0.0; }
  bool models_coulomb() const noexcept { return ANMPC_ARM_TERMS && coulomb_sd > 0.0; }
};

// Samples per block, and blocks per interval, as the rows count them: each
// rounded to a whole number, at least one (the validation bounds the second
// by max_blocks with the same count, so that no precision's round-off of
// span / block can tell the two apart).
int momentum_block_samples(const MomentumConfig& config, Real dt) noexcept;
int momentum_interval_blocks(const MomentumConfig& config, Real dt) noexcept;

// An exponentially weighted least-squares fit of N parameters, some of which
// may be left out of the model (held at zero, their columns unused). The
// first `Motion` columns measure motion (differences of velocities and
// angles); the others (the integrals of the real arm's terms) do not, and a
// row counts as fast or slow by its motion alone.
template <int N, int Motion = N>
class ForgettingLeastSquares {
 public:
  using Row = Eigen::Matrix<Real, 1, N>;
  using Vector = Eigen::Matrix<Real, N, 1>;
  using Matrix = Eigen::Matrix<Real, N, N>;
  using Mask = std::array<bool, N>;

  // `correlated_rows`: how many consecutive rows share their information (rows
  // overlap along an interval), which inflates the naive standard errors.
  ForgettingLeastSquares(Real forgetting, Real min_pivot, Real max_relative_error,
                         Real correlated_rows, const Mask& left_out = Mask{}) noexcept
      : forgetting_(forgetting),
        min_pivot_(min_pivot),
        max_relative_error_(max_relative_error),
        correlated_rows_(correlated_rows),
        left_out_(left_out) {
    reset();
  }

  void reset() noexcept {
    information_.setZero();
    moment_.setZero();
    target_energy_ = 0.0;
    row_energy_ = 0.0;
    weight_ = 0.0;
    with_prior_ = false;
    for (int i = 0; i < N; ++i) gated_[i] = !left_out_[i];
    variance_ = -1.0;
  }

  // A Gaussian prior on the parameters: mean `mean`, standard deviations
  // `sd`, a zero sd leaving its parameter without one (and gated, below).
  // Kept until reset(): unlike the rows it is not forgotten (a prior
  // forgotten with the rows left the fits ungated and unregularised as it
  // faded: 21 % false alarms in 1,000 runs where it gave 0.8 %).
  void set_prior(const Vector& mean, const Vector& sd) noexcept {
    prior_mean_ = mean;
    with_prior_ = false;
    for (int i = 0; i < N; ++i) {
      const bool has = sd(i) > 0.0;
      prior_precision_(i) = has ? Real(1) / (sd(i) * sd(i)) : Real(0);
      gated_[i] = !has && !left_out_[i];
      with_prior_ = with_prior_ || has;
    }
    variance_ = -1.0;
  }

  Real weight() const noexcept { return weight_; }

  // Each row enters scaled to unit norm (rows whose motion is shorter than
  // `floor` are not scaled up, but down by their motion's share of it): a
  // burst of large rows, as after a fault, then weighs as many rows as it
  // holds, not as its size, and a still arm's rows, whose gravity columns
  // alone are large, weigh as little as their motion (at rest, static
  // friction holds any torque within it). A left-out parameter's column must be zero.
  void add(const Row& row, Real target, Real floor) noexcept {
    // The sums in index order, here and in residual_variance, not Eigen's
    // (which in single precision sums a 4-vector as one SIMD packet): the
    // residual variance is a difference of nearly equal sums, and in float
    // that order alone took the paper run's steady tracking from 1.1e-5 to
    // 4e-4 rad (cpp/tests/test_single_precision.cpp).
    Real energy = 0.0;
    for (int i = 0; i < Motion; ++i) energy += row(i) * row(i);
    const Real motion = energy;
    for (int i = Motion; i < N; ++i) energy += row(i) * row(i);
    // Without such columns (or with them zero) this is 1 / max(|row|, floor).
    const Real length = std::sqrt(energy);
    const Real scale = motion == energy ? 1.0 / std::max(length, floor)
                                        : std::sqrt(motion) / (length * std::max(std::sqrt(motion), floor));
    const Row unit = scale * row;
    information_ = forgetting_ * information_ + unit.transpose() * unit;
    row_energy_ = forgetting_ * row_energy_ + motion;
    moment_ = forgetting_ * moment_ + unit.transpose() * (scale * target);
    target_energy_ = forgetting_ * target_energy_ + scale * scale * target * target;
    weight_ = forgetting_ * weight_ + 1.0;
  }

  // RMS norm of the rows' motion as they came, before scaling.
  Real row_rms() const noexcept { return weight_ > 0.0 ? std::sqrt(row_energy_ / weight_) : 0.0; }

  // Solves the normal equations into `estimate` when well conditioned and
  // every gated parameter's standard error (from the fit's own residual) is
  // within max_relative_error of its value: rows that pin down only a
  // combination of the parameters, as one straight point-to-point move does,
  // give none.
  //
  // With a prior, the solution is its posterior mean: the rows' residual
  // variance (that of the last solution, or at the prior's mean at first)
  // weighs the prior against the rows, a parameter the rows do not pin
  // down stays near the prior's mean instead of vetoing the rest, and a
  // parameter with a prior is not gated (the prior bounds its spread).
  EstimateStatus solve(Vector& estimate) noexcept {
    if (!all_finite(information_) || !all_finite(moment_)) return EstimateStatus::non_finite;
    // The prior's precision on the diagonal (zero without one); a left-out
    // parameter's equation is x_i = 0.
    Vector precision = Vector::Zero();
    if (with_prior_) {
      if (!(variance_ >= 0.0)) variance_ = residual_variance(prior_mean_);
      precision = variance_ * prior_precision_;
    }
    Vector diagonal;
    Vector scale;
    for (int i = 0; i < N; ++i) {
      diagonal(i) = left_out_[i] ? Real(1) : information_(i, i) + precision(i);
      if (!(diagonal(i) > 0.0)) return EstimateStatus::filling;
      scale(i) = 1.0 / std::sqrt(diagonal(i));
    }
    const auto off_diagonal = [&](int i, int j) { return left_out_[i] || left_out_[j] ? Real(0) : information_(i, j); };
    // Cholesky of the scaled (unit-diagonal) matrix; its pivots lie in (0, 1]
    // and the smallest measures how nearly dependent the columns are.
    Matrix l;  // only its lower triangle is written and read
    for (int j = 0; j < N; ++j) {
      Real pivot = diagonal(j) * scale(j) * scale(j);
      for (int k = 0; k < j; ++k) pivot -= l(j, k) * l(j, k);
      if (!(pivot > min_pivot_)) return EstimateStatus::ill_conditioned;
      l(j, j) = std::sqrt(pivot);
      for (int i = j + 1; i < N; ++i) {
        Real v = off_diagonal(i, j) * scale(i) * scale(j);
        for (int k = 0; k < j; ++k) v -= l(i, k) * l(j, k);
        l(i, j) = v / l(j, j);
      }
    }
    Vector y;
    for (int i = 0; i < N; ++i) {
      Real v = left_out_[i] ? Real(0) : (moment_(i) + precision(i) * prior_mean_(i)) * scale(i);
      for (int k = 0; k < i; ++k) v -= l(i, k) * y(k);
      y(i) = v / l(i, i);
    }
    Vector x;
    for (int i = N - 1; i >= 0; --i) {
      Real v = y(i);
      for (int k = i + 1; k < N; ++k) v -= l(k, i) * x(k);
      x(i) = v / l(i, i);
    }
    const Vector solution = x.cwiseProduct(scale);
    if (!all_finite(solution)) return EstimateStatus::non_finite;
    const Real variance = residual_variance(solution);
    if (with_prior_) variance_ = variance;
    if (std::none_of(gated_.begin(), gated_.end(), [](bool g) { return g; })) {
      estimate = solution;
      return EstimateStatus::ok;
    }
    // diag((L L^T)^-1) via L^-1.
    Matrix inverse_l = Matrix::Zero();
    for (int i = 0; i < N; ++i) {
      inverse_l(i, i) = 1.0 / l(i, i);
      for (int j = 0; j < i; ++j) {
        Real v = 0.0;
        for (int k = j; k < i; ++k) v -= l(i, k) * inverse_l(k, j);
        inverse_l(i, j) = v / l(i, i);
      }
    }
    for (int i = 0; i < N; ++i) {
      if (!gated_[i]) continue;
      const Real spread = std::sqrt(variance * inverse_l.col(i).squaredNorm()) * scale(i);
      if (!(spread <= max_relative_error_ * std::fabs(solution(i)))) return EstimateStatus::uncertain;
    }
    estimate = solution;
    return EstimateStatus::ok;
  }

 private:
  // The rows' residual mean square at `p`, inflated by their correlation: a
  // parameter's variance is it times the inverse information.
  Real residual_variance(const Vector& p) const noexcept {
    Real cross = 0.0, quadratic = 0.0;
    for (int i = 0; i < N; ++i) {
      cross += p(i) * moment_(i);
      Real row = 0.0;
      for (int j = 0; j < N; ++j) row += information_(i, j) * p(j);
      quadratic += p(i) * row;
    }
    const Real residual = target_energy_ - 2.0 * cross + quadratic;
    return std::max(residual, Real(0.0)) / weight_ * correlated_rows_;
  }

  Real forgetting_;
  Real min_pivot_;
  Real max_relative_error_;
  Real correlated_rows_;
  Mask left_out_;
  Vector prior_mean_ = Vector::Zero();
  Vector prior_precision_ = Vector::Zero();  // 1 / sd^2, zero without a prior
  Mask gated_{};                             // in the model and without a prior
  bool with_prior_ = false;
  Real variance_ = -1.0;              // the last solution's residual variance; < 0: none yet
  Matrix information_ = Matrix::Zero();
  Vector moment_ = Vector::Zero();
  Real target_energy_ = 0.0;
  Real row_energy_ = 0.0;
  Real weight_ = 0.0;
};

// What the rows integrate for the real arm's terms: sin th1, cos th1,
// sin(th1 + th2), cos(th1 + th2), s(dth1), s(dth2) (none in a build without
// them, ANMPC_ARM_TERMS).
constexpr int arm_terms = ANMPC_ARM_TERMS ? 6 : 0;
using ArmTermValues = Eigen::Matrix<Real, arm_terms, 1>;

// The momentum rows, of Row1Params and Row2Params (as far as the build holds
// them); the first four columns of each are motion, the rest the integrals
// of the real arm's terms.
using MomentumRow1 = Eigen::Matrix<Real, 1, row1_parameters>;
using MomentumRow2 = Eigen::Matrix<Real, 1, row2_parameters>;

// The quantities of one sample whose differences and integrals make the
// momentum rows.
struct MomentumSample {
  Eigen::Matrix<Real, 7, 1> ends;  // dth1, dth2, cos th2 (2 dth1 + dth2), th1, dth1 + dth2, cos th2 dth1, th2
  Real coriolis = 0.0;             // sin th2 dth1 (dth1 + dth2), integrated along the interval
#if ANMPC_ARM_TERMS  // (a member of no size still takes its alignment's bytes, in every block)
  ArmTermValues terms = ArmTermValues::Zero();  // the real arm's terms' (arm_terms), likewise
#endif

  // `elbow` is the trig of m.theta(1). The pose's terms are zero unless
  // `gravity`; the signs, unless `coulomb_width` > 0 (the friction's smooth
  // sign's width; zero: friction not modelled).
  static MomentumSample of(const Measurement& m, const ElbowAngle& elbow, bool gravity,
                           Real coulomb_width) noexcept;
};

class MomentumRows {
 public:
  MomentumRows(Real dt, const MomentumConfig& config) noexcept;

  void reset() noexcept;

  // Adds sample k; `torque` is the effective torque applied since sample k - 1.
  // Returns true when a full-length interval ends at this sample, and fills
  // its rows and torque integrals.
  bool update(const MomentumSample& sample, const Vec2& torque, MomentumRow1& row1, MomentumRow2& row2,
              Vec2& torque_integral) noexcept;

 private:
  struct Block {
    MomentumSample start;
    Vec2 torque_sum = Vec2::Zero();  // torques applied from its start sample on
    Real coriolis_sum = 0.0;       // coriolis at its samples
#if ANMPC_ARM_TERMS
    ArmTermValues terms_sum = ArmTermValues::Zero();  // and the terms
#endif
  };

  Real dt_;
#if ANMPC_ARM_TERMS  // (the microcontroller images' RAM: no member they do not use)
  bool with_terms_;   // whether the model holds any of the real arm's terms (else their sums stay zero)
#endif
  int block_length_;  // samples per block
  int blocks_;        // blocks per interval
  std::array<Block, MomentumConfig::max_blocks> ring_{};
  int oldest_ = 0;
  int stored_ = 0;
  Block current_;
  int current_length_ = 0;
  bool primed_ = false;
  MomentumSample previous_;
  // Sums over the stored blocks, rebuilt whenever the ring changes.
  Vec2 stored_torque_ = Vec2::Zero();
  Real stored_coriolis_ = 0.0;
#if ANMPC_ARM_TERMS
  ArmTermValues stored_terms_ = ArmTermValues::Zero();
#endif
};

// The two fits, sized at build time for the terms the model holds: 4 and 4
// parameters without gravity and Coulomb friction (a2's column zero unless
// modelled), 5 and 5 with friction alone, 9 and 7 with gravity (a left-out
// term's columns zero). Each size costs what it solves (docs/performance.md):
// a model pays only for the terms it holds.
template <int N1, int N2>
struct MomentumFits {
  static constexpr int parameters1 = N1;
  static constexpr int parameters2 = N2;
  ForgettingLeastSquares<N1, 4> fit1;
  ForgettingLeastSquares<N2, 4> fit2;
};
using PaperTermFits = MomentumFits<4, 4>;
#if ANMPC_ARM_TERMS
using FrictionFits = MomentumFits<5, 5>;
using ArmTermFits = MomentumFits<9, 7>;
using AnyMomentumFits = std::variant<PaperTermFits, FrictionFits, ArmTermFits>;
#else
using AnyMomentumFits = PaperTermFits;  // the one size: no variant to dispatch on
#endif

// Both joints' rows, the two fits and their latest solutions (the rows'
// parameters).
class MomentumEstimator {
 public:
  MomentumEstimator(Real dt, const MomentumConfig& config) noexcept;

  void reset() noexcept;

  // One sample of the velocity estimate and the effective torque applied since
  // the previous one (the commanded torque times the believed fault gain),
  // through the same kinematic filter as the angle. The rows' prediction
  // errors are measured against the models in use, `model1` and `model2`,
  // when `test_changes` is set. Returns true when the fits restarted at this
  // sample (a change of the arm).
  // `elbow` is the trig of estimate.theta(1).
  bool update(const Measurement& estimate, const ElbowAngle& elbow, const Vec2& effective_torque,
              const Row1Params& model1, const Row2Params& model2, bool test_changes) noexcept;

  // The initial estimate as the fits' prior (MomentumConfig::prior, and
  // the real arm's terms' sd), until reset or the first change of the arm;
  // after a change those terms alone keep a prior, about the model in use
  // when it came: a payload changes the links, not the joint's rotor or
  // friction, and a tilted base's pull only by the payload's weight.
  void set_prior(const Row1Params& p1, const Row2Params& p2) noexcept;


  // The solutions of this step, valid when the status is ok.
  const Row1Params& p1() const noexcept { return p1_; }
  const Row2Params& p2() const noexcept { return p2_; }
  EstimateStatus status_p1() const noexcept { return status1_; }
  EstimateStatus status_p2() const noexcept { return status2_; }

 private:
  EstimateStatus gate(Real weight, Real speed) const noexcept;
  bool changed(const MomentumRow1& row1, const MomentumRow2& row2, const Vec2& integral,
               const Row1Params& model1, const Row2Params& model2) noexcept;
  void restart() noexcept;
  static AnyMomentumFits make_fits(Real dt, const MomentumConfig& config) noexcept;
  // f(fits) on the fits this model has.
  template <class F>
  void with_fits(F&& f) noexcept {
#if ANMPC_ARM_TERMS
    if (auto* friction = std::get_if<FrictionFits>(&fits_)) return f(*friction);
    if (auto* terms = std::get_if<ArmTermFits>(&fits_)) return f(*terms);
    f(*std::get_if<PaperTermFits>(&fits_));
#else
    f(fits_);
#endif
  }
  // This row into both fits, and one of them solved.
  template <class Fits>
  void fit(Fits& fits, const MomentumRow1& row1, const MomentumRow2& row2, const Vec2& integral) noexcept;
  // Both fits' priors about p1, p2: sd prior_sd1, prior_sd2 of `relative`.
  void set_priors(const Row1Params& p1, const Row2Params& p2, Real relative) noexcept;
  // The prior's sd of the real arm's terms (zero where left out), and of
  // the paper's parameters when `relative` > 0.
  Row1Params prior_sd1(const Row1Params& mean, Real relative) const noexcept;
  Row2Params prior_sd2(const Row2Params& mean, Real relative) const noexcept;

  MomentumRows rows_;
  Real armature_sd_;  // the prior's sd of a2; zero: a2 left out of the model
#if ANMPC_ARM_TERMS
  Real gravity_sd_;   // and of each gravity coefficient
  Real coulomb_sd_;   // and of each joint's Coulomb friction
  bool models_gravity_;
  Real sign_width_;  // the friction's smooth sign's width; zero: friction not modelled
#endif
  AnyMomentumFits fits_;
  Real min_speed_;
  Real min_weight_;
  Real change_decay_;
  Real change_threshold_;
  Real change_floor_;  // N m s
  Real history_decay_;
  Real change_ratio_;
  Real prior_;
  int skip_rows_;  // rows to drop after a restart: those that span the change
  int skipping_ = 0;
  Vec2 error_energy_ = Vec2::Zero();   // EW sums of squared prediction errors
  Vec2 target_energy_ = Vec2::Zero();  // and of squared targets
  Vec2 usual_error_ = Vec2::Zero();    // slow EW means of the relative squared error
  Vec2 usual_weight_ = Vec2::Zero();
  Row1Params p1_ = Row1Params::Zero();
  Row2Params p2_ = Row2Params::Zero();
  EstimateStatus status1_ = EstimateStatus::filling;
  EstimateStatus status2_ = EstimateStatus::filling;
  // Rows from one solve of a fit to its next (fit()).
  static constexpr int solve_period = 8;
  std::uint8_t turn_ = 0;  // the row's place in the turns; beside the statuses, unpadded
};

ANMPC_NAMESPACE_END
