#include "anmpc/momentum_estimator.hpp"

#include <algorithm>
#include <cmath>
#include <type_traits>

ANMPC_NAMESPACE_BEGIN

MomentumSample MomentumSample::of(const Measurement& m, const ElbowAngle& elbow, bool gravity,
                                  Real coulomb_width) noexcept {
  const Vec2& v = m.velocity;
  MomentumSample s;
  s.ends << v(0), v(1), elbow.cos * (2.0 * v(0) + v(1)), m.theta(0), v(0) + v(1),
      elbow.cos * v(0), m.theta(1);
  s.coriolis = elbow.sin * v(0) * (v(0) + v(1));
#if ANMPC_ARM_TERMS
  if (gravity) {
    const BaseAngle base(m.theta(0), elbow);
    s.terms.head<4>() << base.sin1, base.cos1, base.sin12, base.cos12;
  }
  if (coulomb_width > 0.0) s.terms.tail<2>() << smooth_sign(v(0), coulomb_width), smooth_sign(v(1), coulomb_width);
#else
  static_cast<void>(gravity);
  static_cast<void>(coulomb_width);
#endif
  return s;
}

int momentum_block_samples(const MomentumConfig& c, Real dt) noexcept { return periods_at_least_one(c.block / dt); }

int momentum_interval_blocks(const MomentumConfig& c, Real dt) noexcept {
  return periods_at_least_one(c.span / (momentum_block_samples(c, dt) * dt));
}

MomentumRows::MomentumRows(Real dt, const MomentumConfig& c) noexcept
    : dt_(dt),
#if ANMPC_ARM_TERMS
      with_terms_(c.models_gravity() || c.models_coulomb()),
#endif
      block_length_(momentum_block_samples(c, dt)),
      blocks_(std::min(MomentumConfig::max_blocks, momentum_interval_blocks(c, dt))) {}

void MomentumRows::reset() noexcept {
  oldest_ = stored_ = current_length_ = 0;
  primed_ = false;
  stored_torque_.setZero();
  stored_coriolis_ = 0.0;
#if ANMPC_ARM_TERMS
  stored_terms_.setZero();
#endif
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
#if ANMPC_ARM_TERMS
  if (with_terms_) current_.terms_sum += previous_.terms;
#endif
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
#if ANMPC_ARM_TERMS
    stored_terms_.setZero();
    for (int i = 0; with_terms_ && i < stored_; ++i) stored_terms_ += ring_[static_cast<std::size_t>(i)].terms_sum;
#endif
    current_ = Block{sample};
    current_length_ = 0;
  }
  if (stored_ < blocks_) return false;

  const MomentumSample& a = ring_[static_cast<std::size_t>(oldest_)].start;
  const Eigen::Matrix<Real, 7, 1> d = sample.ends - a.ends;
  // Trapezoidal rule over the samples a..b.
  const Real coriolis_integral =
      dt_ * (stored_coriolis_ + current_.coriolis_sum + 0.5 * (sample.coriolis - a.coriolis));
  row1.head<4>() << d(0), d(1), d(2), d(3);
  row2.head<4>() << d(4), d(5) + coriolis_integral, d(6), d(1);
#if ANMPC_ARM_TERMS
  if (with_terms_) {
    const ArmTermValues terms = dt_ * (stored_terms_ + current_.terms_sum + 0.5 * (sample.terms - a.terms));
    row1.tail<5>() << terms(4), terms.head<4>().transpose();
    row2.tail<3>() << terms(5), terms(2), terms(3);
  } else {
    row1.tail<5>().setZero();
    row2.tail<3>().setZero();
  }
#endif
  torque_integral = dt_ * (stored_torque_ + current_.torque_sum);
  return true;
}

MomentumEstimator::MomentumEstimator(Real dt, const MomentumConfig& c) noexcept
    : rows_(dt, c),
      armature_sd_(c.armature_sd),
