// The banded bounded Newton method: box-constrained convex quadratics against
// their exact minimizers (found by trying every active set), and the
// second-order correction on a curved least-squares valley.
#include <cmath>
#include "optim/bounded_newton.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

namespace sketchmimic {
namespace {

// f = 1/2 z^T A z - b^T z with A symmetric positive definite (dense: kd = n - 1).
class Quadratic : public BandedObjective {
 public:
  Quadratic(Eigen::MatrixXd a, Eigen::VectorXd b) : a_(std::move(a)), b_(std::move(b)) {}
  int num_variables() const override { return static_cast<int>(b_.size()); }
  int bandwidth() const override { return num_variables() - 1; }
  bool Value(const Eigen::VectorXd& z, double& f) override {
    f = 0.5 * z.dot(a_ * z) - b_.dot(z);
    return true;
  }
  bool Derivatives(const Eigen::VectorXd& z, Eigen::VectorXd& g, BandMatrix& h) override {
    g = a_ * z - b_;
    for (int i = 0; i < num_variables(); ++i) {
      for (int j = i; j < num_variables(); ++j) h.Add(i, j, a_(i, j));
    }
    return true;
  }

 private:
  Eigen::MatrixXd a_;
  Eigen::VectorXd b_;
};

// The exact minimizer over the box: every assignment of each variable to
// free, lower or upper, keeping the one that satisfies the KKT conditions.
Eigen::VectorXd ExactBoxMinimizer(const Eigen::MatrixXd& a, const Eigen::VectorXd& b, const Eigen::VectorXd& lo,
                                  const Eigen::VectorXd& hi) {
  const int n = static_cast<int>(b.size());
  int combos = 1;
  for (int i = 0; i < n; ++i) combos *= 3;
  for (int c = 0; c < combos; ++c) {
    Eigen::VectorXd z = Eigen::VectorXd::Zero(n);
    std::vector<int> state(n);
    std::vector<int> free;
    for (int i = 0, code = c; i < n; ++i, code /= 3) {
      state[i] = code % 3;
      if (state[i] == 1) z[i] = lo[i];
      if (state[i] == 2) z[i] = hi[i];
      if (state[i] == 0) free.push_back(i);
    }
    if (!free.empty()) {
      const int m = static_cast<int>(free.size());
      Eigen::MatrixXd aff(m, m);
      Eigen::VectorXd rhs(m);
      for (int r = 0; r < m; ++r) {
        rhs[r] = b[free[r]];
        for (int i = 0; i < n; ++i) {
          if (state[i] != 0) rhs[r] -= a(free[r], i) * z[i];
        }
        for (int s = 0; s < m; ++s) aff(r, s) = a(free[r], free[s]);
      }
      const Eigen::VectorXd zf = aff.ldlt().solve(rhs);
      for (int r = 0; r < m; ++r) z[free[r]] = zf[r];
    }
    const Eigen::VectorXd g = a * z - b;
    bool kkt = true;
    for (int i = 0; i < n && kkt; ++i) {
      if (state[i] == 0) kkt = z[i] >= lo[i] - 1e-12 && z[i] <= hi[i] + 1e-12;
      if (state[i] == 1) kkt = g[i] >= -1e-12;  // at the lower bound, the gradient may only push outwards
      if (state[i] == 2) kkt = g[i] <= 1e-12;
    }
    if (kkt) return z;
  }
  return Eigen::VectorXd();
}

TEST(BoundedNewton, BoxConstrainedQuadraticsReachTheirExactMinimizer) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 40; ++trial) {
    const int n = 6;
    // Strongly coupled (ill-conditioned) Hessians: Newton steps of the free
    // variables push their neighbours through the bounds.
    Eigen::MatrixXd m(n, n);
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) m(i, j) = normal(rng);
    }
    Eigen::MatrixXd a = m * m.transpose() + 1e-3 * Eigen::MatrixXd::Identity(n, n);
    Eigen::VectorXd b(n), lo(n), hi(n), z0(n);
    for (int i = 0; i < n; ++i) {
      b[i] = 3.0 * normal(rng);
      lo[i] = -0.5 - 0.5 * std::abs(u(rng));
      hi[i] = 0.5 + 0.5 * std::abs(u(rng));
      // Some starts just inside a bound, where a step overshoots it.
      z0[i] = trial % 2 ? hi[i] - 1e-4 : 0.3 * u(rng);
    }
    const Eigen::VectorXd exact = ExactBoxMinimizer(a, b, lo, hi);
    ASSERT_EQ(exact.size(), n);
    Quadratic q(a, b);
    BoundedNewtonOptions options;
    options.max_iterations = 200;
    const BoundedNewtonResult r = SolveBoundedNewton(q, z0, lo, hi, options, SolveStage::kGeometric, {}, {});
    EXPECT_EQ(r.status, BoundedNewtonStatus::kConverged) << "trial " << trial;
    EXPECT_LT((r.z - exact).lpNorm<Eigen::Infinity>(), 1e-6) << "trial " << trial << ": " << r.z.transpose()
                                                                << " vs " << exact.transpose();
  }
}

