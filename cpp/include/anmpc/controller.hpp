// The ANMPC controller: one real-time step composes every stage in the data
// flow order measurement -> velocity (backward differences or kinematic
// filter) -> (reference; estimators -> [mode filters] -> fault detector) ->
// supervisor -> torque. The paper's chain and the momentum chain share the
// reference, the law and the supervisor; they differ in estimate_parameters()
// and detect() only.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <variant>

#include "anmpc/arm_model.hpp"
#include "anmpc/chain_stages.hpp"
#include "anmpc/controller_config.hpp"
#include "anmpc/precision.hpp"
#include "anmpc/supervisor.hpp"

ANMPC_NAMESPACE_BEGIN

// Largest angle accepted as a measurement, rad.
constexpr Real max_measured_angle = 1e3;

// What one step decided and saw, whole after every step, including the steps
// that stop or are refused (these leave the estimators and the detector as
// they were, so their fields keep the last values).
struct StepInfo {
  Mode mode = Mode::anmpc;
  StopReason reason = StopReason::none;
  ArmParams estimate;  // the parameters the control law used
  // The unfiltered P1, P2 of this step: meaningful only where the status is ok.
  Vec4 raw_p1 = Vec4::Zero();
  Vec3 raw_p2 = Vec3::Zero();
  EstimateStatus status_p1 = EstimateStatus::filling;
  EstimateStatus status_p2 = EstimateStatus::filling;
  Vec2 v = Vec2::Zero();          // the paper detector's V per joint
  // The detector's statistic per joint in units of its threshold: a joint is
  // flagged when it exceeds 1 (V_i / V_i^s for the paper's detector).
  Vec2 statistic = Vec2::Zero();
  Vec2 h_hat = Vec2::Ones();      // the believed fault gain (the paper's detector: 0 once flagged)
  Vec2 residual = Vec2::Zero();   // momentum residual, N m (zero for the paper's chain)
  // The residual detector's view (ResidualDetector::spread, tested_gain):
  // zero and NaN for the paper's chain.
  Vec2 residual_spread = Vec2::Zero();
  Vec2 tested_gain = Vec2::Constant(std::numeric_limits<Real>::quiet_NaN());
  std::array<bool, 2> fault{false, false};
  std::array<FaultKind, 2> fault_kind{FaultKind::none, FaultKind::none};
};

class Controller {
 public:
  // On an invalid config or estimate, host builds throw std::invalid_argument
  // naming the field; builds without exceptions build from the defaults and
  // stay in SAFE_STOP (reason invalid_config), reset() included.
  Controller(const ControllerConfig& config, const ArmParams& initial_estimate);

  void reset() noexcept;

  // One control period in backward-difference mode: theta is the measured
  // angle at t, desired = theta_s(t), desired_ahead = theta_s(t + H dt).
  // Never allocates, never throws, never returns a non-finite torque.
  Vec2 step(Real t, const Vec2& theta, const Vec2& desired, const Vec2& desired_ahead) noexcept;
  // The same with measured velocity and acceleration (Differentiation::exact).
  Vec2 step_exact(Real t, const Measurement& measurement, const Vec2& desired,
                  const Vec2& desired_ahead) noexcept;

  const ControllerConfig& config() const noexcept { return config_; }
  // The last step's outcome.
  const StepInfo& info() const noexcept { return info_; }
  Mode mode() const noexcept { return supervisor_.mode(); }
  StopReason reason() const noexcept { return supervisor_.reason(); }
  // The P1, P2 the law and the paper's detector use: mode-filtered (paper
  // chain) or the least-squares fit's latest accepted solution (momentum chain).
  Vec4 filtered_p1() const noexcept;
  Vec3 filtered_p2() const noexcept;
  const Measurement& measurement() const noexcept { return measurement_; }

 private:
  Vec2 run(Real t, const Vec2& desired, const Vec2& desired_ahead) noexcept;
  bool accept_input(Real t, const Vec2& theta, const Vec2& desired,
                    const Vec2& desired_ahead) noexcept;
  void estimate_parameters(const ElbowAngle& elbow) noexcept;
  void estimate_paper(const ElbowAngle& elbow) noexcept;
  void estimate_momentum(const ElbowAngle& elbow) noexcept;
  // filtered1, filtered2: this step's filtered_p1(), filtered_p2(), which the paper's detector judges.
  void detect(const ElbowAngle& elbow, const Vec4& filtered1, const Vec3& filtered2) noexcept;
  void detect_residual(const ElbowAngle& elbow) noexcept;
  // The detector's verdict into info_: the flags, kinds, h_hat and statistics
  // that the supervisor, the torque's shaping and the next step read.
  void record_verdict() noexcept;
  bool fault_stop() const noexcept;
  // A partial fault whose joint's torque is scaled by 1 / h_hat.
  bool compensated(int joint_index) const noexcept;
  // A flagged joint whose torque is switched off while the other goes on.
  bool torque_off(int joint_index) const noexcept;
  Vec4 joint1_from_point_mass(const Vec3& p2) const noexcept;
  Vec2 control_torque(Real t, const Vec2& desired, const Vec2& desired_ahead,
                      const ElbowAngle& elbow) const noexcept;
  Vec2 finish(Vec2 torque) noexcept;

  // The chain's own stages, one alternative per Estimator (the config fixes which).
  using Stages = std::variant<PaperStages, MomentumStages>;
  static Stages make_stages(const ControllerConfig& config, const ArmParams& initial_estimate);
  PaperStages& paper() noexcept { return held<PaperStages>(stages_); }
  const PaperStages& paper() const noexcept { return held<const PaperStages>(stages_); }
  MomentumStages& momentum() noexcept { return held<MomentumStages>(stages_); }
  const MomentumStages& momentum() const noexcept { return held<const MomentumStages>(stages_); }
  // The alternative the config chose at construction, which never changes: the
  // compiler is told so, and the many reads of a step need no index check.
  template <class T, class V>
  static T& held(V& stages) noexcept {
    T* const p = std::get_if<std::remove_const_t<T>>(&stages);
#if defined(_MSC_VER) && !defined(__clang__)
    __assume(p != nullptr);
#else
    if (!p) __builtin_unreachable();
#endif
    return *p;
  }

  ControllerConfig config_;
  ArmParams initial_estimate_;
  Stages stages_;
  Supervisor supervisor_;

  Measurement measurement_;
  // The step's outcome; its estimate, raw estimates, statuses and the
  // detector's verdict are also the state the next step works from.
  StepInfo info_;
  std::int64_t estimates_produced_ = 0;
  Vec2 torque_lag1_ = Vec2::Zero();  // tau(k-1)
  Vec2 torque_lag2_ = Vec2::Zero();  // tau(k-2)
  Real last_time_ = 0.0;
  bool has_stepped_ = false;
  bool built_invalid_ = false;  // no-exceptions builds: made from an invalid config
};

ANMPC_NAMESPACE_END