#if ANMPC_ARM_TERMS
      gravity_sd_(c.gravity_sd),
      coulomb_sd_(c.coulomb_sd),
      models_gravity_(c.models_gravity()),
      sign_width_(c.models_coulomb() ? c.coulomb_width : Real(0)),
#endif
      fits_(make_fits(dt, c)),
      min_speed_(c.min_speed),
      // The weight of rows arriving steadily for min_rows seconds.
      min_weight_((1.0 - std::exp(-c.min_rows / c.memory)) / (1.0 - std::exp(-dt / c.memory))),
      change_decay_(std::exp(-dt / c.change_window)),
      change_threshold_(c.change_threshold),
      change_floor_(c.change_floor * c.span),
      history_decay_(std::exp(-dt / c.change_history)),
      change_ratio_(c.change_ratio),
      prior_(c.prior),
      skip_rows_(periods_at_least_one((c.span + c.block) / dt)) {}

void MomentumEstimator::reset() noexcept {
  rows_.reset();
  restart();
  skipping_ = 0;
  turn_ = 0;
}

AnyMomentumFits MomentumEstimator::make_fits(Real dt, const MomentumConfig& c) noexcept {
  const Real forgetting = std::exp(-dt / c.memory);
  // Without a2, its column is left out (zero, and its parameter with it).
  const bool no_armature = !(c.armature_sd > 0.0);
#if ANMPC_ARM_TERMS
  if (c.models_gravity()) {
    // Without friction, its columns are left out likewise.
    const bool frictionless = !(c.coulomb_sd > 0.0);
    return ArmTermFits{{forgetting, c.min_pivot, c.max_relative_error, c.span / dt,
                        {false, false, false, false, frictionless, false, false, false, false}},
                       {forgetting, c.min_pivot, c.max_relative_error, c.span / dt,
                        {false, false, false, no_armature, frictionless, false, false}}};
  }
  if (c.models_coulomb()) {
    return FrictionFits{{forgetting, c.min_pivot, c.max_relative_error, c.span / dt},
                        {forgetting, c.min_pivot, c.max_relative_error, c.span / dt,
                         {false, false, false, no_armature, false}}};
  }
#endif
  return PaperTermFits{{forgetting, c.min_pivot, c.max_relative_error, c.span / dt},
                       {forgetting, c.min_pivot, c.max_relative_error, c.span / dt, {false, false, false, no_armature}}};
}

void MomentumEstimator::set_prior(const Row1Params& p1, const Row2Params& p2) noexcept {
  set_priors(p1, p2, prior_);
}

void MomentumEstimator::set_priors(const Row1Params& p1, const Row2Params& p2, Real relative) noexcept {
  const Row1Params sd1 = prior_sd1(p1, relative);
  const Row2Params sd2 = prior_sd2(p2, relative);
  with_fits([&](auto& fits) {
    constexpr int n1 = std::decay_t<decltype(fits)>::parameters1, n2 = std::decay_t<decltype(fits)>::parameters2;
    fits.fit1.set_prior(p1.head<n1>(), sd1.head<n1>());
    fits.fit2.set_prior(p2.head<n2>(), sd2.head<n2>());
  });
}

// The paper's parameters: sd relative to the mean (a zero mean's as if it
// were 1e-3); the real arm's terms: their own (zero where left out).
Row1Params MomentumEstimator::prior_sd1(const Row1Params& mean, Real relative) const noexcept {
  Row1Params out;
  for (int i = 0; i < 4; ++i) out(i) = relative * std::max(std::fabs(mean(i)), Real(1e-3));
#if ANMPC_ARM_TERMS
  out(4) = coulomb_sd_;
  out.tail<4>().setConstant(gravity_sd_);
#endif
  return out;
}

Row2Params MomentumEstimator::prior_sd2(const Row2Params& mean, Real relative) const noexcept {
  Row2Params out;
  for (int i = 0; i < 3; ++i) out(i) = relative * std::max(std::fabs(mean(i)), Real(1e-3));
  out(3) = armature_sd_;
#if ANMPC_ARM_TERMS
  out(4) = coulomb_sd_;
  out.tail<2>().setConstant(gravity_sd_);
#endif
  return out;
}

