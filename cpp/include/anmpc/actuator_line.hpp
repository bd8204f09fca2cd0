// What stands between a simulated arm's command and its joints (docs/design.md
// §1, "A real arm's effects"): a delay of whole periods, Gaussian torque
// noise drawn per period and held, the actuators' torque limit and their
// gains (a fault), then a first-order lag solved exactly over each substep;
// and the stiction rules of Coulomb friction. Shared by PhysicalPlant (the
// two-link arm) and SerialPlant (any serial arm). Host builds only.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include <Eigen/Core>

#include "anmpc/encoder.hpp"
#include "anmpc/precision.hpp"

ANMPC_NAMESPACE_BEGIN

template <int N>
class ActuatorLine {
 public:
  using Vector = Eigen::Matrix<Real, N, 1>;
  static constexpr int max_delay = 64;  // periods

  // The torque at the joints over one substep under a held input: at RK4's
  // stage times (its start, middle and end), and its integral over the substep.
  struct Substep {
    Vector start, middle, end, integral;
  };

  // `lag` [s] (0: none), `delay` [periods] in [0, max_delay], `noise` [N m],
  // `limit` [N m] per joint (inf: none), `substep` [s]: checked by the plant.
  ActuatorLine(Real lag, int delay, Real noise, const Vector& limit, std::uint64_t seed, Real substep) noexcept
      : lag_(lag), delay_(delay), noise_(noise), limit_(limit), seed_(seed), factors_(factors(lag, substep)) {}

  void reset() noexcept {
    delivered_.setZero();
    std::fill_n(commands_.begin(), delay_ + 1, Vector::Zero());
  }

  // The command of `period` as the actuators take it: the command of period
  // `period - delay`, noisy, limited, times the gains.
  Vector input(const Vector& tau, std::int64_t period, const Vector& gains) noexcept {
    Vector command = tau;
    if (delay_ > 0) {
      const auto slots = static_cast<std::int64_t>(delay_ + 1);
      commands_[static_cast<std::size_t>(period % slots)] = tau;
      command = commands_[static_cast<std::size_t>((period + 1) % slots)];
    }
    if (noise_ > 0.0) command += noise_ * noise_draw(period);
    command = command.cwiseMax(-limit_).cwiseMin(limit_);
    return gains.cwiseProduct(command);
  }

  // The lag is linear under the held input, so it is solved exactly,
  // d(s) = u + (d0 - u) e^(-s / lag), at RK4's stage times: an explicit step
  // would be unstable for a lag under about h / 2.8, and a real actuator's
  // can be. Advances the lag's state by the substep `h`.
  Substep over(const Vector& input, Real h) noexcept {
    const Vector gap = lag_ > 0.0 ? Vector(delivered_ - input) : Vector::Zero();
    Substep s{input + gap, input + factors_.half * gap, input + factors_.whole * gap,
              h * input + factors_.mean * gap};
    delivered_ = s.end;
    return s;
  }

  // The mean torque at the joints over a period of length `dt` whose
  // substeps' integrals summed to `integral`, under the period's `input`.
  Vector period_mean(const Vector& integral, const Vector& input, Real dt) const noexcept {
    return lag_ > 0.0 ? Vector(integral / dt) : input;
  }

  // The limit and the gains without the delay, noise and lag: the torque a
  // command `tau` would put at the joints at once.
  Vector limited(const Vector& tau, const Vector& gains) const noexcept {
    return gains.cwiseProduct(tau.cwiseMax(-limit_).cwiseMin(limit_));
  }

 private:
  // The lag's decay over half and a whole substep h, and its mean over the
  // substep, (lag / h)(1 - e^(-h / lag)) times h: constants of the plant.
  struct Factors {
    Real half, whole, mean;
  };
  static Factors factors(Real lag, Real h) noexcept {
    if (!(lag > 0.0)) return Factors{0.0, 0.0, 0.0};
    const Real half = std::exp(-0.5 * h / lag);
    return Factors{half, half * half, lag * -std::expm1(-h / lag)};
  }

  // N standard normals for `period`, from pairs of a stream of their own
  // (the counters' top bit, apart from an encoder's): for two joints, one pair.
  Vector noise_draw(std::int64_t period) const noexcept {
    constexpr std::uint64_t plant_stream = std::uint64_t{1} << 63;
    constexpr int pairs = (N + 1) / 2;
    Vector out;
    for (int p = 0; p < pairs; ++p) {
      const auto counter = static_cast<std::uint64_t>(period) * pairs + static_cast<std::uint64_t>(p);
      const Vec2 draw = standard_normal_pair(seed_, counter | plant_stream);
      out(2 * p) = draw(0);
      if (2 * p + 1 < N) out(2 * p + 1) = draw(1);
    }
    return out;
  }

  Real lag_;
  int delay_;
  Real noise_;
  Vector limit_;
  std::uint64_t seed_;
  Factors factors_;
  Vector delivered_ = Vector::Zero();  // the lag's state: the torque at the joints now
  std::array<Vector, max_delay + 1> commands_{};  // the delay line
};

// Coulomb friction's stiction: which joints are held at rest. A joint at
// rest starts held; it breaks away when the torque friction must supply to
// hold it exceeds its friction; a sliding joint whose velocity passes
// through zero comes to rest there.
template <int N>
class Stiction {
 public:
  using Vector = Eigen::Matrix<Real, N, 1>;
  // One evaluation of a plant's dynamics under stiction.
  struct Stage {
    Vector acceleration;
    Vector hold;  // the torque friction must supply to keep a stuck joint at rest
  };

  void reset(const Vector& coulomb, const Vector& velocity) noexcept {
    for (int j = 0; j < N; ++j) stuck_[static_cast<std::size_t>(j)] = coulomb(j) > 0.0 && velocity(j) == 0.0;
  }

  bool stuck(int j) const noexcept { return stuck_[static_cast<std::size_t>(j)]; }
  bool any() const noexcept {
    for (bool s : stuck_) {
      if (s) return true;
    }
    return false;
  }

  // `hold()`: the torques that would hold the stuck joints, in the current
  // stuck set. Twice: a joint that breaks away changes what holds another.
  template <class Hold>
  void unstick_what_slips(const Vector& coulomb, const Hold& hold) noexcept {
    for (int pass = 0; pass < 2 && any(); ++pass) {
      const Vector h = hold();
      for (int j = 0; j < N; ++j) {
        if (stuck(j) && std::fabs(h(j)) > coulomb(j)) stuck_[static_cast<std::size_t>(j)] = false;
      }
    }
  }

  // Over a substep from `before` to `after` (zeroed where a joint stops).
  void stop_where_velocity_crosses_zero(const Vector& coulomb, const Vector& before, Vector& after) noexcept {
    for (int j = 0; j < N; ++j) {
      if (coulomb(j) > 0.0 && before(j) != 0.0 && before(j) * after(j) <= 0.0) {
        after(j) = 0.0;
        stuck_[static_cast<std::size_t>(j)] = true;
      }
    }
  }

 private:
  std::array<bool, N> stuck_{};
};

ANMPC_NAMESPACE_END
