// The fits' prior (MomentumConfig::prior) against its closed form on a linear
// toy problem: with rows u_k (unit-scaled as the fit scales them), targets
// t_k and forgetting lambda, the first solve's posterior mean is
//   (sum lambda^k u u^T + L) x = sum lambda^k u t + L x0,
//   L = diag(s2 / sd_i^2),  sd_i = r |x0_i|,
//   s2 = c sum lambda^k (t - u.x0)^2 / sum lambda^k  (c: correlated rows),
// computed here in long double from the rows themselves, apart from the
// fit's Cholesky. A parameter the rows never see stays at the prior's mean;
// one left out of the model is zero, and the others are the plain least
// squares of the rest.
#include <cmath>
#include <cstdio>
#include <random>

#include <Eigen/Dense>

#include "anmpc/momentum_estimator.hpp"
#include "test_support.hpp"

namespace {

using namespace anmpc;
using Fit = ForgettingLeastSquares<3>;
using LMat = Eigen::Matrix<long double, 3, 3>;
using LVec = Eigen::Matrix<long double, 3, 1>;

}  // namespace

int main() {
  const Real lambda = 0.999, correlated = 20.0, relative = 0.2;
  Fit fit(lambda, 1e-12, 0.1, correlated);
  const Fit::Vector truth(0.05, 0.02, 0.04), prior(0.04, 0.025, 0.03);
  fit.set_prior(prior, relative * prior.cwiseAbs());
  std::mt19937_64 random(7);
  std::normal_distribution<Real> noise(0.0, 1e-3), motion(0.0, 1.0);
  LMat a = LMat::Zero();
  LVec b = LVec::Zero();
  long double weight = 0.0, prior_energy = 0.0;
  for (int k = 0; k < 2000; ++k) {
    // The third parameter's column is always zero: the rows never see it.
    const Fit::Row row(motion(random), 0.3 * motion(random), 0.0);
    const Real target = row.dot(truth) + noise(random);
    fit.add(row, target, 0.0);
    const Eigen::Matrix<long double, 1, 3> u = (row / row.norm()).cast<long double>();
    const long double t = target / row.norm();
    a = lambda * a + u.transpose() * u;
    b = lambda * b + u.transpose() * t;
    const long double miss = t - u.dot(prior.cast<long double>());
    prior_energy = lambda * prior_energy + miss * miss;
    weight = lambda * weight + 1.0;
  }
  const long double s2 = correlated * prior_energy / weight;
  LMat posterior = a;
  LVec moment = b;
  for (int i = 0; i < 3; ++i) {
    const long double sd = relative * std::fabs(static_cast<long double>(prior(i)));
    posterior(i, i) += s2 / (sd * sd);
    moment(i) += s2 / (sd * sd) * prior(i);
  }
  const LVec expected = posterior.ldlt().solve(moment);
  Fit::Vector x;
  CHECK(fit.solve(x) == EstimateStatus::ok);
  const Real error = (x.cast<long double>() - expected).cwiseAbs().maxCoeff();
  std::printf("prior fit: (%.6f, %.6f, %.6f), closed form off by %.2e\n", x(0), x(1), x(2), error);
  CHECK(error < 1e-12);
  CHECK(std::fabs(x(2) - prior(2)) < 1e-15);  // unseen: the prior's mean
  // The seen parameters moved from the prior towards the truth.
  CHECK(std::fabs(x(0) - truth(0)) < 0.1 * std::fabs(prior(0) - truth(0)));
  CHECK(std::fabs(x(1) - truth(1)) < 0.5 * std::fabs(prior(1) - truth(1)));
  // Without a prior the unseen parameter leaves the fit unsolvable.
  Fit plain(lambda, 1e-12, 0.1, correlated);
  plain.add(Fit::Row(1.0, 0.5, 0.0), 0.06, 0.0);
  Fit::Vector y;
  CHECK(plain.solve(y) == EstimateStatus::filling);
  // Left out, it no longer does: (x0, x1) solve the first two columns' normal
  // equations, here exactly determined by two rows.
  Fit reduced(1.0, 1e-12, 0.1, 1.0, Fit::Mask{false, false, true});
  reduced.add(Fit::Row(1.0, 0.5, 0.0), 0.06, 0.0);
  reduced.add(Fit::Row(0.2, -1.0, 0.0), 0.01, 0.0);
  CHECK(reduced.solve(y) == EstimateStatus::ok);
  const Eigen::Vector2d two = Eigen::Matrix2d{{1.0, 0.5}, {0.2, -1.0}}.inverse() * Eigen::Vector2d(0.06, 0.01);
  std::printf("left out: (%.6f, %.6f, %.1f), closed form (%.6f, %.6f)\n", y(0), y(1), y(2), two(0), two(1));
  CHECK(std::fabs(y(0) - two(0)) < 1e-12 && std::fabs(y(1) - two(1)) < 1e-12 && y(2) == 0.0);
  return anmpc_test::failures == 0 ? 0 : 1;
}
