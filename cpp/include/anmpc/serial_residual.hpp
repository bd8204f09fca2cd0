// The n-joint chain's fault detection (docs/nlink.md, "The chain"): the
// generalized-momentum residual of any serial arm on its model (De Luca and
// Mattone, 2003), each actuator's fault size, and the test that tells "the
// payload on the end effector changed" from "actuator j's gain fell".
//
// Per joint, r = K (p - p(0) - int (tau - beta + r) dt) with beta = friction
// - dT/dq + g(q) on the model: r follows (h_j - 1) tau_j on a joint whose
// gain fell to h_j and is zero elsewhere. A change of the last link's ten
// parameters by d (a payload gripped or released) moves every joint's
// residual at once, r = -W d, where W is the same filter run on those
// parameters' columns of the momentum rows. Over a short exponentially
// weighted window, in units of each joint's noise, the detector fits both
// hypotheses by least squares: a fault on joint j (r_j = g tau_j filtered,
// the other joints quiet) and a payload change (any d). A joint is flagged
// when its fault is significant, explains its residual, beats the payload by
// payload_margin and its gain 1 + g lies below partial_threshold, for
// confirm_time; the arm is taken to have changed when the payload fit is
// significant, explains the residual and beats every joint's fault by the
// same margin. Where neither wins, it waits. The thresholds are the two-link
// detector's (ResidualConfig).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "anmpc/residual_detector.hpp"  // ResidualConfig, FaultKind
#include "anmpc/serial_arm.hpp"

ANMPC_NAMESPACE_BEGIN

namespace serial_chain {
constexpr int payload_parameters = serial_arm::link_parameters;  // the last link's
using Payload = Eigen::Matrix<Real, payload_parameters, 1>;
}  // namespace serial_chain

// The momentum rows at one sample on the model: the momentum p = M(q) v,
// beta with dp/dt = tau - beta, and both as functions of a change of the
// last link's parameters (columns: its ten, in the arm's order).
template <int N>
struct SerialMomentum {
  using Vector = Eigen::Matrix<Real, N, 1>;
  using Directions = Eigen::Matrix<Real, N, serial_chain::payload_parameters>;
  Vector momentum = Vector::Zero();
  Vector beta = Vector::Zero();
  Directions payload_momentum = Directions::Zero();
  Directions payload_beta = Directions::Zero();
};

// The rows of `arm` at (q, v) on the parameters `model`; Coulomb friction as
// the smooth sign of width `coulomb_width` (the rows' and the law's).
template <int N>
SerialMomentum<N> serial_momentum(const SerialArm<N>& arm, const typename SerialArm<N>::Parameters& model,
                                  const typename SerialArm<N>::Vector& q, const typename SerialArm<N>::Vector& v,
                                  Real coulomb_width) noexcept {
  typename SerialArm<N>::Regressor momentum, gravity, gradient;
  arm.momentum_rows(q, v, momentum, gravity, gradient);
  SerialMomentum<N> s;
  s.momentum = momentum * model;
  s.beta = (gravity - gradient) * model;
  for (int j = 0; j < N; ++j) {
    const int first = serial_arm::link_parameters * N + serial_arm::joint_parameters * j;
    s.beta(j) += model(first) * v(j) + model(first + 1) * smooth_sign(v(j), coulomb_width);
  }
  constexpr int last = serial_arm::link_parameters * (N - 1);
  s.payload_momentum = momentum.template middleCols<serial_chain::payload_parameters>(last);
  s.payload_beta = (gravity - gradient).template middleCols<serial_chain::payload_parameters>(last);
  return s;
}

template <int N>
class SerialResidual {
 public:
  using Vector = Eigen::Matrix<Real, N, 1>;
  using Payload = serial_chain::Payload;
  using Directions = typename SerialMomentum<N>::Directions;

