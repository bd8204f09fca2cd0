// Latency of the real-time calls, on a stream of data recorded from the paper
// scenario's closed loop (not constant inputs the optimiser could fold away).
//
//   bench_latency [--calls N] [--window W] [--stride S] [--mode-method exact|grid]
//       time N calls (default 1e6, after 2e4 warm-up) of every component;
//       print p50 / p99 / p99.9 / max in ns as a table, then as one JSON line
//   bench_latency --only COMPONENT --calls N [--window W] [--stride S] [--mode-method M]
//       run exactly N calls of one component, untimed, for
//       `valgrind --tool=callgrind` (bench/callgrind.sh takes the difference of
//       two N, which cancels the recording and set-up)
//
// Components: loop (one closed-loop period: trajectory, controller, plant),
// controller, plant (and physical_plant, physical_plant_effects: the plant
// with no effect and with all of them), differentiator, reference, law, estimator1, estimator2,
// mode_filter, detector, supervisor; and the momentum chain's controller_momentum
// and loop_momentum, on a stream recorded from its own closed loop; the
// Panda's serial_arm_rows_panda (one period's rows) and serial_chain_panda
// (the n-joint chain's update, on its own recorded loop). --window
// sets the mode filters' N, --stride their mode_stride, --mode-method their
// method (default: the config's). Each controller
// component reports how many of its calls ran in ANMPC mode: a benchmark of
// SAFE_STOP returns would time nothing.
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "anmpc/paper_loop.hpp"
#include "anmpc/physical_plant.hpp"
#include "anmpc/panda_arm.hpp"
#include "anmpc/serial_arm.hpp"
#include "anmpc/serial_loop.hpp"
#include "anmpc/control_law.hpp"

namespace {

using namespace anmpc;
using Clock = std::chrono::steady_clock;
constexpr long warmup = 20000;
// One cycle of the paper loop: the desired path repeats every 10 s and the
// payload schedule every 30 s, so the recording is replayed end to end.
constexpr long cycle = 30000;

template <class T>
void do_not_optimize(const T& value) {
  asm volatile("" : : "r,m"(value) : "memory");
}

// Everything the stages see, one entry per closed-loop period.
struct Recording {
  std::vector<anmpc::PaperLoop::Inputs> inputs;
  std::vector<Measurement> measurement;
  std::vector<Vec2> torque;
  std::vector<Vec4> state;  // plant state at the start of each period
  std::vector<ArmParams> params;
  std::vector<Vec4> raw_p1;
  std::vector<Vec3> raw_p2;
  std::vector<double> estimate_c1;  // produced raw c1 estimates only
  std::vector<std::int64_t> estimates_produced;

  static std::size_t at(long i) { return static_cast<std::size_t>(i % cycle); }
};

ControllerConfig make_config(int window, int stride, const char* method) {
  ControllerConfig config;
  if (method) config.paper.mode_filter.method = std::strcmp(method, "grid") == 0 ? ModeMethod::grid : ModeMethod::exact;
  config.paper.mode_filter.window = window;
  config.paper.mode_filter.stride = stride;
  config.paper.mode_filter.min_fill = std::min(config.paper.mode_filter.min_fill, window);
  return config;
}

// Calls per mode of the controller components, filled while they run.
std::deque<std::pair<std::string, std::array<long, 3>>> mode_counts;  // stable references

std::array<long, 3>& modes_of(const std::string& name) {
  mode_counts.push_back({name, {0, 0, 0}});
  return mode_counts.back().second;
}

Recording record(const ControllerConfig& config) {
  anmpc::PaperLoop loop;
  loop.controller = Controller(config, ArmParams::nominal());
  Recording r;
  std::int64_t produced = 0;
  for (long k = 0; k < cycle; ++k) {
    const auto in = loop.inputs();
    const Vec2 tau = loop.controller.step(in.t, in.theta, in.desired, in.ahead);
    const StepInfo& info = loop.controller.info();
    const bool ok1 = info.status_p1 == EstimateStatus::ok;
    const bool ok2 = info.status_p2 == EstimateStatus::ok;
    if (ok1) r.estimate_c1.push_back(info.raw_p1(0));
    produced += ok1 && ok2;
    r.inputs.push_back(in);
    r.measurement.push_back(loop.controller.measurement());
    r.torque.push_back(tau);
    r.state.push_back(loop.plant.state());
    r.params.push_back(loop.plant.params());
    r.raw_p1.push_back(info.raw_p1);
    r.raw_p2.push_back(info.raw_p2);
    r.estimates_produced.push_back(produced);
    loop.advance(tau);
  }
  return r;
}

struct Stats {
  double p50, p99, p999, max;
};

// Runs call(i) for i in [0, calls); with timing, returns the percentiles of
// the calls after the warm-up.
Stats run(long calls, bool timed, const std::function<void(long)>& call) {
  std::vector<double> ns;
  if (timed) ns.reserve(static_cast<std::size_t>(calls));
  for (long i = 0; i < calls; ++i) {
    if (!timed) {
      call(i);
      continue;
    }
    const auto t0 = Clock::now();
    call(i);
    const auto t1 = Clock::now();
    if (i >= warmup) ns.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count());
  }
  if (ns.empty()) return {0, 0, 0, 0};
  std::sort(ns.begin(), ns.end());
  auto at = [&](double q) { return ns[static_cast<std::size_t>(q * static_cast<double>(ns.size() - 1))]; };
  return {at(0.5), at(0.99), at(0.999), ns.back()};
}

