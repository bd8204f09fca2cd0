#include "anmpc/momentum_estimator.hpp"

#include <algorithm>
#include <cmath>

ANMPC_NAMESPACE_BEGIN

namespace {

// Bounded first, so that the rounding stays defined for any config the
// validation is still to refuse (a zero dt, a huge span).
int at_least_one(Real periods) { return std::max(1, static_cast<int>(std::lround(std::fmin(periods, 1e9)))); }

}  // namespace

MomentumSample MomentumSample::of(const Measurement& m, const ElbowAngle& elbow) noexcept {
  const Vec2& v = m.velocity;
  MomentumSample s;
  s.ends << v(0), v(1), elbow.cos * (2.0 * v(0) + v(1)), m.theta(0), v(0) + v(1),
      elbow.cos * v(0), m.theta(1);
  s.coriolis = elbow.sin * v(0) * (v(0) + v(1));
  return s;
}

int momentum_block_samples(const MomentumConfig& c, Real dt) noexcept { return at_least_one(c.block / dt); }

int momentum_interval_blocks(const MomentumConfig& c, Real dt) noexcept {
  return at_least_one(c.span / (momentum_block_samples(c, dt) * dt));
}

MomentumRows::MomentumRows(Real dt, const MomentumConfig& c) noexcept
    : dt_(dt),
      block_length_(momentum_block_samples(c, dt)),
      blocks_(std::min(MomentumConfig::max_blocks, momentum_interval_blocks(c, dt))) {}

void MomentumRows::reset() noexcept {
  oldest_ = stored_ = current_length_ = 0;
  primed_ = false;
  stored_torque_.setZero();
  stored_coriolis_ = 0.0;
}

bool MomentumRows::update(const MomentumSample& sample, const Vec2& torque, MomentumRow1& row1,
                          MomentumRow2& row2, Vec2& torque_integral) noexcept {
  if (!primed_) {
    current_ = Block{sample};
    current_length_ = 0;
    previous_ = sample;
    primed_ = true;
    return false;
  }
  // The period just ended belongs to the open block.
  current_.torque_sum += torque;
  current_.coriolis_sum += previous_.coriolis;
  previous_ = sample;
  if (++current_length_ == block_length_) {
    const int slot = (oldest_ + stored_) % blocks_;
    ring_[static_cast<std::size_t>(slot)] = current_;
    if (stored_ < blocks_) {
      ++stored_;
    } else {
      oldest_ = (oldest_ + 1) % blocks_;
    }
    stored_torque_.setZero();
    stored_coriolis_ = 0.0;
    for (int i = 0; i < stored_; ++i) {
      const Block& b = ring_[static_cast<std::size_t>(i)];
      stored_torque_ += b.torque_sum;
      stored_coriolis_ += b.coriolis_sum;
    }
    current_ = Block{sample};
    current_length_ = 0;
  }
  if (stored_ < blocks_) return false;

  const MomentumSample& a = ring_[static_cast<std::size_t>(oldest_)].start;
  const Eigen::Matrix<Real, 7, 1> d = sample.ends - a.ends;
  // Trapezoidal rule over the samples a..b.
  const Real coriolis_integral =
      dt_ * (stored_coriolis_ + current_.coriolis_sum + 0.5 * (sample.coriolis - a.coriolis));
  row1 << d(0), d(1), d(2), d(3);
  row2 << d(4), d(5) + coriolis_integral, d(6), d(1);
  torque_integral = dt_ * (stored_torque_ + current_.torque_sum);
  return true;
}

MomentumEstimator::MomentumEstimator(Real dt, const MomentumConfig& c) noexcept
    : rows_(dt, c),
      armature_sd_(c.armature_sd),
      fit1_(std::exp(-dt / c.memory), c.min_pivot, c.max_relative_error, c.span / dt),
      // Without a2, its column is left out (zero, and its parameter with it).
      fit2_(std::exp(-dt / c.memory), c.min_pivot, c.max_relative_error, c.span / dt,
            {false, false, false, !(c.armature_sd > 0.0)}),
      min_speed_(c.min_speed),
      // The weight of rows arriving steadily for min_rows seconds.
      min_weight_((1.0 - std::exp(-c.min_rows / c.memory)) / (1.0 - std::exp(-dt / c.memory))),
      change_decay_(std::exp(-dt / c.change_window)),
      change_threshold_(c.change_threshold),
      change_floor_(c.change_floor * c.span),
      history_decay_(std::exp(-dt / c.change_history)),
      change_ratio_(c.change_ratio),
      prior_(c.prior),
      skip_rows_(at_least_one((c.span + c.block) / dt)) {}

