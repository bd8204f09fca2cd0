// Fault detection from the generalized-momentum residual (De Luca and
// Mattone, 2003), with the fault size and a test that tells a payload from
// an actuator fault.
//
// Per joint, r_i = K (p_i - p_i(0) - int (tau_i - beta_i + r_i) dt) on the
// current model: it follows (h_i - 1) tau_i with lag 1/K, from velocities
// only. A payload also moves r, but on both joints at once and in a pattern
// fixed by the dynamics: a point mass m at distance s on link 2 adds
// m (l1^2 + s^2, s^2, l1 s) to (c1, c2, c3), so r = -m (w0 + s^2 w1 + s w2),
// where w_a is the same filter run on the momentum of the basis direction a.
// Over a short exponentially weighted window the detector fits both
// hypotheses by least squares: a fault on joint i (r_i = g tau_i filtered,
// the other joint quiet) and a payload (one m, the best s on a grid). A
// joint is flagged when its fault hypothesis is significant against the
// noise, explains its residual, beats every payload, and the fitted gain
// 1 + g lies below partial_threshold, for confirm_time. With friction_width
// set, it must also beat "the joint's friction is not what the model holds"
// (r_i = phi s(dtheta_i) filtered, s a smooth sign): Coulomb friction the
// model lacks reads as a fault while the torque follows the motion, and
// where the two cannot be told apart the test waits. With static_torque set,
// a joint at rest (slower than static_speed) whose residual stays within it
// is not tested: static friction or a tilted base's weight may be holding it
// still under its torque, which reads as a total fault. See docs/design.md.
#pragma once

#include <array>
#include <limits>
#include <cstdint>

#include <Eigen/Core>

#include "anmpc/arm_model.hpp"
#include "anmpc/differentiator.hpp"
#include "anmpc/precision.hpp"

ANMPC_NAMESPACE_BEGIN

enum class FaultKind : std::uint8_t { none, partial, total };
constexpr const char* fault_kind_names[] = {"none", "partial", "total"};

// Each member's unit and meaning: ANMPC_CONFIG_FIELDS (controller_config.hpp).
struct ResidualConfig {
  Real bandwidth = 100.0;
  Real window = 0.03;
  Real confirm_time = 0.005;
  Real partial_threshold = 0.8;
  Real total_threshold = 0.3;
  Real min_torque = 0.1;
  Vec2 noise{0.01, 0.004};
  Real noise_time = 2.0;
  Real model_error = 0.03;
  Real significance = 6.0;
  Real explained = 0.6;
  Real quiet = 16.0;
  Real payload_margin = 3.0;
  Real friction_width = 0.0;
  Vec2 static_torque{0.0, 0.0};
  Real static_speed = 0.3;
  Real refine_time = 0.5;
  Real refit_wait = 1.0;
  Real ratio_agreement = 0.05;
};

class ResidualDetector {
 public:
  // `config` gives the detector its time constants; its thresholds are read
  // from the config each call passes (the controller's, held once: a copy
  // here would cost the microcontroller image 160 B of its 8 KB).
  // `coulomb_width`: the model's smooth sign of Coulomb friction (JointTerms).
  ResidualDetector(Real dt, Real link1_length, Real coulomb_width, const ResidualConfig& config) noexcept;

  void reset() noexcept;

  // One sample of the velocity estimate, each joint's own current estimate
  // (P1 for joint 1, P2 for joint 2, each with its real arm's terms: a
  // fault on one joint then leaves the other's residual alone), and the
  // commanded torque applied since the previous sample. `models_current`
  // false (the estimator restarted after a change of the arm and has not
  // re-fitted both joints) suspends the test: a residual on a stale model
  // reads the change itself as a fault. `elbow` is the trig of
  // estimate.theta(1).
  void update(const Measurement& estimate, const ElbowAngle& elbow, const Row1Params& p1,
              const Row2Params& p2, const Vec2& commanded, bool models_current,
              const ResidualConfig& config) noexcept;

  // The slow, structural test: both joints' fits estimate c2 and c3, and a
  // fault on joint i scales joint i's fit by 1 / h_i, while a payload moves
  // them together. Called with the fits' shared parameters once both are
  // current; flags joint 2 (1) when its (c2, c3) exceed joint 1's (2's) by
  // the same ratio 1 / h, with h below partial_threshold, for confirm_time.
  // Returns the index of the joint it flagged, or -1.
  int compare_fits(const Vec2& shared1, const Vec2& shared2, const ResidualConfig& config) noexcept;

