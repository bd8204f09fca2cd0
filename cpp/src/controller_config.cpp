#include "anmpc/controller_config.hpp"

#include <cmath>
#include <sstream>

namespace anmpc {

namespace {

class Checker {
 public:
  // Records the first failed rule only.
  void require(bool ok, const char* field, const char* rule, double got) {
    if (ok || !error_.empty()) return;
    std::ostringstream out;
    out.precision(17);
    out << field << ": " << rule << " (got " << got << ")";
    error_ = out.str();
  }
  void require_pair(bool ok0, bool ok1, const char* field, const char* rule, const Vec2& got) {
    require(ok0, field, rule, got(0));
    require(ok1, field, rule, got(1));
  }
  const std::string& error() const { return error_; }

 private:
  std::string error_;
};

bool finite_positive(double x) { return std::isfinite(x) && x > 0.0; }
bool positive_or_unbounded(double x) { return x > 0.0 && !std::isnan(x); }

}  // namespace

std::string validation_error(const ControllerConfig& c) {
  Checker check;
  check.require(finite_positive(c.dt), "dt", "must be finite and > 0", c.dt);
  check.require(c.horizon >= 1, "horizon", "must be >= 1", c.horizon);
  check.require_pair(std::isfinite(c.t_min(0)) && c.t_min(0) >= 0.0,
                     std::isfinite(c.t_min(1)) && c.t_min(1) >= 0.0, "t_min",
                     "must be finite and >= 0", c.t_min);
  check.require_pair(std::isfinite(c.t_max(0)) && c.t_max(0) >= c.t_min(0),
                     std::isfinite(c.t_max(1)) && c.t_max(1) >= c.t_min(1), "t_max",
                     "must be finite and >= t_min", c.t_max);
  check.require_pair(finite_positive(c.beta(0)), finite_positive(c.beta(1)), "beta",
                     "must be finite and > 0", c.beta);
  check.require(std::isfinite(c.tau_min) && c.tau_min >= 0.0, "tau_min",
                "must be finite and >= 0", c.tau_min);
  check.require(c.cond_max >= 1.0 && !std::isnan(c.cond_max), "cond_max", "must be >= 1",
                c.cond_max);
  const ModeFilterConfig& m = c.mode_filter;
  // The bound keeps a typo from allocating gigabytes (7 filters x 2 x window doubles).
  check.require(m.window >= 1 && m.window <= 1000000, "window", "must be in [1, 1000000]",
                m.window);
  check.require(m.min_fill >= 1 && m.min_fill <= m.window, "min_fill",
                "must be in [1, window]", m.min_fill);
  check.require(m.trim >= 0.0 && m.trim < 0.5, "mode_trim", "must be in [0, 0.5)", m.trim);
  check.require(m.bins >= 1 && m.bins <= 1024, "mode_bins", "must be in [1, 1024]", m.bins);
  check.require(m.levels >= 1 && m.levels <= 16, "mode_levels", "must be in [1, 16]", m.levels);
  check.require(m.stride >= 1 && m.stride <= m.window, "mode_stride", "must be in [1, window]",
                m.stride);
  check.require_pair(finite_positive(c.v_threshold(0)), finite_positive(c.v_threshold(1)),
                     "v_threshold", "must be finite and > 0", c.v_threshold);
  check.require(c.confirm_steps >= 1, "confirm_steps", "must be >= 1", c.confirm_steps);
  check.require(positive_or_unbounded(c.trip_error), "trip_error", "must be > 0 (inf disables)",
                c.trip_error);
  check.require(positive_or_unbounded(c.trip_velocity), "trip_velocity",
                "must be > 0 (inf disables)", c.trip_velocity);
  check.require_pair(std::isfinite(c.excitation_amplitude(0)),
                     std::isfinite(c.excitation_amplitude(1)), "excitation_amplitude",
                     "must be finite", c.excitation_amplitude);
  check.require(std::isfinite(c.excitation_frequency), "excitation_frequency", "must be finite",
                c.excitation_frequency);
  check.require(std::isfinite(c.excitation_duration) && c.excitation_duration >= 0.0,
                "excitation_duration", "must be finite and >= 0", c.excitation_duration);
  check.require_pair(positive_or_unbounded(c.tau_max(0)), positive_or_unbounded(c.tau_max(1)),
                     "tau_max", "must be > 0 (inf for none)", c.tau_max);
  return check.error();
}

}  // namespace anmpc
