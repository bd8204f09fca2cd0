// SmallLU against Eigen's PartialPivLU, bit for bit: the determinant's
// magnitude and the solution, on matrices built to stress the pivoting
// (scaled rows as in the regressors, near-singular windows, ties between
// pivot candidates, zero columns, exact singularity).
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>

#include <Eigen/LU>

#include "anmpc/small_lu.hpp"
#include "test_support.hpp"

namespace {

template <class T>
bool same_bits(const T& a, const T& b) {
  return std::memcmp(&a, &b, sizeof(T)) == 0;
}

enum class Kind { uniform, scaled_rows, near_singular, ties, zero_column, singular, integers };
constexpr Kind kinds[] = {Kind::uniform, Kind::scaled_rows, Kind::near_singular, Kind::ties,
                          Kind::zero_column, Kind::singular, Kind::integers};

template <int N>
Eigen::Matrix<double, N, N> make(Kind kind, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_int_distribution<int> small_int(-3, 3);
  std::uniform_int_distribution<int> index(0, N - 1);
  Eigen::Matrix<double, N, N> a;
  for (int i = 0; i < N; ++i) {
    for (int j = 0; j < N; ++j) a(i, j) = kind == Kind::integers ? small_int(rng) : u(rng);
  }
  switch (kind) {
    case Kind::scaled_rows:  // accelerations, velocities and their products: decades apart
      for (int j = 0; j < N; ++j) a.col(j) *= std::pow(10.0, 6.0 * u(rng));
      break;
    case Kind::near_singular:  // one row almost a combination of two others
      a.row(index(rng)) = 0.3 * a.row(0) - 1.7 * a.row(N - 1) + 1e-12 * a.row(1);
      break;
    case Kind::ties:  // equal |entries| in a pivot column
      for (int i = 1; i < N; ++i) a(i, 0) = (i % 2 ? -1.0 : 1.0) * a(0, 0);
      a(N - 1, 1) = -a(1, 1);
      break;
    case Kind::zero_column:
      a.col(index(rng)).setZero();
      break;
    case Kind::singular:
      a.row(N - 1) = a.row(0);
      break;
    case Kind::uniform:
    case Kind::integers:
      break;
  }
  return a;
}

template <int N>
void compare(int trials) {
  std::mt19937_64 rng(20261216 + N);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int mismatches = 0;
  for (const Kind kind : kinds) {
    for (int t = 0; t < trials; ++t) {
      const Eigen::Matrix<double, N, N> a = make<N>(kind, rng);
      Eigen::Matrix<double, N, 1> b;
      for (int i = 0; i < N; ++i) b(i) = u(rng);
      const Eigen::PartialPivLU<Eigen::Matrix<double, N, N>> eigen(a);
      const anmpc::SmallLU<N> small(a);
      const double det = std::fabs(eigen.determinant());
      const Eigen::Matrix<double, N, 1> x = eigen.solve(b);
      const Eigen::Matrix<double, N, 1> y = small.solve(b);
      bool same = same_bits(det, small.abs_determinant());
      for (int i = 0; i < N; ++i) same = same && same_bits(x(i), y(i));
      if (!same) ++mismatches;
    }
  }
  if (mismatches) std::printf("N = %d: %d of %d solves differ from Eigen's\n", N, mismatches, 7 * trials);
  CHECK(mismatches == 0);
}

}  // namespace

int main() {
  compare<3>(20000);
  compare<4>(20000);
  // The solution itself, not only agreement: A x = b to rounding on a well-posed system.
  Eigen::Matrix4d a;
  a << 4, 1, 0, 2, 1, 5, 1, 0, 0, 1, 6, 1, 2, 0, 1, 7;
  const Eigen::Vector4d x(1.0, -2.0, 0.5, 3.0);
  const Eigen::Vector4d solved = anmpc::SmallLU<4>(a).solve(a * x);
  CHECK((solved - x).cwiseAbs().maxCoeff() < 1e-14);
  CHECK(std::fabs(anmpc::SmallLU<4>(a).abs_determinant() - std::fabs(a.determinant())) < 1e-10);
  if (anmpc_test::failures == 0) std::printf("small_lu: all checks passed\n");
  return anmpc_test::failures == 0 ? 0 : 1;
}
