// docs/design.md §10 from C++: bad input never throws out of step, yields torque 0,
// and latches SAFE_STOP with a reason until reset().
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "anmpc/controller.hpp"
#include "test_support.hpp"

using anmpc::Controller;
using anmpc::Mode;
using anmpc::StopReason;
using anmpc::Vec2;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

void expect_stop(double t2, const Vec2& theta, const Vec2& des, StopReason reason) {
  Controller c(anmpc::ControllerConfig{}, anmpc::ArmParams::nominal());
  c.step(0.0, Vec2(0.1, 0.2), Vec2(0.1, 0.2), Vec2(0.1, 0.2));
  const Vec2 tau = c.step(t2, theta, des, des);
  CHECK(tau.isZero(0.0));
  CHECK(c.mode() == Mode::safe_stop);
  CHECK(c.reason() == reason);
  // Latched: good input afterwards still gives zero torque.
  CHECK(c.step(t2 + 1.0, Vec2(0.1, 0.2), Vec2(0.5, 0.5), Vec2(0.5, 0.5)).isZero(0.0));
  CHECK(c.mode() == Mode::safe_stop);
  c.reset();
  CHECK(c.mode() == Mode::anmpc);
  CHECK(c.reason() == StopReason::none);
}

// The step kind must match the config's differentiation: backward differences
// paired with exact-mode torques would estimate from mismatched samples.
void expect_wrong_step_stops() {
  anmpc::ControllerConfig exact;
  exact.differentiation = anmpc::Differentiation::exact;
  Controller c(exact, anmpc::ArmParams::nominal());
  CHECK(c.step(0.0, Vec2(0.1, 0.2), Vec2(0.3, 0.3), Vec2(0.3, 0.3)).isZero(0.0));
  CHECK(c.mode() == Mode::safe_stop && c.reason() == StopReason::wrong_step);
  CHECK(c.info().reason == StopReason::wrong_step && c.info().status_p1 == anmpc::EstimateStatus::stopped);

  Controller b(anmpc::ControllerConfig{}, anmpc::ArmParams::nominal());
  const anmpc::Measurement m{Vec2(0.1, 0.2), Vec2::Zero(), Vec2::Zero()};
  CHECK(b.step_exact(0.0, m, Vec2(0.3, 0.3), Vec2(0.3, 0.3)).isZero(0.0));
  CHECK(b.mode() == Mode::safe_stop && b.reason() == StopReason::wrong_step);
}

// The exact mode filter accepts any bins and levels in range, whose grid
// (bins^levels cells) would not fit an int: nothing may compute it (UBSan, in
// the debug-sanitize preset; found by the fuzzer).
void expect_wide_exact_filter_builds() {
  anmpc::ControllerConfig wide;
  wide.paper.mode_filter.method = anmpc::ModeMethod::exact;
  wide.paper.mode_filter.bins = 27;
  wide.paper.mode_filter.levels = 7;
  CHECK(!anmpc::check(wide));
  Controller c(wide, anmpc::ArmParams::nominal());
  CHECK(c.mode() == Mode::anmpc);
}

// Both mode filters on windows spanning nearly all the doubles (x - lo
// overflows to inf, and so would the sum of two samples) or only a subnormal
// range (the grid cells' scale overflows): every cell index stays defined
// (UBSan, in the debug-sanitize preset; found by the fuzzer), the grid's
// final cell keeps its samples (ASan), and the mode stays within the samples.
void expect_mode_filters_on_extreme_ranges(anmpc::ModeMethod method) {
  anmpc::ModeFilterConfig config;
  config.method = method;
  std::vector<double> scratch(static_cast<std::size_t>(config.window));
  const double tiny = std::numeric_limits<double>::denorm_min();
  const double extremes[][2] = {{-1.7e308, 1.7e308}, {0.0, 3 * tiny}};
  for (const auto& range : extremes) {
    anmpc::ModeFilter filter(config, 0.0);
    for (int i = 0; i < 3 * config.window; ++i) {
      const double sample = i % 3 == 0 ? range[0] : i % 3 == 1 ? range[1] : 0.5 * range[0] + 0.5 * range[1];
      filter.push(sample, scratch.data());
      CHECK(filter.value() >= range[0] && filter.value() <= range[1]);
    }
  }
}

