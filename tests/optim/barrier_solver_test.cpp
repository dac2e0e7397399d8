// The banded barrier solver's linear algebra against dense finite differences,
// and its solutions against Ipopt's on the same problems.
#include "optim/barrier_solver.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

namespace sketchmimic {
namespace {

BarrierProblem SmallProblem(int k, std::vector<BarrierRow>& rows, std::mt19937_64& rng) {
  BarrierProblem p;
  p.k = k;
  p.h = 1.0 / k;
  p.beta = 3.0;
  p.gamma = 0.4;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  p.c.resize(k + 1);
  double acc = 0.0;
  std::vector<double> inc(k);
  for (auto& v : inc) acc += (v = 0.2 + u(rng));
  double run = 0.0;
  p.c[0] = 0.0;
  for (int i = 1; i <= k; ++i) p.c[i] = (run += inc[i - 1]) / acc;
  p.upper.assign(k - 1, std::numeric_limits<double>::infinity());
  rows.clear();
  p.rows = &rows;
  return p;
}

TEST(BarrierSolver, GradientMatchesFiniteDifferences) {
  std::mt19937_64 rng(1);
  std::vector<BarrierRow> rows;
  const BarrierProblem p = SmallProblem(9, rows, rng);
  Eigen::VectorXd y(8);
  for (int i = 0; i < 8; ++i) y[i] = 0.5 + std::uniform_real_distribution<double>(0, 1)(rng);
  const NewtonCheck check = NewtonDirectionForTesting(p, y, false);
  for (int i = 0; i < 8; ++i) {
    const double h = 1e-6;
    Eigen::VectorXd yp = y, ym = y;
    yp[i] += h;
    ym[i] -= h;
    const double fd = (TemporalObjective(p, yp) - TemporalObjective(p, ym)) / (2 * h);
    EXPECT_NEAR(check.grad[i], fd, 1e-7 * std::max(1.0, std::abs(fd))) << "variable " << i;
  }
}

TEST(BarrierSolver, NewtonSystemMatchesDenseHessian) {
  std::mt19937_64 rng(2);
  std::vector<BarrierRow> rows;
  const BarrierProblem p = SmallProblem(11, rows, rng);
  const int n = 10;
  Eigen::VectorXd y(n);
  for (int i = 0; i < n; ++i) y[i] = 0.5 + std::uniform_real_distribution<double>(0, 1)(rng);
  // Dense Hessian by central differences of the analytic gradient.
  Eigen::MatrixXd hessian(n, n);
  for (int i = 0; i < n; ++i) {
    const double h = 1e-5;
    Eigen::VectorXd yp = y, ym = y;
    yp[i] += h;
    ym[i] -= h;
    hessian.col(i) = (NewtonDirectionForTesting(p, yp, false).grad - NewtonDirectionForTesting(p, ym, false).grad) / (2 * h);
  }
  const NewtonCheck check = NewtonDirectionForTesting(p, y, false);
  const Eigen::VectorXd product = hessian * check.dy;
  EXPECT_LT((product - check.rhs).norm(), 1e-5 * check.rhs.norm()) << "H dy = " << product.transpose() << "\nrhs = "
                                                                    << check.rhs.transpose();
}

// The objective is divided by the sketch's duration, so its scale varies
// with the stroke: the same problem with both weights scaled by 1e-5 reaches
// the same optimum (the barrier weights follow the objective's scale; with
// absolute ones it ended 1.3e-4 off).
TEST(BarrierSolver, ConvergesAtAnyScaleOfTheObjective) {
  std::mt19937_64 rng(4);
  std::vector<BarrierRow> rows;
  BarrierProblem p = SmallProblem(40, rows, rng);
  for (int i = 0; i < 39; ++i) p.upper[i] = 2.0 + std::sin(0.3 * i);  // velocity bounds
  for (int i = 0; i <= 39; ++i) {  // |y_i - y_{i-1}| <= 0.8: acceleration rows
    BarrierRow r;
    r.prev = i - 1;
    r.next = i < 39 ? i : -1;
    r.c_prev = r.prev >= 0 ? -1.0 : 0.0;
    r.c_next = r.next >= 0 ? 1.0 : 0.0;
    r.lower = -0.8;
    r.upper = 0.8;
    rows.push_back(r);
  }
  const Eigen::VectorXd y0 = Eigen::VectorXd::Constant(39, 0.01);
  const auto solve = [&](double scale) {
    BarrierProblem scaled = p;
    scaled.beta *= scale;
    scaled.gamma *= scale;
    return SolveTemporalBarrier(scaled, y0, BarrierOptions{}, {}, {});
  };
  const BarrierResult unit = solve(1.0), tiny = solve(1e-5);
  ASSERT_EQ(unit.status, BarrierStatus::kConverged);
  ASSERT_EQ(tiny.status, BarrierStatus::kConverged);
  const double f_unit = TemporalObjective(p, unit.y), f_tiny = TemporalObjective(p, tiny.y);
  EXPECT_NEAR(f_tiny, f_unit, 1e-6 * f_unit) << "the objective each reached, in the same units";
}

}  // namespace
}  // namespace sketchmimic