using Component = std::function<std::function<void(long)>()>;

// One joint's estimator: its regressor row, the push and the window solve.
template <int N, class Regressor>
std::function<void(long)> estimator_calls(const Recording& r, const ControllerConfig& config,
                                          Regressor regressor, int joint) {
  auto e = std::make_shared<WindowEstimator<N>>(config.paper.tau_min, config.paper.cond_max);
  return [&r, e, regressor, joint](long i) {
    const auto& m = r.measurement[r.at(i)];
    e->push(regressor(ElbowAngle(m.theta(1)), m.velocity, m.acceleration), r.torque[r.at(i)](joint));
    typename WindowEstimator<N>::Vector p;
    do_not_optimize(e->solve(p));
    do_not_optimize(p);
  };
}

Component loop_component(const ControllerConfig& config, const std::string& name) {
  return [config, name] {
    auto loop = std::make_shared<anmpc::PaperLoop>();
    loop->controller = Controller(config, ArmParams::nominal());
    auto& modes = modes_of(name);
    return std::function<void(long)>([loop, &modes](long) {
      do_not_optimize(loop->step());
      ++modes[static_cast<std::size_t>(loop->controller.mode())];
    });
  };
}

Component controller_component(const Recording& r, const ControllerConfig& config,
                               const std::string& name) {
  return [&r, config, name] {
    auto c = std::make_shared<Controller>(config, ArmParams::nominal());
    auto& modes = modes_of(name);
    return std::function<void(long)>([&r, c, &modes](long i) {
      // A fresh start at each pass reproduces the recorded closed loop exactly:
      // a controller carried over would pair its own torques with motion that
      // other torques produced, and rightly call that a fault.
      if (i > 0 && r.at(i) == 0) c->reset();
      const auto& in = r.inputs[r.at(i)];
      do_not_optimize(c->step(in.t, in.theta, in.desired, in.ahead));
      ++modes[static_cast<std::size_t>(c->mode())];
    });
  };
}

// One plant period from the recorded stream; each call restarts from the
// recorded state (an open-loop replay would drift).
template <class P, class... Effects>
Component plant_component(const Recording& r, Effects... effects) {
  return [&r, effects...] {
    auto p = std::make_shared<P>(ArmParams::nominal(), 1e-3, 4, effects...);
    return std::function<void(long)>([&r, p](long i) {
      const std::size_t k = r.at(i);
      if (!(r.params[k] == p->params())) p->set_params(r.params[k]);
      p->reset(r.state[k]);
      do_not_optimize(p->step(r.torque[k]));
    });
  };
}

// A real arm's effects, all on (the top of scenarios' realistic ranges).
PlantEffects every_effect() {
  PlantEffects e;
  e.coulomb = Vec2(0.2, 0.2);
  e.armature = Vec2(0.02, 0.02);
  e.gravity = Vec2(0.12, 0.03);
  e.gravity_direction = 0.5;
  e.actuator_lag = 0.003;
  e.torque_delay = 1;
  e.torque_noise = 0.02;
  return e;
}

