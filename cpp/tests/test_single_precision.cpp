// Whether the controller works in single precision, measured closed loop: each
// chain's controller compiled with Real = float against the same controller in
// double, on the paper scenario and its variants (a partial fault, a fault on
// joint 1, encoders), with the arm, its sensor and the desired path in double.
// Prints a table (the README quotes it) and checks the momentum chain: in
// single precision it must flag the faulted joint, and only it, after the
// fault, stop or compensate as in double, and track and estimate about as
// well; and on 40 seeded variants flag as the double controller does.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

#include "anmpc/encoder.hpp"
#include "anmpc/plant.hpp"
#include "anmpc/trajectory.hpp"
#include "chain_controller.hpp"
#include "test_support.hpp"

namespace {

using namespace anmpc;
using anmpc_test::Chain;
using anmpc_test::ChainController;
using anmpc_test::StepReport;

constexpr long steps = 30000, payload_on = 10000, payload_off = 20000;
// After a payload switch the momentum chain restarts its fits and the law
// runs on the initial estimate: a transient of about 1e-2 rad whose size
// round-off in float moves by tens of per cent, kept apart from steady tracking.
constexpr long switch_transient = 1000;

struct Case {
  const char* name;
  int fault_joint;        // 0 or 1
  double fault_gain;      // what the joint delivers after the fault
  double counts_per_rev;  // 0: an ideal sensor
  double noise_std;
  long fault_at = 25000;  // the fault's period
  bool payload = true;    // the 1 kg payload over 10-20 s
};

struct Outcome {
  long flag_step = -1;           // the first step with a flag
  bool flagged[2] = {false, false};  // which joints are flagged at the end
  int final_mode = 0;
  double tracking_rms = 0.0;     // rad, both joints, over [1 s, fault) without the second after a payload switch
  double switch_peak = 0.0;      // rad, the largest error in the second after a payload switch
  double law_error = 0.0;        // median over [5, 10) and [15, 20) s of the law's largest relative parameter error
  double raw_error = NAN;        // the largest, over the 7 raw parameters, of the median relative error before the payload
};

double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

Outcome run(ChainController& controller, const Case& c) {
  Plant plant(ArmParams::nominal(), 1e-3, 4);
  const CosineTrajectory desired(Vec2(0.5, 0.4), Vec2(0.5, 0.7), Vec2(0, 0));
  Vec4 start;
  start << desired.at(0.0), 0.0, 0.0;
  plant.reset(start);
  Encoder encoder(EncoderConfig{c.counts_per_rev, c.noise_std, 0, 1});
  Outcome out;
  double squared_error = 0.0;
  long tracked = 0;
  std::vector<double> law_errors, raw_errors[7];
  for (long k = 0; k < steps; ++k) {
    if (c.payload && k == payload_on) plant.set_params(ArmParams::payload());
    if (c.payload && k == payload_off) plant.set_params(ArmParams::nominal());
    if (k == c.fault_at) {
      Vec2 gains = Vec2::Ones();
      gains(c.fault_joint) = c.fault_gain;
      plant.set_fault_gains(gains);
    }
    const double t = static_cast<double>(k) * 1e-3;
    const Vec2 theta = encoder.read(k, plant.state().head<2>());
    const Vec2 d = desired.at(t), ahead = desired.at(t + controller.horizon_time());
    const StepReport r = controller.step(t, theta.data(), d.data(), ahead.data());
    if (out.flag_step < 0 && (r.fault[0] || r.fault[1])) out.flag_step = k;
    out.flagged[0] = r.fault[0];
    out.flagged[1] = r.fault[1];
    out.final_mode = r.mode;
    const bool after_switch = c.payload && ((k >= payload_on && k < payload_on + switch_transient) ||
                                            (k >= payload_off && k < payload_off + switch_transient));
    const Vec2 error = d - plant.state().head<2>();
    if (after_switch && k < c.fault_at) {
      out.switch_peak = std::max(out.switch_peak, error.cwiseAbs().maxCoeff());
    } else if (k >= 1000 && k < c.fault_at) {
      squared_error += error.squaredNorm();
      ++tracked;
    }
    const ArmParams truth =
        c.payload && k >= payload_on && k < payload_off ? ArmParams::payload() : ArmParams::nominal();
    const double true_p[5] = {truth.c1, truth.c2, truth.c3, truth.mu1, truth.mu2};
    if ((k >= 5000 && k < payload_on) || (k >= 15000 && k < payload_off)) {
      double worst = 0.0;
      for (int i = 0; i < 5; ++i) worst = std::max(worst, std::fabs(r.estimate[i] / true_p[i] - 1.0));
      law_errors.push_back(worst);
    }
    if (k < payload_on) {
      const double true_p1[4] = {truth.c1, truth.c2, truth.c3, truth.mu1};
      const double true_p2[3] = {truth.c2, truth.c3, truth.mu2};
      for (int i = 0; i < 4 && r.raw_p1_ok; ++i) raw_errors[i].push_back(std::fabs(r.raw_p1[i] / true_p1[i] - 1.0));
      for (int i = 0; i < 3 && r.raw_p2_ok; ++i) raw_errors[4 + i].push_back(std::fabs(r.raw_p2[i] / true_p2[i] - 1.0));
    }
    Vec2 torque(r.torque[0], r.torque[1]);
    plant.step(torque);
  }
  out.tracking_rms = std::sqrt(squared_error / static_cast<double>(2 * tracked));
  out.law_error = median(law_errors);
  // NaN where no estimate was accepted (a chain stopped early).
  for (auto& e : raw_errors) out.raw_error = e.empty() ? NAN : std::max(std::isnan(out.raw_error) ? 0.0 : out.raw_error, median(e));
  return out;
}

std::unique_ptr<ChainController> make(Chain chain, bool single) {
  if (single) return anmpc_test::make_single_precision_controller(chain);
  return std::make_unique<anmpc_test::PrecisionController>(chain);
}

const char* chain_name(Chain chain) {
  switch (chain) {
    case Chain::paper_exact: return "paper";
    case Chain::paper_grid: return "paper, grid";
    case Chain::momentum: return "momentum";
  }
  return "";
}

void print(const char* chain, const Case& c, const char* precision, const Outcome& o) {
  std::printf("| %s | %s | %s | %.3f | %s%s | %s | %.2g | %.2g | %.2g | %.2g |\n", chain, c.name, precision,
              o.flag_step >= 0 ? 1e-3 * static_cast<double>(o.flag_step) : NAN, o.flagged[0] ? "1" : "",
              o.flagged[1] ? "2" : "", mode_names[o.final_mode], o.tracking_rms, o.switch_peak, o.law_error,
              o.raw_error);
}

// Seeded variants of the paper scenario for the momentum chain: the fault's
// joint, size (total, or a gain up to 0.5) and time, the encoder, the payload
// on or off. Single against double: the same joints flagged and the same final
// mode in every variant, the flag times within 10 ms in all but two (a partial
// fault's flag waits for its residual to grow, and round-off moves that).
void compare_variants() {
  constexpr int variants = 40;
  std::mt19937 random(2026);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double encoders[] = {0.0, 65536.0, 262144.0};
  int agree = 0, close = 0;
  long worst_shift = 0;
  for (int i = 0; i < variants; ++i) {
    const Case c{"variant", static_cast<int>(random() % 2), unit(random) < 0.5 ? 0.0 : 0.5 * unit(random),
                 encoders[random() % 3], 0.0, 24000 + static_cast<long>(2000 * unit(random)),
                 random() % 2 == 0};
    const Outcome d = run(*make(Chain::momentum, false), c);
    const Outcome f = run(*make(Chain::momentum, true), c);
    const bool same = d.flagged[0] == f.flagged[0] && d.flagged[1] == f.flagged[1] && d.final_mode == f.final_mode &&
                      (d.flag_step < c.fault_at) == (f.flag_step < c.fault_at);
    agree += same;
    const long shift = d.flag_step >= 0 && f.flag_step >= 0 ? std::labs(f.flag_step - d.flag_step) : 0;
    close += shift <= 10;
    worst_shift = std::max(worst_shift, shift);
    if (!same || shift > 10) {
      std::printf("variant %d (joint %d, h %.2f, counts %.0f, fault at step %ld, payload %d): double flagged %d%d "
                  "at step %ld, single %d%d at %ld\n", i, c.fault_joint + 1, c.fault_gain, c.counts_per_rev,
                  c.fault_at, c.payload, d.flagged[0], d.flagged[1], d.flag_step, f.flagged[0], f.flagged[1],
                  f.flag_step);
    }
  }
  std::printf("momentum chain, %d seeded variants: single and double flag the same joints and end in the same mode "
              "in %d; their flag times are within 10 ms in %d (at most %ld ms apart)\n", variants, agree, close,
              worst_shift);
  CHECK(agree == variants);
  CHECK(close >= variants - 2);
}

}  // namespace

