// A controller of either precision behind one interface of doubles, so that a
// double-precision program can close the loop around a single-precision
// controller: the simulated arm, its encoder and the desired path stay in
// double, as the world does around a microcontroller whose FPU has single
// precision only. The part above the precision namespace is the same in both
// builds; the part in it is compiled once per precision (docs/design.md §10).
#pragma once

#include <memory>

#include "anmpc/controller.hpp"

namespace anmpc_test {

enum class Chain { paper_exact, paper_grid, momentum };

// What one step decided, in doubles and ints: nothing of one precision's types.
struct StepReport {
  double torque[2];
  int mode;  // an anmpc::Mode
  bool fault[2];
  double estimate[5];  // c1, c2, c3, mu1, mu2: the law's
  double raw_p1[4];
  double raw_p2[3];
  bool raw_p1_ok, raw_p2_ok;
};

class ChainController {
 public:
  virtual ~ChainController() = default;
  virtual StepReport step(double t, const double theta[2], const double desired[2],
                          const double desired_ahead[2]) noexcept = 0;
  virtual double horizon_time() const noexcept = 0;
};

// Defined in the single-precision build (single_precision_controller.cpp).
std::unique_ptr<ChainController> make_single_precision_controller(Chain chain);

inline namespace ANMPC_PRECISION {

class PrecisionController final : public ChainController {
 public:
  explicit PrecisionController(Chain chain) : controller_(config_of(chain), anmpc::ArmParams::nominal()) {}

  StepReport step(double t, const double theta[2], const double desired[2],
                  const double desired_ahead[2]) noexcept override {
    using anmpc::Real;
    using anmpc::Vec2;
    const Vec2 torque = controller_.step(static_cast<Real>(t), Vec2(Real(theta[0]), Real(theta[1])),
                                         Vec2(Real(desired[0]), Real(desired[1])),
                                         Vec2(Real(desired_ahead[0]), Real(desired_ahead[1])));
    const anmpc::StepInfo& info = controller_.info();
    const anmpc::ArmParams& p = info.estimate;
    StepReport r{{torque(0), torque(1)}, static_cast<int>(info.mode), {info.fault[0], info.fault[1]},
                 {p.c1, p.c2, p.c3, p.mu1, p.mu2}, {}, {}, info.status_p1 == anmpc::EstimateStatus::ok,
                 info.status_p2 == anmpc::EstimateStatus::ok};
    for (int i = 0; i < 4; ++i) r.raw_p1[i] = info.raw_p1(i);
    for (int i = 0; i < 3; ++i) r.raw_p2[i] = info.raw_p2(i);
    return r;
  }

  double horizon_time() const noexcept override { return controller_.config().horizon_time(); }

 private:
  static anmpc::ControllerConfig config_of(Chain chain) {
    if (chain == Chain::momentum) {
      // Like with like: the single-precision build leaves Coulomb friction
      // out of the preset (ANMPC_ARM_TERMS), so the double one does too.
      anmpc::ControllerConfig config = anmpc::momentum_chain_config();
      config.momentum.coulomb_sd = 0.0;
      return config;
    }
    anmpc::ControllerConfig config;
    config.paper.mode_filter.method = chain == Chain::paper_grid ? anmpc::ModeMethod::grid : anmpc::ModeMethod::exact;
    return config;
  }

  anmpc::Controller controller_;
};

}  // namespace ANMPC_PRECISION
}  // namespace anmpc_test