  // `noise_floor`: the least noise level of a joint's residual [N m] (the
  // learned level's floor); `payload_window`: how long a change of the arm
  // is measured before it is handed to the model [s]; `payload_mass`,
  // `payload_radius`: the largest payload expected [kg] and its extent
  // from the last link's frame [m], the standard deviations of the
  // payload fits' prior (SerialChainConfig).
  SerialResidual(Real dt, Real noise_floor, Real payload_window, Real payload_mass, Real payload_radius,
                 const ResidualConfig& c) noexcept
      : dt_(dt),
        decay_(std::exp(-c.bandwidth * dt)),
        window_decay_(std::exp(-dt / c.window)),
        refine_decay_(std::exp(-dt / c.refine_time)),
        noise_decay_(std::exp(-dt / c.noise_time)),
        confirm_steps_(periods_at_least_one(c.confirm_time / dt)),
        payload_periods_(periods_at_least_one(payload_window / dt)),
        settle_periods_(periods_at_least_one(3.0 / (c.bandwidth * dt) + c.window / dt)),
        learn_periods_(periods_at_least_one(c.noise_time / dt)),
        noise_floor_(noise_floor),
        prior_(payload_prior(payload_mass, payload_radius)),
        radius_(std::sqrt(3.0) * payload_radius) {
    reset();
  }

  // As constructed: no flag, the noise level unlearned.
  void reset() noexcept {
    kind_.fill(FaultKind::none);
    h_hat_.setOnes();
    noise_energy_.setZero();
    noise_weight_ = 0.0;
    restart();
    learning_ = learn_periods_;
  }

  // From this sample on, on a new model: the residual and the windows from
  // zero, the tests waiting until they refill (flags and noise kept).
  void restart() noexcept {
    primed_ = false;
    residual_.setZero();
    filtered_torque_.setZero();
    onset_torque_.setZero();
    payload_filtered_.setZero();
    window_ = Window{};
    streak_.fill(0);
    payload_streak_ = 0;
    statistic_.setZero();
    wait_ = settle_periods_;
    collecting_ = 0;
    change_detected_ = false;
    payload_ready_ = false;
  }

  // After change_detected(), on the model the caller has gone back to (the
  // arm as given, without payload): measures the change over payload_window
  // from this sample on. The residual and the payload's directions start
  // from zero together, so r = W d holds from the first sample.
  void measure_change() noexcept {
    restart();
    wait_ = 0;
    collecting_ = payload_periods_;
    collected_ = Window{};
  }

  // One sample: the rows at it and the torque the actuators delivered over
  // the period that led to it, as the model holds it.
  void update(const SerialMomentum<N>& sample, const Vector& applied, const ResidualConfig& c) noexcept {
    if (!primed_) {
      previous_ = sample;
      primed_ = true;
      return;
    }
    const Real gain = 1.0 - decay_;
    const Vector rate = (sample.momentum - previous_.momentum) / dt_ + 0.5 * (previous_.beta + sample.beta);
    residual_ = decay_ * residual_ + gain * (rate - applied);
    filtered_torque_ = decay_ * filtered_torque_ + gain * applied;
    if (collecting_ == 0 && within_noise()) {
      // No change under way: both hypotheses' regressors start again from
      // zero, so that a change's onset meets them as it meets the residual.
      // Run from the start instead, a payload's regressor already held its
      // weight on the shoulder when the residual began to rise, while a
      // wrist's torque, near zero before the grip, did not: the grip read
      // as the wrist's total fault.
      onset_torque_.setZero();
      payload_filtered_.setZero();
    }
    onset_torque_ = decay_ * onset_torque_ + gain * applied;
    const Directions direction_rate = (sample.payload_momentum - previous_.payload_momentum) / dt_ +
                                      0.5 * (previous_.payload_beta + sample.payload_beta);
    payload_filtered_ = decay_ * payload_filtered_ - gain * direction_rate;  // r = W d
    previous_ = sample;
    accumulate(c);
    for (int j = 0; j < N; ++j) {
      if (kind_[static_cast<std::size_t>(j)] != FaultKind::none) refine(j, c);
    }
    if (learning_ > 0) {
      --learning_;
    } else if (wait_ > 0) {
      --wait_;
    } else if (collecting_ > 0) {
      collect();
    } else if (!change_detected_) {
      test(c);
    }
  }