  const Vec2& residual() const noexcept { return residual_; }
  const Vec2& h_hat() const noexcept { return h_hat_; }
  // The test statistic per joint, in units of its threshold (flag above 1).
  const Vec2& statistic() const noexcept { return statistic_; }
  // What the test weighs, per joint, for figures and logs: the residual's
  // expected spread (sensor noise and the torque's model error: the test's
  // unit, N m), and the gain h the fault hypothesis fits on the test window,
  // NaN where the joint is not tested (|filtered torque| under min_torque,
  // models not current, or already flagged).
  const Vec2& spread() const noexcept { return spread_; }
  const Vec2& tested_gain() const noexcept { return tested_gain_; }
  bool fault(int joint_index) const noexcept { return kind_[joint_index] != FaultKind::none; }
  bool any_fault() const noexcept { return fault(0) || fault(1); }
  FaultKind kind(int joint_index) const noexcept { return kind_[joint_index]; }
  Real link1_length() const noexcept { return link1_; }  // m, the arm model's

 private:
  static constexpr int basis = 3;    // payload directions (l1^2, 0, 0), (1, 1, 0), (0, 0, l1)
  static constexpr int positions = 9;  // grid of payload positions s on link 2

  // Exponentially weighted sums of one joint's test.
  struct Sums {
    Real rr = 0.0, rt = 0.0, tt = 0.0;
    Real rs = 0.0, ss = 0.0;  // with the filtered smooth sign of the joint's velocity
    Eigen::Matrix<Real, basis, 1> rw = Eigen::Matrix<Real, basis, 1>::Zero();
    Eigen::Matrix<Real, basis, basis> ww = Eigen::Matrix<Real, basis, basis>::Zero();
    Real weight = 0.0;
  };

  // The residual's noise level and the test window's sums, this sample's.
  void accumulate(const ResidualConfig& config) noexcept;
  void test(int joint, const ResidualConfig& config) noexcept;
  // The residual's noise level per joint used to scale the test (N m).
  Vec2 noise(const ResidualConfig& config) const noexcept;
  // Whether the fault fit on `own`'s joint leaves payload_margin times less
  // residual energy than a point mass at the best of the grid's positions.
  bool beats_every_payload(const Sums& own, const Sums& other, Real explained,
                           const ResidualConfig& config) const noexcept;
  // Whether it leaves payload_margin times less than a change of the joint's
  // friction (always, without the friction hypothesis).
  bool beats_friction(const Sums& own, Real explained, const ResidualConfig& config) const noexcept;
  void flag(int joint, Real h, const ResidualConfig& config) noexcept;
  // Row i of M(theta) dtheta, and the non-torque terms beta of dp/dt = h tau - beta.
  struct Momentum {
    Vec2 p = Vec2::Zero();
    Vec2 beta = Vec2::Zero();
  };
  // Inline: four a step (each model at both ends of the period), and the
  // rows' models use one component each.
  static Momentum momentum(const ArmParams& c, const ElbowAngle& elbow, const Vec2& velocity) noexcept {
    return {mass_matrix(c, elbow) * velocity,
            Vec2(c.mu1 * velocity(0), c.c3 * elbow.sin * velocity(0) * (velocity(0) + velocity(1)) + c.mu2 * velocity(1))};
  }
  // The momenta of the payload directions.
  std::array<Momentum, basis> direction_momenta(const ElbowAngle& elbow, const Vec2& velocity) const noexcept;
  // dp/dt + beta over the period from `before` to `after`: a finite difference,
  // beta by the trapezoidal rule.
  Vec2 momentum_rate(const Momentum& before, const Momentum& after) const noexcept {
    return (after.p - before.p) / dt_ + 0.5 * (before.beta + after.beta);
  }

  Real dt_;
  Real decay_;         // exp(-K dt): the observer's filter
  Real window_decay_;  // exp(-dt / window)
  Real refine_decay_;
  Real noise_decay_;
  int confirm_steps_;
  bool primed_ = false;  // (beside the int: the microcontroller image's RAM has no byte to pad with)
  Real link1_;
#if ANMPC_ARM_TERMS
  Real coulomb_width_;
#endif

  Measurement previous_;
  ElbowAngle previous_elbow_{0.0};
  std::array<Momentum, basis> previous_directions_{};  // the directions' momenta at previous_
  Vec2 residual_ = Vec2::Zero();
  Vec2 filtered_torque_ = Vec2::Zero();
  Vec2 filtered_sign_ = Vec2::Zero();  // the smooth signs of the velocities, as filtered as the torque
  Eigen::Matrix<Real, 2, basis> payload_ = Eigen::Matrix<Real, 2, basis>::Zero();  // w_a per joint
  std::array<Sums, 2> sums_{};
  Vec2 h_hat_ = Vec2::Ones();
  Vec2 statistic_ = Vec2::Zero();
  Vec2 spread_ = Vec2::Zero();
  Vec2 tested_gain_ = Vec2::Constant(std::numeric_limits<Real>::quiet_NaN());
  std::array<int, 2> streak_{0, 0};
  std::array<int, 2> structural_streak_{0, 0};
  std::array<FaultKind, 2> kind_{FaultKind::none, FaultKind::none};
  std::array<Real, 2> refine_rt_{0.0, 0.0}, refine_tt_{0.0, 0.0};
  Vec2 noise_energy_ = Vec2::Zero();  // slow EW of r^2 while healthy
  Real noise_weight_ = 0.0;
};

ANMPC_NAMESPACE_END