// Streak counters stop at the largest int (2^31 periods above threshold).
void expect_saturating_count() {
  constexpr int top = std::numeric_limits<int>::max();
  CHECK(anmpc::saturating_increment(top) == top);
  CHECK(anmpc::saturating_increment(top - 1) == top);
  CHECK(anmpc::saturating_increment(0) == 1);
}

}  // namespace

// The lifecycle refuses a bad config or estimate with the rule it breaks and
// keeps a safe state: an inactive controller whose update gives zero torque.
void expect_lifecycle_refusals() {
  Controller c(anmpc::ControllerConfig{}, anmpc::ArmParams::nominal());
  anmpc::ControllerConfig bad;
  bad.horizon = 0;
  const anmpc::Issue refused = c.configure(bad);
  CHECK(refused && std::string(refused.field) == "horizon");
  CHECK(!c.active() && c.reason() == StopReason::inactive);
  CHECK(c.config().horizon == 10);  // the old config kept
  CHECK(c.update(0.0, Vec2(0.1, 0.2), Vec2(0.5, 0.5), Vec2(0.5, 0.5)).isZero(0.0));
  anmpc::ArmParams indefinite = anmpc::ArmParams::nominal();
  indefinite.c3 = 1.0;  // c1 c2 - c2^2 - c3^2 < 0
  const anmpc::Issue estimate = c.activate(indefinite);
  CHECK(estimate && std::string(estimate.field).rfind("initial_estimate", 0) == 0);
  CHECK(!c.active());
  CHECK(!c.activate(anmpc::ArmParams::nominal()) && c.active() && c.mode() == Mode::anmpc);
  CHECK(c.update(0.0, Vec2(0.1, 0.2), Vec2(0.5, 0.5), Vec2(0.5, 0.5)).allFinite());
  CHECK(c.deactivate().isZero(0.0) && c.reason() == StopReason::inactive && !c.active());
  // A model with no length to link 1 is refused at construction, naming it.
  anmpc::ArmModel no_link;
  no_link.link1_length = 0.0;
  bool refused_model = false;
  try {
    Controller(anmpc::ControllerConfig{}, anmpc::ArmParams::nominal(), no_link);
  } catch (const std::invalid_argument& e) {
    refused_model = std::string(e.what()).rfind("link1_length", 0) == 0;
  }
  CHECK(refused_model);
}

int main() {
  expect_lifecycle_refusals();
  expect_wrong_step_stops();
  expect_saturating_count();
  expect_wide_exact_filter_builds();
  expect_mode_filters_on_extreme_ranges(anmpc::ModeMethod::grid);
  expect_mode_filters_on_extreme_ranges(anmpc::ModeMethod::exact);
  const Vec2 ok(0.1, 0.2);
  expect_stop(0.001, Vec2(kNaN, 0.0), ok, StopReason::non_finite_measurement);
  expect_stop(0.001, Vec2(0.0, kInf), ok, StopReason::non_finite_measurement);
  expect_stop(0.001, Vec2(0.0, -2e3), ok, StopReason::angle_out_of_range);
  expect_stop(0.001, ok, Vec2(kNaN, 0.0), StopReason::non_finite_desired);
  expect_stop(0.0, ok, ok, StopReason::time_not_advancing);
  expect_stop(-1.0, ok, ok, StopReason::time_not_advancing);
  expect_stop(kNaN, ok, ok, StopReason::time_not_advancing);
  std::printf("bad_input: %d failures\n", anmpc_test::failures);
  return anmpc_test::failures == 0 ? 0 : 1;
}