  // The arm changed (the payload test held for confirm_time): the caller
  // goes back to the arm as given and calls measure_change().
  bool change_detected() const noexcept { return change_detected_; }
  // The change measured whole (payload_window on): the caller adopts
  // payload() (or not) and restarts.
  bool payload_ready() const noexcept { return payload_ready_; }
  // The payload on the arm as given, as a point mass: its mass and first
  // moments fitted alone, its inertia the point's (the inertia directions
  // are the least excited, and the law's torque on a wrist is the most
  // sensitive to them), its centre no farther out than the prior's extent
  // (a tiny mass's fitted centre is anywhere). Zero for a mass fitted <= 0.
  Payload payload() const noexcept {
    constexpr int moments = 4;  // m, m c
    const Eigen::Matrix<Real, moments, moments> ww =
        collected_.ww.template topLeftCorner<moments, moments>() +
        prior_.template head<moments>().asDiagonal().toDenseMatrix();
    const Eigen::Matrix<Real, moments, 1> fit = ww.ldlt().solve(collected_.wr.template head<moments>());
    const Real mass = fit(0);
    Payload point = Payload::Zero();
    if (!(mass > 0.0)) return point;
    serial_arm::Vec3 centre = fit.template tail<3>() / mass;
    if (centre.norm() > radius_) centre *= radius_ / centre.norm();
    const serial_arm::Mat3 inertia =
        mass * (centre.squaredNorm() * serial_arm::Mat3::Identity() - centre * centre.transpose());
    point << mass, mass * centre(0), mass * centre(1), mass * centre(2), inertia(0, 0), inertia(0, 1), inertia(1, 1),
        inertia(0, 2), inertia(1, 2), inertia(2, 2);
    return point;
  }
  // Whether a change of the arm is being measured (measure_change() on, payload_ready() not yet).
  bool measuring_change() const noexcept { return collecting_ > 0; }
  // Whether the detector is waiting: refilling its windows or measuring a change of the arm.
  bool waiting() const noexcept {
    return learning_ > 0 || wait_ > 0 || collecting_ > 0 || change_detected_ || payload_ready_;
  }

  const Vector& residual() const noexcept { return residual_; }
  const Vector& spread() const noexcept { return spread_; }
  const Vector& statistic() const noexcept { return statistic_; }
  const Vector& h_hat() const noexcept { return h_hat_; }
  FaultKind kind(int j) const noexcept { return kind_[static_cast<std::size_t>(j)]; }
  bool flagged(int j) const noexcept { return kind(j) != FaultKind::none; }

 private:
  using Normal = Eigen::Matrix<Real, serial_chain::payload_parameters, serial_chain::payload_parameters>;
  // Exponentially weighted sums over the test window, in noise units; the
  // payload's over the joints not flagged.
  struct Window {
    Vector rr = Vector::Zero(), rt = Vector::Zero(), tt = Vector::Zero();
    Normal ww = Normal::Zero();
    Payload wr = Payload::Zero();
    Real weight = 0.0;
  };

  // The prior's information per parameter (1 / sd^2, in the noise units of
  // the sums): mass, first moments, inertias scaled by the payload's size.
  // Directions the motion has not excited (a payload's inertia about an
  // axis that has not turned) stay near zero instead of taking the noise.
  static Payload payload_prior(Real mass, Real radius) noexcept {
    const Real sd[3] = {mass, mass * radius, mass * radius * radius};
    Payload information;
    for (int i = 0; i < serial_chain::payload_parameters; ++i) {
      const Real s = sd[i == 0 ? 0 : (i < 4 ? 1 : 2)];
      information(i) = 1.0 / (s * s);
    }
    return information;
  }

  Vector noise_level() const noexcept {
    if (!(noise_weight_ > 0.0)) return Vector::Constant(noise_floor_);
    return (noise_energy_ / noise_weight_).cwiseSqrt().cwiseMax(noise_floor_);
  }