// Rosenbrock's valley as least squares, r = (10 (y - x^2), 1 - x), f = |r|^2:
// the classic curved valley the second-order correction is for.
class Rosenbrock : public BandedObjective {
 public:
  explicit Rosenbrock(bool correct) : correct_(correct) {}
  int num_variables() const override { return 2; }
  int bandwidth() const override { return 1; }
  static Eigen::Vector2d R(const Eigen::VectorXd& z) { return {10.0 * (z[1] - z[0] * z[0]), 1.0 - z[0]}; }
  static Eigen::Matrix2d J(const Eigen::VectorXd& z) {
    Eigen::Matrix2d j;
    j << -20.0 * z[0], 10.0, -1.0, 0.0;
    return j;
  }
  bool Value(const Eigen::VectorXd& z, double& f) override {
    f = R(z).squaredNorm();
    return true;
  }
  bool Derivatives(const Eigen::VectorXd& z, Eigen::VectorXd& g, BandMatrix& h) override {
    const Eigen::Matrix2d j = J(z);
    g = 2.0 * j.transpose() * R(z);
    Eigen::Matrix2d hess = 2.0 * j.transpose() * j;
    hess(0, 0) += 2.0 * R(z)[0] * -20.0;  // the residual's second derivative
    h.Add(0, 0, hess(0, 0));
    h.Add(0, 1, hess(0, 1));
    h.Add(1, 1, hess(1, 1));
    return true;
  }
  bool StepCorrection(const Eigen::VectorXd& z, const Eigen::VectorXd& step, Eigen::VectorXd& c) override {
    if (!correct_) return false;
    c = 2.0 * J(z).transpose() * (R(z + step) - R(z) - J(z) * step);
    return true;
  }

 private:
  bool correct_;
};

TEST(BoundedNewton, SecondOrderCorrectionFollowsACurvedValley) {
  const Eigen::VectorXd lo = Eigen::VectorXd::Constant(2, -10.0), hi = Eigen::VectorXd::Constant(2, 10.0);
  int iterations[2] = {0, 0};
  for (int correct = 0; correct < 2; ++correct) {
    for (const Eigen::Vector2d& start : {Eigen::Vector2d(-1.2, 1.0), Eigen::Vector2d(-2.0, 3.0)}) {
      Rosenbrock f(correct == 1);
      BoundedNewtonOptions options;
      options.max_iterations = 500;
      options.gradient_tolerance = 1e-12;
      const BoundedNewtonResult r =
          SolveBoundedNewton(f, Eigen::VectorXd(start), lo, hi, options, SolveStage::kGeometric, {}, {});
      EXPECT_EQ(r.status, BoundedNewtonStatus::kConverged);
      EXPECT_LT((r.z - Eigen::Vector2d(1.0, 1.0)).norm(), 1e-6) << "correct " << correct;
      iterations[correct] += r.iterations;
    }
  }
  EXPECT_LT(iterations[1], iterations[0]) << "with the correction " << iterations[1] << ", without " << iterations[0];
}

