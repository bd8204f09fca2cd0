#include "anmpc/residual_detector.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

ANMPC_NAMESPACE_BEGIN

namespace {

// sqrt(a^2 + b^2) for a > 0, b >= 0, scaled by the larger so that no square
// overflows: within 2 ulp of std::hypot, at about half its instructions
// (the library's rounding care is more than a spread needs). std::max and
// std::min, not the library calls fmax and fmin: for a > 0 they agree, a NaN
// b (a broken torque) included, where both give a sqrt(2).
Real hypotenuse(Real a, Real b) noexcept {
  const Real big = std::max(a, b);
  const Real ratio = std::min(a, b) / big;
  return big * std::sqrt(1.0 + ratio * ratio);
}

}  // namespace

ResidualDetector::ResidualDetector(Real dt, Real link1_length, Real coulomb_width, const ResidualConfig& c) noexcept
    : dt_(dt),
      decay_(std::exp(-c.bandwidth * dt)),
      window_decay_(std::exp(-dt / c.window)),
      refine_decay_(std::exp(-dt / c.refine_time)),
      noise_decay_(std::exp(-dt / c.noise_time)),
      confirm_steps_(periods_at_least_one(c.confirm_time / dt)),
#if ANMPC_ARM_TERMS
      link1_(link1_length),
      coulomb_width_(coulomb_width) {
}
#else
      link1_(link1_length) {
  static_cast<void>(coulomb_width);
}
#endif

void ResidualDetector::reset() noexcept {
  primed_ = false;
  residual_.setZero();
  filtered_torque_.setZero();
  filtered_sign_.setZero();
  payload_.setZero();
  sums_ = {};
  h_hat_.setOnes();
  statistic_.setZero();
  spread_.setZero();
  tested_gain_.setConstant(std::numeric_limits<Real>::quiet_NaN());
  streak_ = {0, 0};
  structural_streak_ = {0, 0};
  kind_ = {FaultKind::none, FaultKind::none};
  refine_rt_ = {0.0, 0.0};
  refine_tt_ = {0.0, 0.0};
  noise_energy_.setZero();
  noise_weight_ = 0.0;
}

Vec2 ResidualDetector::noise(const ResidualConfig& config) const noexcept {
  if (!(noise_weight_ > 0.0)) return config.noise;
  return (noise_energy_ / noise_weight_).cwiseSqrt().cwiseMax(config.noise);
}

auto ResidualDetector::direction_momenta(const ElbowAngle& elbow, const Vec2& v) const noexcept
    -> std::array<Momentum, basis> {
  // momentum() of (l1^2, 0, 0), (1, 1, 0) and (0, 0, l1), without the terms
  // their zeros cancel: the same values, but for the sign of a zero, which no
  // sum with a nonzero term keeps.
  const Real l1 = link1_;
  const Real sum = v(0) + v(1);
  std::array<Momentum, basis> d{};
  d[0].p(0) = l1 * l1 * v(0);
  d[1].p = Vec2(sum, sum);
  d[2].p = Vec2(2.0 * l1 * elbow.cos * v(0) + l1 * elbow.cos * v(1), l1 * elbow.cos * v(0));
  d[2].beta(1) = l1 * elbow.sin * v(0) * sum;
  return d;
}

