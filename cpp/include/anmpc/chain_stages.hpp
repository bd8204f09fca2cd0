// The stages that only one estimation chain uses. A controller runs one chain
// for its whole life (the config fixes it), so it holds one of these sets, not
// both: neither chain's state costs the other memory (on a microcontroller the
// paper chain's 7 mode filters alone are more than the momentum chain's RAM
// budget allows).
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
#include "anmpc/precision.hpp"
#include "anmpc/residual_detector.hpp"
#include "anmpc/window_estimator.hpp"

ANMPC_NAMESPACE_BEGIN

// The paper's chain: backward differences, the window estimators, the mode
// filters and the paper's detector.
struct PaperStages {
  PaperStages(const ControllerConfig& config, const ArmParams& initial_estimate);
  void reset(const ArmParams& initial_estimate) noexcept;

  BackwardDifferentiator differentiator;
  WindowEstimator<4> estimator1;
  WindowEstimator<3> estimator2;
  std::array<ModeFilter, 4> filters1;  // c1, c2, c3, mu1 over h1
  std::array<ModeFilter, 3> filters2;  // c2, c3, mu2 over h2
  SampleBuffer filter_scratch;         // the window's length: the filters' rebuilds share it
  FaultDetector detector;
};

// The momentum chain: the kinematic filters, the momentum least squares and
// the residual detector, with the fits the law and the residual use.
struct MomentumStages {
  MomentumStages(const ControllerConfig& config, const ArmParams& initial_estimate, Real link1_length);
  void reset(const ArmParams& initial_estimate) noexcept;
  // The fits start again from the initial estimate (at reset, and when the arm changed).
  void restart_fits(const ArmParams& initial_estimate) noexcept;

  KinematicFilter velocity_filter;
  // The applied torque through the same filter as the angle, so that the
  // momentum rows and the residual compare like with like.
  KinematicFilter torque_filter;
  MomentumEstimator momentum;
  ResidualDetector residual;
  Vec4 fitted_p1;  // the last accepted solutions
  Vec3 fitted_p2;
  // Periods left in which, after a restart of the fits, the residual test
  // waits for both joints to be re-fitted.
  std::int64_t refit_wait = 0;
  bool refitted[2] = {true, true};
};

ANMPC_NAMESPACE_END
