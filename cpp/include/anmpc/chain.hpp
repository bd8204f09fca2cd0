// What the controller hands an estimation and detection chain each step, and
// what a chain must provide. A chain is a type with these members (the
// controller dispatches to it once per step, so a step's calls are direct):
//
//   (constructed by Controller::make_chain from its own part of the config)
//   using Output = ...;  // its own output of a step, an alternative of ChainOutput
//   void reset(const ArmParams& initial_estimate) noexcept;  // as constructed
//   Measurement measure(const Vec2& theta) noexcept;  // velocity (and acceleration) from the angle
//   void estimate(const ChainStep&, StepInfo&) noexcept;  // raw estimates and their statuses
//   Vec4 law_p1() const noexcept;                   // the P1, P2 the law uses
//   Vec3 law_p2() const noexcept;
//   JointTerms fitted_terms() const noexcept;       // the real arm's terms (the law feeds gravity forward)
//   int estimates_needed() const noexcept;  // estimates an excitation waits for before the law runs again
//   // The verdict into info (flags, kinds, h_hat, statistics); p1, p2: this
//   // step's law_p1(), law_p2(), which the controller has read already.
//   void detect(const ChainStep&, const Vec4& p1, const Vec3& p2, StepInfo& info) noexcept;
//
// The controller owns the reference, the law, the supervisor and the torque's
// shaping, which every chain shares; a new chain is a new such type and an
// alternative of Controller's variant.
#pragma once

#include <array>
#include <limits>
#include <variant>

#include "anmpc/arm_model.hpp"
#include "anmpc/controller_config.hpp"
#include "anmpc/differentiator.hpp"
#include "anmpc/precision.hpp"
#include "anmpc/residual_detector.hpp"
#include "anmpc/supervisor.hpp"
#include "anmpc/window_estimator.hpp"

ANMPC_NAMESPACE_BEGIN

// Each chain's own output of a step (StepInfo::output holds the one of the
// chain that ran).
struct PaperOutput {
  Vec2 v = Vec2::Zero();  // the V test's statistic per joint, (22), (23)
};
struct MomentumOutput {
  Vec2 residual = Vec2::Zero();  // the momentum residual, N m
  // The residual detector's view (ResidualDetector::spread, tested_gain).
  Vec2 residual_spread = Vec2::Zero();
  Vec2 tested_gain = Vec2::Constant(std::numeric_limits<Real>::quiet_NaN());
};
using ChainOutput = std::variant<PaperOutput, MomentumOutput>;

// What one step decided and saw, whole after every step, including the steps
// that stop or are refused (these leave the estimators and the detector as
// they were).
struct StepInfo {
  Mode mode = Mode::anmpc;
  StopReason reason = StopReason::none;
  ArmParams estimate;  // the parameters the control law used
  JointTerms terms;    // the real arm's terms the residual used (none for the paper's chain)
  // The unfiltered P1, P2 of this step: meaningful only where the status is ok.
  Vec4 raw_p1 = Vec4::Zero();
  Vec3 raw_p2 = Vec3::Zero();
  EstimateStatus status_p1 = EstimateStatus::filling;
  EstimateStatus status_p2 = EstimateStatus::filling;
  // The detector's statistic per joint in units of its threshold: a joint is
  // flagged when it exceeds 1 (V_i / V_i^s for the paper's detector).
  Vec2 statistic = Vec2::Zero();
  Vec2 h_hat = Vec2::Ones();      // the believed fault gain (the paper's detector: 0 once flagged)
  std::array<bool, 2> fault{false, false};
  std::array<FaultKind, 2> fault_kind{FaultKind::none, FaultKind::none};
  // The angle the law steered toward this step: the desired path as the
  // limits govern it, or a stop's path (NaN where no law ran).
  Vec2 reference = Vec2::Constant(std::numeric_limits<Real>::quiet_NaN());
  std::array<StopPhase, 2> stop_phase{StopPhase::none, StopPhase::none};
  ChainOutput output;  // the chain's own: Controller::reset makes it the configured chain's
};

// The step's inputs a chain reads.
struct ChainStep {
  const ControllerConfig& config;  // the controller's settings, held once
  const ArmParams& initial_estimate;  // the controller's, which a chain restarts from
  const Measurement& measurement;
  const ElbowAngle& elbow;
  const Vec2& torque_lag1;  // tau(k-1), as the controller emitted it
  const Vec2& torque_lag2;  // tau(k-2)
  // The torque the model's actuator delivered over the period just ended
  // (DeliveredTorque): tau(k-1), bit for bit, for the ideal actuator.
  const Vec2& delivered;
};

ANMPC_NAMESPACE_END