void ResidualDetector::update(const Measurement& m, const ElbowAngle& elbow, const Row1Params& p1, const Row2Params& p2, const Vec2& commanded,
                              bool models_current, const ResidualConfig& config) noexcept {
  const std::array<Momentum, basis> directions = direction_momenta(elbow, m.velocity);
  if (!primed_) {
    previous_ = m;
    previous_elbow_ = elbow;
    previous_directions_ = directions;
    primed_ = true;
    return;
  }
  const Real gain = 1.0 - decay_;
  // With h = 1: r follows (h - 1) tau.
  // Row 1 of the dynamics needs c1, c2, c3, mu1; row 2 needs c2, c3, mu2.
  const ArmParams model1{p1(0), p1(1), p1(2), p1(3), 0.0};
  const ArmParams model2{0.0, p2(0), p2(1), 0.0, p2(2)};
  const auto rate_of = [&](const ArmParams& c) {
    return momentum_rate(momentum(c, previous_elbow_, previous_.velocity), momentum(c, elbow, m.velocity));
  };
  const Real armature_rate = p2(3) * (m.velocity(1) - previous_.velocity(1)) / dt_;  // of a2 dth2
  Vec2 rate(rate_of(model1)(0), rate_of(model2)(1) + armature_rate);
  // Each joint's own fit's real arm's terms; skipped without them (not
  // added as zeros: a sum keeps no zero's sign).
#if ANMPC_ARM_TERMS
  const JointTerms terms1{0.0, p1.tail<4>(), Vec2(p1(4), 0.0)};
  const JointTerms terms2{0.0, Vec4(0.0, 0.0, p2(5), p2(6)), Vec2(0.0, p2(4))};
  if (terms1.add_torque() || terms2.add_torque()) {
    // Like beta, by the trapezoidal rule.
    const auto at = [&](const JointTerms& t, int j) {
      return 0.5 * (t.torque(previous_.theta(0), previous_elbow_, previous_.velocity, coulomb_width_)(j) +
                    t.torque(m.theta(0), elbow, m.velocity, coulomb_width_)(j));
    };
    rate += Vec2(at(terms1, 0), at(terms2, 1));
  }
#endif
  residual_ = decay_ * residual_ + gain * (rate - commanded);
  filtered_torque_ = decay_ * filtered_torque_ + gain * commanded;
  if (config.friction_width > 0.0) {
    // The friction's torque over the period, by the trapezoidal rule as beta.
    const Real w = config.friction_width;
    const Vec2 sign(smooth_sign(previous_.velocity(0), w) + smooth_sign(m.velocity(0), w),
                    smooth_sign(previous_.velocity(1), w) + smooth_sign(m.velocity(1), w));
    filtered_sign_ = decay_ * filtered_sign_ + (0.5 * gain) * sign;
  }
  // The directions are fixed, so their momenta at the previous sample are kept.
  for (std::size_t a = 0; a < directions.size(); ++a) {
    payload_.col(static_cast<Eigen::Index>(a)) = decay_ * payload_.col(static_cast<Eigen::Index>(a)) +
                                                 gain * momentum_rate(previous_directions_[a], directions[a]);
  }
  previous_ = m;
  previous_elbow_ = elbow;
  previous_directions_ = directions;

  accumulate(config);
  tested_gain_.setConstant(std::numeric_limits<Real>::quiet_NaN());
  for (int j = 0; j < 2; ++j) {
    if (kind_[static_cast<std::size_t>(j)] == FaultKind::none) {
      if (models_current) {
        test(j, config);
      } else {
        statistic_(j) = 0.0;
        streak_[static_cast<std::size_t>(j)] = 0;
      }
    } else {
      // After a flag: refine the fault size h = 1 + g from a longer fit.
      refine_rt_[j] = refine_decay_ * refine_rt_[j] + residual_(j) * filtered_torque_(j);
      refine_tt_[j] = refine_decay_ * refine_tt_[j] + filtered_torque_(j) * filtered_torque_(j);
      if (refine_tt_[j] > 0.0) {
        h_hat_(j) = std::clamp(1.0 + refine_rt_[j] / refine_tt_[j], 0.0, 1.0);
      }
      // A partial fault whose refined size falls below the total threshold
      // becomes total (never the other way: a stop is not undone).
      if (h_hat_(j) < config.total_threshold) kind_[static_cast<std::size_t>(j)] = FaultKind::total;
    }
  }
}

void ResidualDetector::accumulate(const ResidualConfig& config) noexcept {
  // The residual's usual level, measured while no joint is flagged; the test
  // reads everything in its units, so a coarser encoder needs no retuning.
  const Vec2 noise_level = noise(config);
  if (!any_fault()) {
    // Winsorized at 4 sigma: a fault's residual may raise the level by
    // under 1 % per period, while a noisier sensor is learned within seconds.
    const Vec2 capped = residual_.cwiseProduct(residual_).cwiseMin(16.0 * noise_level.cwiseProduct(noise_level));
    noise_energy_ = noise_decay_ * noise_energy_ + capped;
    noise_weight_ = noise_decay_ * noise_weight_ + 1.0;
  }
  for (int j = 0; j < 2; ++j) {
    Sums& s = sums_[static_cast<std::size_t>(j)];
    // The expected spread: sensor noise, and a model error that grows with the torque.
    const Real spread = hypotenuse(noise_level(j), config.model_error * std::fabs(filtered_torque_(j)));
    spread_(j) = spread;
    const Real inv_noise = 1.0 / spread;
    const Real r = residual_(j) * inv_noise;
    const Real t = filtered_torque_(j) * inv_noise;
    const Vec3 w = payload_.row(j).transpose() * inv_noise;
    s.rr = window_decay_ * s.rr + r * r;
    s.rt = window_decay_ * s.rt + r * t;
    s.tt = window_decay_ * s.tt + t * t;
    const Real f = filtered_sign_(j) * inv_noise;
    s.rs = window_decay_ * s.rs + r * f;
    s.ss = window_decay_ * s.ss + f * f;
    s.rw = window_decay_ * s.rw + r * w;
    s.ww = window_decay_ * s.ww + w * w.transpose();
    s.weight = window_decay_ * s.weight + 1.0;
  }
}

