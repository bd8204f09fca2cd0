// anmpc::all_finite against Eigen's allFinite(), an independent per-entry
// test, on vectors and matrices holding every kind of double at every
// position: zeros of both signs, subnormals, the largest finite values (whose
// sum would overflow, and must not matter), infinities and NaN.
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include <Eigen/Core>

#include "anmpc/types.hpp"
#include "test_support.hpp"

namespace {

using Limits = std::numeric_limits<double>;

const double kinds[] = {0.0, -0.0, 1.0, -3.5e-7, Limits::denorm_min(), -Limits::min(),
                        Limits::max(), -Limits::max(), Limits::infinity(), -Limits::infinity(),
                        Limits::quiet_NaN()};

template <int Rows, int Cols>
int compare(std::mt19937& random) {
  std::uniform_int_distribution<int> pick(0, static_cast<int>(std::size(kinds)) - 1);
  int disagreements = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    Eigen::Matrix<double, Rows, Cols> x;
    // Mostly finite entries, so that both answers occur often.
    for (int i = 0; i < x.size(); ++i) x(i) = trial % 2 ? kinds[pick(random) % 8] : kinds[pick(random)];
    if (anmpc::all_finite(x) != x.allFinite()) ++disagreements;
  }
  return disagreements;
}

}  // namespace

int main() {
  std::mt19937 random(7);
  CHECK((compare<4, 4>(random) == 0));
  CHECK((compare<4, 1>(random) == 0));
  CHECK((compare<3, 3>(random) == 0));
  CHECK((compare<3, 1>(random) == 0));
  CHECK((compare<1, 2>(random) == 0));
  // The largest values, whose plain sum overflows to inf, are still finite.
  CHECK(anmpc::all_finite(Eigen::Vector4d::Constant(Limits::max())));
  CHECK(!anmpc::all_finite(Eigen::Vector4d(1.0, 2.0, Limits::quiet_NaN(), 4.0)));
  std::printf("all_finite: %d failures\n", anmpc_test::failures);
  return anmpc_test::failures == 0 ? 0 : 1;
}