  void accumulate(const ResidualConfig& c) noexcept {
    const Vector level = noise_level();
    if (learning_ > 0) {
      // The arm's own level, from the start (no arm's is known in advance):
      // the first noise_time, untested and uncapped, learns it.
      noise_energy_ += residual_.cwiseProduct(residual_);
      noise_weight_ += 1.0;
    } else if (!any_flag() && !waiting()) {
      // Winsorized at 4 sigma, as the two-link detector's.
      noise_energy_ = noise_decay_ * noise_energy_ +
                      residual_.cwiseProduct(residual_).cwiseMin(16.0 * level.cwiseProduct(level));
      noise_weight_ = noise_decay_ * noise_weight_ + 1.0;
    }
    Window& w = window_;
    w.ww *= window_decay_;
    w.wr *= window_decay_;
    w.weight = window_decay_ * w.weight + 1.0;
    for (int j = 0; j < N; ++j) {
      spread_(j) = std::hypot(level(j), c.model_error * filtered_torque_(j));
      const Real r = residual_(j) / spread_(j), t = onset_torque_(j) / spread_(j);
      w.rr(j) = window_decay_ * w.rr(j) + r * r;
      w.rt(j) = window_decay_ * w.rt(j) + r * t;
      w.tt(j) = window_decay_ * w.tt(j) + t * t;
      if (flagged(j)) continue;
      const Payload direction = payload_filtered_.row(j).transpose() / spread_(j);
      w.ww.noalias() += direction * direction.transpose();
      w.wr += r * direction;
      if (collecting_ > 0) {
        collected_.ww.noalias() += direction * direction.transpose();
        collected_.wr += r * direction;
      }
    }
  }

  // Residual energy of the joints not flagged, and what the payload fit removes of it.
  Real energy() const noexcept {
    Real e = 0.0;
    for (int j = 0; j < N; ++j) e += flagged(j) ? 0.0 : window_.rr(j);
    return e;
  }
  Real payload_explained() const noexcept {
    // The change d that best explains the sums under the prior, and the energy it removes.
    return window_.wr.dot((window_.ww + prior_.asDiagonal().toDenseMatrix()).ldlt().solve(window_.wr));
  }
  // Joint j's fault fit r_j = g tau_j: its g, within [-1, 0] (a gain falls
  // from 1 to no less than 0, so a fault's residual is at most the torque
  // itself), and the energy it removes. Unconstrained, a payload's weight
  // on a wrist whose own torque is small read as g << -1, a "total fault".
  struct FaultFit {
    Real g = 0.0;
    Real explained = 0.0;
  };
  FaultFit fault_fit(int j, const ResidualConfig& c) const noexcept {
    const Window& w = window_;
    if (!(std::fabs(filtered_torque_(j)) >= c.min_torque) || !(w.tt(j) > 0.0)) return {};
    const Real g = std::clamp(w.rt(j) / w.tt(j), Real(-1.0), Real(0.0));
    return {g, 2.0 * g * w.rt(j) - g * g * w.tt(j)};
  }
  // Joint j's fault on the window: significant (it removes at least
  // `significant` of the residual's energy, in noise units), explaining
  // its residual, the other joints quiet.
  bool fault_holds(const FaultFit& fit, int j, Real significant,
                   const ResidualConfig& c) const noexcept {
    bool quiet = true;
    const Window& w = window_;
    for (int i = 0; i < N; ++i) quiet = quiet && (i == j || flagged(i) || w.rr(i) <= c.quiet * w.weight);
    return fit.explained >= significant && fit.explained >= c.explained * w.rr(j) && quiet;
  }

  void test(const ResidualConfig& c) noexcept {
    const Real total = energy();
    const Real payload = payload_explained();
    const Real significant = c.significance * window_.weight;
    bool payload_beats_every_fault = payload >= significant && payload >= c.explained * total;
    for (int j = 0; j < N; ++j) {
      const auto k = static_cast<std::size_t>(j);
      statistic_(j) = 0.0;
      if (flagged(j)) continue;
      const FaultFit fit = fault_fit(j, c);
      payload_beats_every_fault =
          payload_beats_every_fault && total - fit.explained >= c.payload_margin * (total - payload);
      const bool holds = fault_holds(fit, j, significant, c) &&
                         total - payload >= c.payload_margin * (total - fit.explained);
      const Real h = 1.0 + fit.g;
      if (holds) statistic_(j) = (1.0 - h) / (1.0 - c.partial_threshold);
      streak_[k] = holds && h < c.partial_threshold ? saturating_increment(streak_[k]) : 0;
      if (streak_[k] >= confirm_steps_) flag(j, h, c);
    }
    payload_streak_ = payload_beats_every_fault ? saturating_increment(payload_streak_) : 0;
    if (payload_streak_ >= confirm_steps_) change_detected_ = true;
  }

