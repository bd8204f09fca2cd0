// The ANMPC controller: one real-time step composes every stage in the data
// flow order measurement -> velocity -> (estimators -> detector) ->
// supervisor -> reference and law -> torque. The estimation and detection
// chain is a type of its own (PaperChain, MomentumChain; anmpc/chain.hpp
// says what a chain provides); the controller holds the one its config
// chose and dispatches to it once per step. The reference, the law, the
// supervisor and the torque's shaping are shared.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <variant>

#include "anmpc/arm_model.hpp"
#include "anmpc/chain.hpp"
#include "anmpc/controller_config.hpp"
#include "anmpc/delivered_torque.hpp"
#include "anmpc/joint_limits.hpp"
#include "anmpc/momentum_chain.hpp"
#include "anmpc/paper_chain.hpp"
#include "anmpc/precision.hpp"
#include "anmpc/stop_path.hpp"
#include "anmpc/supervisor.hpp"

ANMPC_NAMESPACE_BEGIN

// Largest angle accepted as a measurement, rad.
constexpr Real max_measured_angle = 1e3;

class Controller {
 public:
  // On an invalid config, estimate or model, host builds throw
  // std::invalid_argument naming the field; builds without exceptions build
  // from the defaults and stay in SAFE_STOP (reason invalid_config), reset()
  // included. `model`: the arm's fixed part (Table II's by default).
  Controller(const ControllerConfig& config, const ArmParams& initial_estimate,
             const ArmModel& model = ArmModel{});

  void reset() noexcept;

  // The lifecycle a robot's control framework drives (as ros2_control's
  // controller interface has it: configure -> activate -> update ->
  // deactivate). A controller constructed from a config is configured and
  // active; these let a host build it once and start and stop it.
  // configure: the new config if it is valid (an empty Issue), else the rule
  // it breaks, keeping the old one; either way the controller is inactive
  // after it. Not real-time: the paper chain's mode filters allocate.
  Issue configure(const ControllerConfig& config);
  // Starts from `initial_estimate` as a fresh controller would (state, fits,
  // filters and flags reset); an invalid estimate is refused (the Issue) and
  // the controller stays as it was.
  Issue activate(const ArmParams& initial_estimate) noexcept;
  // One control period: step() under the lifecycle's name.
  Vec2 update(Real t, const Vec2& theta, const Vec2& desired, const Vec2& desired_ahead) noexcept {
    return step(t, theta, desired, desired_ahead);
  }
  // Latches SAFE_STOP (reason inactive) and returns the torque to leave on
  // the actuators: zero, the stop the controller makes after a fault.
  Vec2 deactivate() noexcept;
  bool active() const noexcept { return supervisor_.reason() != StopReason::inactive; }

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
  // The chain's own types, one alternative per Estimator (the config fixes which).
  using Chain = std::variant<PaperChain, MomentumChain>;
  static Chain make_chain(const ControllerConfig& config, const ArmModel& model,
                          const ArmParams& initial_estimate);
  // f(the chain), whichever it is: one dispatch, and the calls inside f are
  // direct. Not std::visit: it may throw (abort, without exceptions) on a
  // valueless variant, which a chain that never throws cannot leave.
  template <class F>
  decltype(auto) with_chain(F&& f) noexcept { return dispatch(chain_, f); }
  template <class F>
  decltype(auto) with_chain(F&& f) const noexcept { return dispatch(chain_, f); }
  int estimates_needed() const noexcept;  // the chain's, for the supervisor
  template <class V, class F>
  static decltype(auto) dispatch(V& chain, F& f) noexcept {
    if (auto* paper = std::get_if<PaperChain>(&chain)) return f(*paper);
    return f(*std::get_if<MomentumChain>(&chain));
  }
  // The step after the input checks and the measurement: the stop's torque
  // in SAFE_STOP, else the chain's estimates and verdict, then the law.
  Vec2 advance(Real t, const Vec2& desired, const Vec2& desired_ahead) noexcept;
  // The chain's part of a step, for either chain; all the rest is out of the
  // template, compiled once.
  template <class C>
  void estimate_and_detect(C& chain, const ElbowAngle& elbow, const Vec2& delivered) noexcept;
  // This step's P1, P2 into the law's estimate, as a physical set only.
  void adopt_estimate(const Vec4& p1, const Vec3& p2, const JointTerms& terms) noexcept;
  // The verdict's stop, the supervisor's mode, the law and the torque's shaping.
  Vec2 steer(Real t, const ElbowAngle& elbow) noexcept;
  // Whether this step's measurement may be used: false (nothing runs, the
  // torque is zero) on bad input or in a stop with every torque off.
  bool accept_input(Real t, const Vec2& theta, const Vec2& desired,
                    const Vec2& desired_ahead) noexcept;
  bool fault_stop() const noexcept;
  void stop_on_wrong_step() noexcept;
  // A partial fault whose joint's torque is scaled by 1 / h_hat.
  bool compensated(int joint_index) const noexcept;
  // A flagged joint whose actuator is not trusted: its torque goes off.
  bool joint_off(int joint_index) const noexcept;
  // The law's torque toward `desired` (`desired_ahead` a horizon on);
  // free_joint >= 0: that joint's torque is off and its coupling is
  // compensated (predictive_torque_one_free). shaped: the reference (5)-(7)
  // leads back to the path over the time coefficient (up to t_max, 10 s:
  // the paper's smooth recovery); unshaped, as a stop needs, it is the path a
  // horizon ahead.
  // Inline: a step's only call of the law stays one call.
  Vec2 law_torque(const Vec2& desired, const Vec2& desired_ahead, const ElbowAngle& elbow,
                  int free_joint, bool shaped) const noexcept {
#if ANMPC_LAW_PREDICTION
    if (config_.law_actuator == LawActuator::predict && !actuator_.ideal()) {
      return law_torque_predicted(desired, desired_ahead, free_joint, shaped);
    }
#endif
    return law_torque_from(measurement_, elbow, desired, desired_ahead, free_joint, shaped);
  }
  // The law from the measurement `m` (`elbow` its trig of theta2).
  // The real arm's terms' torque (JointTerms::torque) at m's pose (`elbow`
  // its trig), its friction at `velocity`.
  Vec2 terms_torque(const Measurement& m, const ElbowAngle& elbow, const Vec2& velocity) const noexcept;
  Vec2 law_torque_from(const Measurement& m, const ElbowAngle& elbow, const Vec2& desired,
                       const Vec2& desired_ahead, int free_joint, bool shaped) const noexcept;
  // law_actuator = predict (docs/design.md §12, "The law through the
  // actuator"): the law from the measurement advanced through the periods the
  // model's actuator takes to deliver a command (its delay, and its lag
  // rounded to periods) by the law's model under the torques already sent.
  // Not inlined: the plain law's steps keep their short frame.
  [[gnu::noinline]] Vec2 law_torque_predicted(const Vec2& desired, const Vec2& desired_ahead, int free_joint,
                                              bool shaped) const noexcept;
  Measurement predicted_measurement(int periods) const noexcept;
  bool excitation_keeps_to_limits() const noexcept;