void MomentumEstimator::reset() noexcept {
  rows_.reset();
  restart();
  skipping_ = 0;
  fit2_turn_ = true;
}

void MomentumEstimator::set_prior(const Vec4& p1, const Vec4& p2) noexcept {
  // The paper's parameters: sd relative to the mean (a zero mean's as if it
  // were 1e-3); a2's: its own.
  const auto sd = [this](const Vec4& mean, int parameters) {
    Vec4 out(0.0, 0.0, 0.0, armature_sd_);
    for (int i = 0; i < parameters; ++i) out(i) = prior_ * std::max(std::fabs(mean(i)), Real(1e-3));
    return out;
  };
  fit1_.set_prior(p1, sd(p1, 4));
  fit2_.set_prior(p2, sd(p2, 3));
}

void MomentumEstimator::restart() noexcept {
  fit1_.reset();
  fit2_.reset();
  error_energy_.setZero();
  target_energy_.setZero();
  usual_error_.setZero();
  usual_weight_.setZero();
  status1_ = status2_ = EstimateStatus::filling;
}

bool MomentumEstimator::changed(const MomentumRow1& row1, const MomentumRow2& row2,
                                const Vec2& integral, const Vec4& model1,
                                const Vec4& model2) noexcept {
  const Vec2 error(integral(0) - row1.dot(model1), integral(1) - row2.dot(model2));
  error_energy_ = change_decay_ * error_energy_ + error.cwiseProduct(error);
  // Judged against the targets, floored: rows near a velocity reversal carry
  // small torque integrals, and a relative error there means nothing.
  const Vec2 target = integral.cwiseAbs().cwiseMax(change_floor_);
  target_energy_ = change_decay_ * target_energy_ + target.cwiseProduct(target);
  // The recent relative mean square error, against a fixed floor and against
  // its usual level: a noisy encoder raises the usual level, a change of the
  // arm raises the recent one far above it.
  const Vec2 recent = error_energy_.cwiseQuotient(target_energy_);
  const Real floor = change_threshold_ * change_threshold_;
  bool both = true;
  for (int i = 0; i < 2; ++i) {
    const Real usual = usual_weight_(i) > 0.0 ? usual_error_(i) / usual_weight_(i) : 0.0;
    both = both && recent(i) > floor && recent(i) > change_ratio_ * usual;
    usual_error_(i) = history_decay_ * usual_error_(i) + recent(i);
    usual_weight_(i) = history_decay_ * usual_weight_(i) + 1.0;
  }
  return both;
}

bool MomentumEstimator::update(const Measurement& estimate, const ElbowAngle& elbow,
                               const Vec2& effective_torque,
                               const Vec4& model1, const Vec4& model2, bool test_changes) noexcept {
  MomentumRow1 row1;
  MomentumRow2 row2;
  Vec2 integral;
  if (!rows_.update(MomentumSample::of(estimate, elbow), effective_torque, row1, row2, integral)) return false;
  if (skipping_ > 0) {
    --skipping_;
    return false;
  }
  if (!(armature_sd_ > 0.0)) row2(3) = 0.0;  // left out: no column
  if (test_changes && changed(row1, row2, integral, model1, model2)) {
    restart();
    fit2_.set_prior(model2, Vec4(0.0, 0.0, 0.0, armature_sd_));
    skipping_ = skip_rows_;
    return true;
  }
  fit1_.add(row1, integral(0), min_speed_);
  fit2_.add(row2, integral(1), min_speed_);
  // The fits take turns to be solved, one per row: a row changes a fit's
  // information by about dt / memory, so a solution one row old is as good,
  // and a step holds one solve, at worst as on average (docs/design.md §12).
  if (fit2_turn_) {
    status2_ = gate(fit2_.weight(), fit2_.row_rms());
    if (status2_ == EstimateStatus::ok) status2_ = fit2_.solve(p2_);
  } else {
    status1_ = gate(fit1_.weight(), fit1_.row_rms());
    if (status1_ == EstimateStatus::ok) status1_ = fit1_.solve(p1_);
  }
  fit2_turn_ = !fit2_turn_;
  return false;
}

EstimateStatus MomentumEstimator::gate(Real weight, Real speed) const noexcept {
  if (weight < min_weight_) return EstimateStatus::filling;
  if (speed < min_speed_) return EstimateStatus::low_excitation;
  return EstimateStatus::ok;
}

ANMPC_NAMESPACE_END