  void collect() noexcept {
    if (--collecting_ == 0) payload_ready_ = true;
  }

  void flag(int j, Real h, const ResidualConfig& c) noexcept {
    h_hat_(j) = std::clamp(h, Real(0.0), Real(1.0));
    kind_[static_cast<std::size_t>(j)] = h_hat_(j) < c.total_threshold ? FaultKind::total : FaultKind::partial;
    // The refinement starts from the flag's estimate, weighted as a window
    // at the smallest tested torque (the two-link detector's reason).
    const Real prior = c.min_torque * c.min_torque / (1.0 - window_decay_);
    refine_tt_(j) = prior;
    refine_rt_(j) = (h_hat_(j) - 1.0) * prior;
    // The payload's sums held this joint's rows, which its test now leaves out.
    window_.ww.setZero();
    window_.wr.setZero();
    payload_streak_ = 0;
  }

  // After a flag: the fault size h = 1 + g from a longer fit; a partial
  // fault refined below total_threshold becomes total (never back).
  void refine(int j, const ResidualConfig& c) noexcept {
    refine_rt_(j) = refine_decay_ * refine_rt_(j) + residual_(j) * filtered_torque_(j);
    refine_tt_(j) = refine_decay_ * refine_tt_(j) + filtered_torque_(j) * filtered_torque_(j);
    h_hat_(j) = std::clamp(1.0 + refine_rt_(j) / refine_tt_(j), Real(0.0), Real(1.0));
    if (h_hat_(j) < c.total_threshold) kind_[static_cast<std::size_t>(j)] = FaultKind::total;
  }

  // Every joint not flagged within 3 spreads (of the last sample's).
  bool within_noise() const noexcept {
    for (int j = 0; j < N; ++j) {
      if (!flagged(j) && !(std::fabs(residual_(j)) <= 3.0 * spread_(j))) return false;
    }
    return true;
  }

  bool any_flag() const noexcept {
    for (int j = 0; j < N; ++j) {
      if (flagged(j)) return true;
    }
    return false;
  }

  Real dt_, decay_, window_decay_, refine_decay_, noise_decay_;
  int confirm_steps_, payload_periods_, settle_periods_, learn_periods_;
  Real noise_floor_;
  Payload prior_;
  Real radius_;  // the farthest a payload's centre may be: the prior's extent on every axis

  bool primed_ = false;
  SerialMomentum<N> previous_;
  Vector residual_ = Vector::Zero();
  Vector filtered_torque_ = Vector::Zero();  // the command through the observer's filter
  Vector onset_torque_ = Vector::Zero();     // the same, from the last sample within the noise
  Directions payload_filtered_ = Directions::Zero();  // W: r = W d for a change d of the last link
  Window window_;
  Window collected_;  // unweighted, over a change of the arm's payload_window
  Vector spread_ = Vector::Zero();
  Vector statistic_ = Vector::Zero();
  Vector h_hat_ = Vector::Ones();
  Vector refine_rt_ = Vector::Zero(), refine_tt_ = Vector::Zero();
  Vector noise_energy_ = Vector::Zero();
  Real noise_weight_ = 0.0;
  std::array<int, N> streak_{};
  std::array<FaultKind, N> kind_{};
  int payload_streak_ = 0;
  int learning_ = 0;  // periods left of learning the noise level, after reset()
  int wait_ = 0;
  int collecting_ = 0;
  bool change_detected_ = false;
  bool payload_ready_ = false;
};

ANMPC_NAMESPACE_END