// A redundant fit in miniature: r = (10 (x^2 + y^2 - 1), e (x - 2), e y).
// The first residual is zero on the unit circle (the task's self-motion
// manifold), the small ones pull along it towards (1, 0), as alpha f_c pulls
// stage 1's control points along a redundant arm's null space. From the far
// side of the circle every step has to follow its curve.
class CircleValley : public BandedObjective {
 public:
  int num_variables() const override { return 2; }
  int bandwidth() const override { return 1; }
  static constexpr double kE = 0.03;
  static Eigen::Vector3d R(const Eigen::VectorXd& z) {
    return {10.0 * (z.squaredNorm() - 1.0), kE * (z[0] - 2.0), kE * z[1]};
  }
  static Eigen::Matrix<double, 3, 2> J(const Eigen::VectorXd& z) {
    Eigen::Matrix<double, 3, 2> j;
    j << 20.0 * z[0], 20.0 * z[1], kE, 0.0, 0.0, kE;
    return j;
  }
  bool Value(const Eigen::VectorXd& z, double& f) override {
    f = R(z).squaredNorm();
    return true;
  }
  bool Derivatives(const Eigen::VectorXd& z, Eigen::VectorXd& g, BandMatrix& h) override {
    const Eigen::Matrix<double, 3, 2> j = J(z);
    g = 2.0 * j.transpose() * R(z);
    const Eigen::Matrix2d gn = 2.0 * j.transpose() * j;
    h.Add(0, 0, gn(0, 0));
    h.Add(0, 1, gn(0, 1));
    h.Add(1, 1, gn(1, 1));
    return true;
  }
  bool StepCorrection(const Eigen::VectorXd& z, const Eigen::VectorXd& step, Eigen::VectorXd& c) override {
    c = 2.0 * J(z).transpose() * (R(z + step) - R(z) - J(z) * step);
    return true;
  }
};

TEST(BoundedNewton, IteratedCorrectionsSlideAlongACurvedNullSpaceInFewerSteps) {
  const Eigen::VectorXd lo = Eigen::VectorXd::Constant(2, -10.0), hi = Eigen::VectorXd::Constant(2, 10.0);
  const Eigen::Vector2d start(std::cos(2.8), std::sin(2.8));
  // The minimizer: on the circle's outside by a hair, at angle 0 (symmetry).
  int iterations[2] = {0, 0};
  double objective[2] = {0.0, 0.0};
  for (int passes = 1; passes <= 3; passes += 2) {
    CircleValley f;
    BoundedNewtonOptions options;
    options.max_iterations = 500;
    options.settle_tolerance = 0.0;  // to the gradient tolerance: the test counts the slide's iterations
    options.correction_passes = passes;
    const BoundedNewtonResult r =
        SolveBoundedNewton(f, Eigen::VectorXd(start), lo, hi, options, SolveStage::kGeometric, {}, {});
    EXPECT_EQ(r.status, BoundedNewtonStatus::kConverged) << passes << " passes";
    EXPECT_NEAR(r.z[1], 0.0, 1e-6) << passes << " passes";
    EXPECT_NEAR(r.z[0], 1.0, 1e-3) << passes << " passes";
    iterations[passes / 2] = r.iterations;
    objective[passes / 2] = r.objective;
  }
  EXPECT_NEAR(objective[1], objective[0], 1e-9 * objective[0]);
  EXPECT_LT(iterations[1], iterations[0]) << "3 passes " << iterations[1] << ", 1 pass " << iterations[0];
}