// The preset without Coulomb friction in its model, the paper's terms only:
// what the real arm's terms cost a step (docs/performance.md).
ControllerConfig frictionless_momentum_config() {
  ControllerConfig config = momentum_chain_config();
  config.momentum.coulomb_sd = 0.0;
  return config;
}

// One period's rows of the 7-joint arm: momentum, gravity and dT/dq (momentum_rows).
Component serial_arm_rows_component() {
  return [] {
    auto arm = std::make_shared<SerialArm<7>>(panda::arm());
    auto rows = std::make_shared<std::array<SerialArm<7>::Regressor, 3>>();
    return std::function<void(long)>([arm, rows](long i) {
      const SerialArm<7>::Vector q = SerialArm<7>::Vector::LinSpaced(-1.0, 1.0) * std::sin(1e-3 * static_cast<double>(i));
      const SerialArm<7>::Vector v = SerialArm<7>::Vector::LinSpaced(0.5, -0.5);
      auto& [momentum, gravity, gradient] = *rows;
      arm->momentum_rows(q, v, momentum, gravity, gradient);
      do_not_optimize(momentum.sum() + gravity.sum() + gradient.sum());
    });
  };
}

// The Panda's chain (SerialChain<7>, its defaults) on a stream recorded from
// its own closed loop: 30 s of a path about the joints' middle, an actuator
// lag of 2 ms and a period of delay (known to the chain, whose law predicts
// through them: three forward-dynamics passes a period), a 2^17 encoder,
// 1.5 kg gripped at 10 s and released at 17 s, joint 2 failed at 24 s.
struct SerialRecording {
  std::vector<panda::Arm::Vector> reading, desired, ahead;
};

SerialChainConfig panda_chain_config() {
  SerialChainConfig config;
  config.actuator_lag = 0.002;
  config.torque_delay = 1;
  return config;
}

SerialRecording record_panda_chain() {
  const SerialChainConfig config = panda_chain_config();
  SerialPlant<7>::Effects effects;
  effects.actuator_lag = config.actuator_lag;
  effects.torque_delay = config.torque_delay;
  effects.torque_limit = panda::torque_limit();
  const panda::Arm arm = panda::arm();
  SerialPlant<7> plant(arm, panda::parameters(), config.dt, 2, effects);
  const panda::Arm::Vector middle = 0.5 * (panda::lower_limit() + panda::upper_limit());
  const panda::Arm::Vector frequency = panda::Arm::Vector::LinSpaced(0.15, 0.35);  // Hz
  plant.reset(middle, panda::Arm::Vector::Zero());
  SerialChain<7> chain(arm, panda::parameters(), panda::torque_limit(), config);
  panda::Arm::Parameters gripped = panda::parameters();
  gripped(60) += 1.5;
  gripped(63) += 1.5 * 0.05;  // 5 cm out along the last link's z axis
  gripped(64) += 1.5 * 0.0025;
  gripped(66) += 1.5 * 0.0025;
  panda::Arm::Vector failed = panda::Arm::Vector::Ones();
  failed(1) = 0.0;
  const auto path = [&](double t) {
    return panda::Arm::Vector(middle + 0.3 * (two_pi * t * frequency).array().sin().matrix());
  };
  SerialRecording r;
  panda::Arm::Vector reading;
  for (long k = 0; k < cycle; ++k) {
    if (k == 10000) plant.set_parameters(gripped);
    if (k == 17000) plant.set_parameters(panda::parameters());
    if (k == 24000) plant.set_fault_gains(failed);
    const double t = static_cast<double>(k) * config.dt;
    for (int j = 0; j < panda::joints; ++j) reading(j) = encoder_reading(plant.position()(j), 131072.0);
    r.reading.push_back(reading);
    r.desired.push_back(path(t));
    r.ahead.push_back(path(t + config.horizon_time()));
    plant.step(chain.update(r.reading.back(), r.desired.back(), r.ahead.back()));
  }
  return r;
}