  // The safe stop (controller_stop.cpp; docs/design.md §7, "Stops").
  Vec2 stop_torque(Real t, const ElbowAngle& elbow) noexcept;
  void begin_stop(Real t) noexcept;
  void settle_stop(Real t) noexcept;
  // A stop under way with a joint still driven: the measurement is still read.
  bool powered_stop() const noexcept;
  // Whether this SAFE_STOP's stop has begun (its joints' phases are set): a
  // stop latched outside a step has not.
  bool stop_begun() const noexcept { return info_.stop_phase[0] != StopPhase::none; }
  void end_powered_stop() noexcept;
  Vec2 finish(Vec2 torque) noexcept;
  JointLimits limits() const noexcept { return JointLimits(config_); }

  ControllerConfig config_;
  ArmModel model_;
  ArmParams initial_estimate_;
  Chain chain_;
  Supervisor supervisor_;
  ReferenceGovernor governor_;
  StopPath stop_path_;
  Real last_moving_ = 0.0;  // the stop's last step with a joint faster than its rest speed

  Measurement measurement_;
  // The step's outcome; its estimate, raw estimates, statuses and the
  // detector's verdict are also the state the next step works from.
  StepInfo info_;
  std::int64_t estimates_produced_ = 0;
  Vec2 torque_lag1_ = Vec2::Zero();  // tau(k-1)
  Vec2 torque_lag2_ = Vec2::Zero();  // tau(k-2)
  // The arm model's actuator: what the commands sent deliver, to the chains'
  // rows and residual and, with law_actuator = predict, to the law.
  DeliveredTorque actuator_;
  Real last_time_ = 0.0;
  bool has_stepped_ = false;
  bool built_invalid_ = false;  // no-exceptions builds: made from an invalid config
  StopCategory stop_category_ = StopCategory::torque_off;  // the stop under way's (beside the bools: unpadded)
};

ANMPC_NAMESPACE_END