// f = 1 + (z - 1)^2 + 0.1 |z - 1|: a kink at the minimum, as where a hull
// pair's closest features switch. Newton's model is wrong on one side at
// every step, the damping climbs and the steps shrink without end; the settle
// rule stops once ten iterations gain less than 1e-5 of f.
class Kink : public BandedObjective {
 public:
  int num_variables() const override { return 1; }
  int bandwidth() const override { return 0; }
  bool Value(const Eigen::VectorXd& z, double& f) override {
    const double e = z[0] - 1.0;
    f = 1.0 + e * e + 0.1 * std::abs(e);
    return true;
  }
  bool Derivatives(const Eigen::VectorXd& z, Eigen::VectorXd& g, BandMatrix& h) override {
    const double e = z[0] - 1.0;
    g.resize(1);
    g[0] = 2.0 * e + (e > 0.0 ? 0.1 : e < 0.0 ? -0.1 : 0.0);
    h.Add(0, 0, 2.0);
    return true;
  }
};

TEST(BoundedNewton, AKinkThatStopsProgressEndsTheSolveOnceTheObjectiveSettles) {
  const Eigen::VectorXd lo = Eigen::VectorXd::Constant(1, -10.0), hi = Eigen::VectorXd::Constant(1, 10.0);
  int iterations[2] = {0, 0};
  for (int settle = 0; settle < 2; ++settle) {
    Kink f;
    BoundedNewtonOptions options;
    options.max_iterations = 500;
    options.settle_tolerance = settle ? 1e-5 : 0.0;
    const BoundedNewtonResult r =
        SolveBoundedNewton(f, Eigen::VectorXd::Constant(1, 3.0), lo, hi, options, SolveStage::kGeometric, {}, {});
    EXPECT_EQ(r.status, BoundedNewtonStatus::kConverged) << "settle " << settle;
    EXPECT_LT(r.objective - 1.0, 1e-4) << "settle " << settle;
    iterations[settle] = r.iterations;
  }
  EXPECT_LT(iterations[1], iterations[0]) << "settled after " << iterations[1] << ", without the rule " << iterations[0];
  EXPECT_LE(iterations[1], 40);
}

// A warm start near the minimum stops at the tolerance relative to the cold
// solve's first gradient, not its own far smaller one (the editor's re-fits
// while drawing took 45-100 iterations for a stroke 17 ms longer without it).
TEST(BoundedNewton, AWarmStartConvergesAsFarAsTheColdSolveItComesFrom) {
  const Eigen::Vector2d lo(-5.0, -5.0), hi(5.0, 5.0);
  Rosenbrock f(true);
  BoundedNewtonOptions options;
  options.max_iterations = 500;
  options.gradient_tolerance = 1e-6;
  const BoundedNewtonResult cold =
      SolveBoundedNewton(f, Eigen::Vector2d(-1.2, 1.0), lo, hi, options, SolveStage::kGeometric, {}, {});
  ASSERT_EQ(cold.status, BoundedNewtonStatus::kConverged);
  EXPECT_GT(cold.first_gradient, 1.0);
  const Eigen::Vector2d near(1.0 + 1e-4, 1.0 + 3e-4);
  const BoundedNewtonResult own =
      SolveBoundedNewton(f, Eigen::VectorXd(near), lo, hi, options, SolveStage::kGeometric, {}, {});
  options.reference_gradient = cold.first_gradient;
  const BoundedNewtonResult referred =
      SolveBoundedNewton(f, Eigen::VectorXd(near), lo, hi, options, SolveStage::kGeometric, {}, {});
  ASSERT_EQ(referred.status, BoundedNewtonStatus::kConverged);
  EXPECT_LT(referred.iterations, own.iterations);
  // It still meets the cold solve's tolerance.
  Eigen::VectorXd g(2);
  BandMatrix h(2, 1);
  ASSERT_TRUE(f.Derivatives(referred.z, g, h));
  EXPECT_LE(g.cwiseAbs().maxCoeff(), 1e-6 * cold.first_gradient);
}

}  // namespace
}  // namespace sketchmimic
