// ElbowShift::at against the trig of theta2 + delta in long double (an
// independent, more precise computation), over angles of many turns and shifts
// up to max_shift: its error must stay within that of std::cos and std::sin
// on exactly given angles plus 1e-16, and a deliberate slip (one Taylor term
// dropped) must fail the same bound.
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include "anmpc/arm_model.hpp"
#include "test_support.hpp"

namespace {

using anmpc::ElbowAngle;
using anmpc::ElbowShift;
using anmpc::Real;

struct Errors {
  long double shifted = 0, library = 0;
};

Errors worst_errors(Real (*sine_of_shift)(Real)) {
  std::mt19937_64 random(12345);
  std::uniform_real_distribution<Real> angle(-20.0, 20.0), shift(-ElbowShift::max_shift, ElbowShift::max_shift);
  Errors worst;
  for (int i = 0; i < 400000; ++i) {
    const Real theta2 = angle(random);
    // Edges and tiny shifts too, where cancellation would show.
    const Real delta = i % 4 == 0 ? ElbowShift::max_shift * (i % 8 == 0 ? 1 : -1) : i % 4 == 1 ? shift(random) * 1e-6 : shift(random);
    const long double exact = static_cast<long double>(theta2) + static_cast<long double>(delta);
    const ElbowAngle from(theta2);
    ElbowAngle shifted = ElbowShift(from).at(delta);
    if (sine_of_shift) {  // the slip: sin(delta) one term short
      const Real d2 = delta * delta;
      const Real sin_d = sine_of_shift(delta);
      const Real versin_d = d2 * (0.5 + d2 * (-1.0 / 24.0 + d2 * (1.0 / 720.0 + d2 * (-1.0 / 40320.0))));
      shifted.sin = from.sin - (from.sin * versin_d - from.cos * sin_d);
    }
    const long double c = std::cos(exact), s = std::sin(exact);
    worst.shifted = std::fmax(worst.shifted, std::fmax(std::fabs(shifted.cos - c), std::fabs(shifted.sin - s)));
    // The library's own error, on an angle it is given exactly.
    const long double c0 = std::cos(static_cast<long double>(theta2)), s0 = std::sin(static_cast<long double>(theta2));
    worst.library = std::fmax(worst.library, std::fmax(std::fabs(from.cos - c0), std::fabs(from.sin - s0)));
  }
  return worst;
}

Real three_terms(Real delta) {
  const Real d2 = delta * delta;
  return delta * (1.0 + d2 * (-1.0 / 6.0 + d2 * (1.0 / 120.0)));
}

}  // namespace

int main() {
  if (std::numeric_limits<long double>::digits <= std::numeric_limits<Real>::digits) {
    std::printf("elbow_shift: skipped (long double is no more precise than Real here)\n");
    return 0;
  }
  const Errors good = worst_errors(nullptr);
  const Errors slip = worst_errors(three_terms);
  const long double bound = good.library + 1e-16L;
  std::printf("elbow_shift: largest error %.3Lg (std::cos/std::sin: %.3Lg); "
              "with sin(delta) one term short: %.3Lg\n", good.shifted, good.library, slip.shifted);
  CHECK(good.shifted <= bound);
  CHECK(slip.shifted > bound);
  return anmpc_test::failures == 0 ? 0 : 1;
}