// What the replayed chain's calls were doing, filled while they run: testing
// for faults and changes (no flag), waiting (learning the noise, refilling
// or measuring a change), or flagged.
std::array<long, 3> serial_chain_states{0, 0, 0};

Component serial_chain_component(const SerialRecording& r) {
  return [&r] {
    auto chain = std::make_shared<SerialChain<7>>(panda::arm(), panda::parameters(), panda::torque_limit(),
                                                  panda_chain_config());
    return std::function<void(long)>([&r, chain](long i) {
      const std::size_t k = static_cast<std::size_t>(i % cycle);
      if (i > 0 && k == 0) chain->reset();  // as the controller components: the recorded loop exactly
      do_not_optimize(chain->update(r.reading[k], r.desired[k], r.ahead[k]));
      const SerialVerdict<7>& v = chain->verdict();
      const bool flagged = std::any_of(v.fault.begin(), v.fault.end(), [](FaultKind f) { return f != FaultKind::none; });
      ++serial_chain_states[flagged ? 2 : (v.waiting ? 1 : 0)];
    });
  };
}

// Each entry builds fresh state and returns the per-call function over the recording.
std::vector<std::pair<std::string, Component>> components(const Recording& r, const ControllerConfig& config,
                                                          const Recording& momentum, const SerialRecording& panda) {
  return {
      {"clock overhead", [] { return [](long) {}; }},
      {"loop", loop_component(config, "loop")},
      {"controller", controller_component(r, config, "controller")},
      {"loop_momentum", loop_component(momentum_chain_config(), "loop_momentum")},
      {"controller_momentum", controller_component(momentum, momentum_chain_config(), "controller_momentum")},
      {"controller_momentum_frictionless",
       controller_component(momentum, frictionless_momentum_config(), "controller_momentum_frictionless")},
      {"serial_arm_rows_panda", serial_arm_rows_component()},
      {"serial_chain_panda", serial_chain_component(panda)},
      {"plant", plant_component<Plant>(r)},
      {"physical_plant", plant_component<PhysicalPlant>(r)},
      {"physical_plant_effects", plant_component<PhysicalPlant>(r, every_effect())},
      {"differentiator", [&r] {
         auto d = std::make_shared<BackwardDifferentiator>(1e-3);
         return [&r, d](long i) { do_not_optimize(d->update(r.inputs[r.at(i)].theta)); };
       }},
      {"reference", [&r, config] {
         return [&r, config](long i) {
           const auto& in = r.inputs[r.at(i)];
           Vec2 reference;
           for (int j = 0; j < 2; ++j) {
             const double e = in.desired(j) - in.theta(j);
             const double tc = time_coefficient(config.sigmoid, e, config.t_min(j), config.t_max(j), config.beta(j));
             reference(j) = reference_point(in.ahead(j), e, tc, config.horizon_time());
           }
           do_not_optimize(reference);
         };
       }},
      {"law", [&r] {
         return [&r](long i) {
           const auto& m = r.measurement[r.at(i)];
           const Vec2& reference = r.inputs[r.at(i)].ahead;
           do_not_optimize(predictive_torque(ArmParams::nominal(), m, ElbowAngle(m.theta(1)), reference, 0.01));
         };
       }},
      {"estimator1", [&r, config] { return estimator_calls<4>(r, config, regressor_joint1, 0); }},
      {"estimator2", [&r, config] { return estimator_calls<3>(r, config, regressor_joint2, 1); }},
      {"mode_filter", [&r, config] {
         auto f = std::make_shared<ModeFilter>(config.paper.mode_filter, 0.0711);
         auto scratch = std::make_shared<std::vector<double>>(static_cast<std::size_t>(config.paper.mode_filter.window));
         return [&r, f, scratch](long i) {
           f->push(r.estimate_c1[static_cast<std::size_t>(i) % r.estimate_c1.size()], scratch->data());
           do_not_optimize(f->value());
         };
       }},
      {"detector", [&r, config] {
         auto d = std::make_shared<FaultDetector>(config.paper.v_threshold, config.paper.confirm_steps);
         return [&r, d](long i) {
           d->update(r.raw_p1[r.at(i)], r.raw_p2[r.at(i)]);
           do_not_optimize(d->v());
         };
       }},
      {"supervisor", [&r, config] {
         auto s = std::make_shared<Supervisor>(config, config.paper.mode_filter.min_fill);  // the paper chain's
         return [&r, s](long i) {
           if (i > 0 && r.at(i) == 0) s->reset();
           const auto& in = r.inputs[r.at(i)];
           do_not_optimize(s->update(in.t, in.desired - in.theta, r.measurement[r.at(i)].velocity,
                                     false, false, r.estimates_produced[r.at(i)]));
         };
       }},
  };
}

}  // namespace