void MomentumEstimator::restart() noexcept {
  with_fits([](auto& fits) {
    fits.fit1.reset();
    fits.fit2.reset();
  });
  error_energy_.setZero();
  target_energy_.setZero();
  usual_error_.setZero();
  usual_weight_.setZero();
  status1_ = status2_ = EstimateStatus::filling;
}

bool MomentumEstimator::changed(const MomentumRow1& row1, const MomentumRow2& row2,
                                const Vec2& integral, const Row1Params& model1,
                                const Row2Params& model2) noexcept {
  const Vec2 error(integral(0) - row1.dot(model1.head<MomentumRow1::ColsAtCompileTime>()),
                   integral(1) - row2.dot(model2.head<MomentumRow2::ColsAtCompileTime>()));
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

bool MomentumEstimator::update(const Measurement& estimate, const ElbowAngle& elbow, const Vec2& effective_torque,
                               const Row1Params& model1, const Row2Params& model2, bool test_changes) noexcept {
  MomentumRow1 row1;
  MomentumRow2 row2;
  Vec2 integral;
#if ANMPC_ARM_TERMS
  const MomentumSample sample = MomentumSample::of(estimate, elbow, models_gravity_, sign_width_);
#else
  const MomentumSample sample = MomentumSample::of(estimate, elbow, false, 0.0);
#endif
  if (!rows_.update(sample, effective_torque, row1, row2, integral)) return false;
  if (skipping_ > 0) {
    --skipping_;
    return false;
  }
  if (!(armature_sd_ > 0.0)) row2(3) = 0.0;  // left out: no column
  if (test_changes && changed(row1, row2, integral, model1, model2)) {
    restart();
    set_priors(model1, model2, 0.0);  // the real arm's terms alone, about the model in use
    skipping_ = skip_rows_;
    return true;
  }
  with_fits([&](auto& fits) { fit(fits, row1, row2, integral); });
  return false;
}

template <class Fits>
void MomentumEstimator::fit(Fits& fits, const MomentumRow1& row1, const MomentumRow2& row2,
                            const Vec2& integral) noexcept {
  constexpr int n1 = Fits::parameters1, n2 = Fits::parameters2;
  fits.fit1.add(row1.template head<n1>(), integral(0), min_speed_);
  fits.fit2.add(row2.template head<n2>(), integral(1), min_speed_);
  // The fits take turns to be solved, each once every solve_period rows (P2
  // first, P1 half of it later): a row changes a fit's information by about
  // dt / memory, so a solution a few rows old is as good, and a step holds
  // one solve at most, whatever the fits' state (docs/design.md §12).
  if (turn_ == 0) {
    status2_ = gate(fits.fit2.weight(), fits.fit2.row_rms());
    if (status2_ == EstimateStatus::ok) {
      Eigen::Matrix<Real, n2, 1> solution = p2_.template head<n2>();
      status2_ = fits.fit2.solve(solution);
      p2_.template head<n2>() = solution;
    }
  } else if (turn_ == solve_period / 2) {
    status1_ = gate(fits.fit1.weight(), fits.fit1.row_rms());
    if (status1_ == EstimateStatus::ok) {
      Eigen::Matrix<Real, n1, 1> solution = p1_.template head<n1>();
      status1_ = fits.fit1.solve(solution);
      p1_.template head<n1>() = solution;
    }
  }
  turn_ = static_cast<std::uint8_t>((turn_ + 1) % solve_period);
}

EstimateStatus MomentumEstimator::gate(Real weight, Real speed) const noexcept {
  if (weight < min_weight_) return EstimateStatus::filling;
  if (speed < min_speed_) return EstimateStatus::low_excitation;
  return EstimateStatus::ok;
}

ANMPC_NAMESPACE_END
