// The ANMPC controller: one real-time step composes every stage in the data
// flow order measurement -> velocity (backward differences or kinematic
// filter) -> (reference; estimators -> [mode filters] -> fault detector) ->
// supervisor -> torque. The paper's chain and the momentum chain share the
// reference, the law and the supervisor; they differ in estimate_parameters()
// and detect() only.
#pragma once

#include <array>
#include <cstdint>

#include "anmpc/arm_model.hpp"
#include "anmpc/controller_config.hpp"
#include "anmpc/differentiator.hpp"
#include "anmpc/fault_detector.hpp"
#include "anmpc/kinematic_filter.hpp"
#include "anmpc/mode_filter.hpp"
#include "anmpc/momentum_estimator.hpp"
#include "anmpc/residual_detector.hpp"
#include "anmpc/supervisor.hpp"
#include "anmpc/window_estimator.hpp"

namespace anmpc {

// Largest angle accepted as a measurement, rad.
constexpr double max_measured_angle = 1e3;

// What one step decided and saw; every step fills it whole, including the
// steps that stop or are refused.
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
  Vec2 step(double t, const Vec2& theta, const Vec2& desired, const Vec2& desired_ahead) noexcept;
  // The same with measured velocity and acceleration (Differentiation::exact).
  Vec2 step_exact(double t, const Measurement& measurement, const Vec2& desired,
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
  Vec2 statistic() const noexcept;
  bool fault(int joint_index) const noexcept;
  FaultKind fault_kind(int joint_index) const noexcept;
  Vec2 h_hat() const noexcept;
  void fill_info() noexcept;
  Vec2 run(double t, const Vec2& desired, const Vec2& desired_ahead) noexcept;
  bool accept_input(double t, const Vec2& theta, const Vec2& desired,
                    const Vec2& desired_ahead) noexcept;
  void estimate_parameters(const ElbowAngle& elbow) noexcept;
  void estimate_paper(const ElbowAngle& elbow) noexcept;
  void estimate_momentum(const ElbowAngle& elbow) noexcept;
  void detect() noexcept;
  bool fault_stop() const noexcept;
  // A partial fault whose joint's torque is scaled by 1 / h_hat.
  bool compensated(int joint_index) const noexcept;
  // A flagged joint whose torque is switched off while the other goes on.
  bool torque_off(int joint_index) const noexcept;
  Vec4 joint1_from_point_mass(const Vec3& p2) const noexcept;
  Vec2 control_torque(double t, const Vec2& desired, const Vec2& desired_ahead,
                      const ElbowAngle& elbow) const noexcept;
  Vec2 finish(Vec2 torque) noexcept;

  ControllerConfig config_;
  ArmParams initial_estimate_;
  BackwardDifferentiator differentiator_;
  WindowEstimator<4> estimator1_;
  WindowEstimator<3> estimator2_;
  std::array<ModeFilter, 4> filters1_;  // c1, c2, c3, mu1 over h1
  std::array<ModeFilter, 3> filters2_;  // c2, c3, mu2 over h2
  SampleBuffer filter_scratch_;  // the window's length: the filters' rebuilds share it
  FaultDetector detector_;
  KinematicFilter velocity_filter_;
  // The applied torque through the same filter as the angle, so that the
  // momentum rows and the residual compare like with like.
  KinematicFilter torque_filter_;
  MomentumEstimator momentum_;
  ResidualDetector residual_;
  Supervisor supervisor_;

  Measurement measurement_;
  // The step's outcome; its estimate, raw estimates and statuses are also the
  // state the next step works from.
  StepInfo info_;
  Vec4 fitted_p1_;  // momentum chain: the last accepted solutions
  Vec3 fitted_p2_;
  // Momentum chain: periods left in which, after a restart of the fits, the
  // residual test waits for both joints to be re-fitted.
  std::int64_t refit_wait_ = 0;
  bool refitted_[2] = {true, true};
  std::int64_t estimates_produced_ = 0;
  Vec2 torque_lag1_ = Vec2::Zero();  // tau(k-1)
  Vec2 torque_lag2_ = Vec2::Zero();  // tau(k-2)
  double last_time_ = 0.0;
  bool has_stepped_ = false;
  bool built_invalid_ = false;  // no-exceptions builds: made from an invalid config
};

}  // namespace anmpc