int main(int argc, char** argv) {
  long calls = 1000000;
  int window = 200;
  int stride = 1;
  const char* only = nullptr;
  const char* method = nullptr;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (std::strcmp(argv[i], "--calls") == 0) {
      calls = std::atol(argv[i + 1]);
    } else if (std::strcmp(argv[i], "--window") == 0) {
      window = std::atoi(argv[i + 1]);
    } else if (std::strcmp(argv[i], "--stride") == 0) {
      stride = std::atoi(argv[i + 1]);
    } else if (std::strcmp(argv[i], "--mode-method") == 0 &&
               (std::strcmp(argv[i + 1], "exact") == 0 || std::strcmp(argv[i + 1], "grid") == 0)) {
      method = argv[i + 1];
    } else if (std::strcmp(argv[i], "--only") == 0) {
      only = argv[i + 1];
    } else {
      std::fprintf(stderr, "unknown option %s\n", argv[i]);
      return 2;
    }
  }
  if (calls < 1 || window < 1 || stride < 1 || stride > window) {
    std::fprintf(stderr, "--calls, --window must be >= 1 and --stride in [1, window]\n");
    return 2;
  }
  const long total = only ? calls : calls + warmup;
  const ControllerConfig config = make_config(window, stride, method);
  const Recording recording = record(config);
  const Recording momentum = record(momentum_chain_config());
  const SerialRecording panda_recording = record_panda_chain();
  const auto list = components(recording, config, momentum, panda_recording);

  if (only) {
    for (const auto& [name, make] : list) {
      if (name == only) {
        run(calls, false, make());
        return 0;
      }
    }
    std::fprintf(stderr, "unknown component '%s'\n", only);
    return 2;
  }

  const char* method_name = mode_method_names[static_cast<int>(config.paper.mode_filter.method)];
  std::printf("%-16s %9s %9s %9s %9s   (ns per call, %ld calls, window %d, stride %d, mode filter %s)\n",
              "component", "p50", "p99", "p99.9", "max", calls, window, stride, method_name);
  std::string json = "{\"calls\": " + std::to_string(calls) + ", \"window\": " + std::to_string(window) +
                     ", \"stride\": " + std::to_string(stride) + ", \"mode_method\": \"" + method_name + "\"" +
                     ", \"sizeof_controller\": " + std::to_string(sizeof(Controller)) + ", \"ns\": {";
  bool first = true;
  for (const auto& [name, make] : list) {
    const Stats s = run(total, true, make());
    std::printf("%-16s %9.0f %9.0f %9.0f %9.0f\n", name.c_str(), s.p50, s.p99, s.p999, s.max);
    char entry[256];
    std::snprintf(entry, sizeof entry, "%s\"%s\": {\"p50\": %.0f, \"p99\": %.0f, \"p999\": %.0f, \"max\": %.0f}",
                  first ? "" : ", ", name.c_str(), s.p50, s.p99, s.p999, s.max);
    json += entry;
    first = false;
  }
  for (const auto& [name, modes] : mode_counts) {
    std::printf("%s: %ld calls in ANMPC, %ld in EXCITATION, %ld in SAFE_STOP\n", name.c_str(), modes[0],
                modes[1], modes[2]);
  }
  std::printf("serial_chain_panda: %ld calls testing, %ld waiting, %ld with a joint flagged\n",
              serial_chain_states[0], serial_chain_states[1], serial_chain_states[2]);
  std::printf("sizeof(Controller) = %zu bytes, plus the mode filters' buffers on the heap (window %d)\n",
              sizeof(Controller), window);
  std::printf("%s}}\n", json.c_str());
  return 0;
}