int main() {
  const Case cases[] = {
      {"ideal, total fault on joint 2", 1, 0.0, 0.0, 0.0},
      {"ideal, fault on joint 1", 0, 0.0, 0.0, 0.0},
      {"ideal, joint 2 at h = 0.5", 1, 0.5, 0.0, 0.0},
      {"2^16 counts/rev", 1, 0.0, 65536.0, 0.0},
      {"2^16 counts/rev, h = 0.5", 1, 0.5, 65536.0, 0.0},
      {"noise 1e-6 rad", 1, 0.0, 0.0, 1e-6},
  };
  std::printf("| chain | case | precision | first flag [s] (fault at 25) | flagged | final mode | tracking RMS, steady [rad] "
              "| peak error after a payload switch [rad] | law's parameter error | raw estimates' error |\n"
              "|---|---|---|---:|---|---|---:|---:|---:|---:|\n");
  for (const Chain chain : {Chain::momentum, Chain::paper_grid, Chain::paper_exact}) {
    for (const Case& c : cases) {
      const Outcome reference = run(*make(chain, false), c);
      const Outcome single = run(*make(chain, true), c);
      print(chain_name(chain), c, "double", reference);
      print(chain_name(chain), c, "single", single);
      if (chain != Chain::momentum) continue;
      // The momentum chain in single precision behaves as in double.
      CHECK(single.flag_step >= c.fault_at);
      CHECK(single.flagged[c.fault_joint] && !single.flagged[1 - c.fault_joint]);
      CHECK(single.final_mode == reference.final_mode);
      CHECK(single.flag_step - c.fault_at <= std::max(2 * (reference.flag_step - c.fault_at), 50L));
      CHECK(single.tracking_rms <= 1.5 * reference.tracking_rms);
      CHECK(single.switch_peak <= 3.0 * reference.switch_peak);
      CHECK(single.law_error <= 1.5 * reference.law_error + 0.01);
    }
  }
  compare_variants();
  return anmpc_test::failures == 0 ? 0 : 1;
}