void ResidualDetector::test(int j, const ResidualConfig& config) noexcept {
  const auto i = static_cast<std::size_t>(j);
  const Sums& own = sums_[i];
  const Sums& other = sums_[1 - i];
  statistic_(j) = 0.0;
  bool holds = false;
  // On a joint at rest (or all but), a residual within what unmodelled static
  // forces can hold it with (static friction, a tilted base's weight) is no
  // evidence of a fault: a joint they hold still under its torque reads as a
  // total fault. A moving joint's friction is the friction hypothesis'.
  const bool at_rest = std::fabs(previous_.velocity(j)) < config.static_speed;
  const bool beyond_static = !at_rest || std::fabs(residual_(j)) >= config.static_torque(j);
  if (beyond_static && std::fabs(filtered_torque_(j)) >= config.min_torque && own.tt > 0.0) {
    const Real g = own.rt / own.tt;
    const Real explained = own.rt * g;  // energy the fault fit removes, noise units
    const bool significant = explained >= config.significance * own.weight;  // mean square
    const bool explains = explained >= config.explained * own.rr;
    const bool quiet = other.rr <= config.quiet * other.weight;
    const Real h = 1.0 + g;
    tested_gain_(j) = h;
    // The payload fits, the test's costliest part, only when the rest holds.
    if (significant && explains && quiet && beats_friction(own, explained, config) &&
        beats_every_payload(own, other, explained, config)) {
      statistic_(j) = (1.0 - h) / (1.0 - config.partial_threshold);
      holds = h < config.partial_threshold;
    }
  }
  streak_[i] = holds ? saturating_increment(streak_[i]) : 0;
  if (streak_[i] >= confirm_steps_) flag(j, 1.0 + own.rt / own.tt, config);
}

bool ResidualDetector::beats_every_payload(const Sums& own, const Sums& other, Real explained,
                                           const ResidualConfig& config) const noexcept {
  const Real total = own.rr + other.rr;
  Real payload_best = 0.0;
  const Vec3 rw = own.rw + other.rw;
  const Eigen::Matrix<Real, 3, 3> ww = own.ww + other.ww;
  // Positions s of a point mass on link 2, from near the joint to past its tip.
  for (int i = 0; i < positions; ++i) {
    const Real s = 0.05 + 0.3 * i / (positions - 1);
    const Vec3 alpha(1.0, s * s, s);
    const Real den = alpha.dot(ww * alpha);
    if (den > 0.0) payload_best = std::max(payload_best, alpha.dot(rw) * alpha.dot(rw) / den);
  }
  return total - payload_best >= config.payload_margin * (total - explained);
}

bool ResidualDetector::beats_friction(const Sums& own, Real explained, const ResidualConfig& config) const noexcept {
  if (!(config.friction_width > 0.0) || !(own.ss > 0.0)) return true;
  const Real friction_explained = own.rs * own.rs / own.ss;
  return own.rr - friction_explained >= config.payload_margin * (own.rr - explained);
}

void ResidualDetector::flag(int j, Real h, const ResidualConfig& config) noexcept {
  const auto i = static_cast<std::size_t>(j);
  h_hat_(j) = std::clamp(h, 0.0, 1.0);
  kind_[i] = h_hat_(j) < config.total_threshold ? FaultKind::total : FaultKind::partial;
  // The refinement starts from the flag's estimate, weighted as a test
  // window of samples at the smallest tested torque. Started from the flag's
  // single sample r tau instead, a flag near a torque reversal is refined
  // from a few noisy ratios, which can swing below total_threshold and stop
  // the arm for good.
  const Real prior = config.min_torque * config.min_torque / (1.0 - window_decay_);
  refine_tt_[i] = prior;
  refine_rt_[i] = (h_hat_(j) - 1.0) * prior;
}

int ResidualDetector::compare_fits(const Vec2& shared1, const Vec2& shared2, const ResidualConfig& config) noexcept {
  if (!(shared1.minCoeff() > 0.0 && shared2.minCoeff() > 0.0)) return -1;
  // ratio > 1: joint 2's fit is the larger, so joint 2 lost torque (and vice versa).
  const Vec2 ratio = shared2.cwiseQuotient(shared1);
  const Real mean = 0.5 * (ratio(0) + ratio(1));
  const bool agree = std::fabs(ratio(0) - ratio(1)) <= config.ratio_agreement * mean;
  for (int j = 0; j < 2; ++j) {
    const auto i = static_cast<std::size_t>(j);
    const Real h = j == 1 ? 1.0 / mean : mean;
    const bool holds = agree && h < config.partial_threshold && kind_[i] == FaultKind::none &&
                       kind_[1 - i] == FaultKind::none;
    structural_streak_[i] = holds ? saturating_increment(structural_streak_[i]) : 0;
    if (structural_streak_[i] >= confirm_steps_) {
      flag(j, h, config);
      return j;
    }
  }
  return -1;
}

ANMPC_NAMESPACE_END
