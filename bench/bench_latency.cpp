// Latency of the real-time calls on data from the paper scenario's closed loop.
//   bench_latency               time 1e6 calls of each, print p50/p99/p99.9/max (ns) and JSON
//   bench_latency --calls N X   run exactly N calls of X, for callgrind: loop (one closed-loop
//                               period: controller, trajectory and plant) or plant
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "../cpp/tests/paper_loop.hpp"

namespace {

using Clock = std::chrono::steady_clock;

template <class T>
void do_not_optimize(const T& value) {
  asm volatile("" : : "r,m"(value) : "memory");
}

struct Stats {
  double p50, p99, p999, max;
};

Stats percentiles(std::vector<double>& ns) {
  std::sort(ns.begin(), ns.end());
  auto at = [&](double q) { return ns[static_cast<std::size_t>(q * (ns.size() - 1))]; };
  return {at(0.5), at(0.99), at(0.999), ns.back()};
}

// Times the controller and the plant separately inside one closed loop.
void time_both(long calls, Stats& controller, Stats& plant) {
  anmpc_test::PaperLoop loop;
  for (int i = 0; i < 20000; ++i) loop.step();  // warm-up: filters full, caches hot
  std::vector<double> c_ns(static_cast<std::size_t>(calls)), p_ns(static_cast<std::size_t>(calls));
  for (long i = 0; i < calls; ++i) {
    const anmpc_test::PaperLoop::Inputs in = loop.inputs();
    const auto t0 = Clock::now();
    const anmpc::Vec2 tau = loop.controller.step(in.t, in.theta, in.desired, in.ahead);
    const auto t1 = Clock::now();
    do_not_optimize(tau);
    loop.advance(tau);
    const auto t2 = Clock::now();
    do_not_optimize(loop.plant.state());
    c_ns[static_cast<std::size_t>(i)] = std::chrono::duration<double, std::nano>(t1 - t0).count();
    p_ns[static_cast<std::size_t>(i)] = std::chrono::duration<double, std::nano>(t2 - t1).count();
  }
  controller = percentiles(c_ns);
  plant = percentiles(p_ns);
}

int run_calls(long calls, const char* what) {
  anmpc_test::PaperLoop loop;
  if (std::strcmp(what, "loop") == 0) {
    for (long i = 0; i < calls; ++i) do_not_optimize(loop.step());
  } else if (std::strcmp(what, "plant") == 0) {
    anmpc::Vec2 tau(0.3, -0.1);
    for (long i = 0; i < calls; ++i) {
      tau = -tau;
      do_not_optimize(loop.plant.step(tau));
    }
  } else {
    std::fprintf(stderr, "unknown component '%s' (loop | plant)\n", what);
    return 2;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 4 && std::strcmp(argv[1], "--calls") == 0) return run_calls(std::atol(argv[2]), argv[3]);
  const long calls = 1000000;
  Stats c{}, p{};
  time_both(calls, c, p);
  std::printf("%-22s %9s %9s %9s %9s\n", "call (ns)", "p50", "p99", "p99.9", "max");
  std::printf("%-22s %9.0f %9.0f %9.0f %9.0f\n", "Controller::step", c.p50, c.p99, c.p999, c.max);
  std::printf("%-22s %9.0f %9.0f %9.0f %9.0f\n", "Plant::step (4 sub)", p.p50, p.p99, p.p999, p.max);
  std::printf("{\"calls\": %ld, \"sizeof_controller\": %zu, \"controller_ns\": {\"p50\": %.0f, \"p99\": %.0f, \"p999\": %.0f, \"max\": %.0f}, "
              "\"plant_ns\": {\"p50\": %.0f, \"p99\": %.0f, \"p999\": %.0f, \"max\": %.0f}}\n",
              calls, sizeof(anmpc::Controller), c.p50, c.p99, c.p999, c.max, p.p50, p.p99, p.p999, p.max);
  return 0;
}
