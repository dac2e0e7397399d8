// Clamped cubic B-splines: partition of unity, derivatives against finite
// differences, the exact curvature Gram matrix, and curvature-based knots.
#include "spline/bspline.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <random>

#include "sketch/parameterization.hpp"
#include "spline/knots.hpp"

namespace sketchmimic {
namespace {

BSplineBasis RandomBasis(int ncp, std::mt19937_64& rng) {
  std::vector<double> interior;
  std::uniform_real_distribution<double> u(0.02, 0.98);
  for (int i = 0; i < ncp - 4; ++i) interior.push_back(u(rng));
  std::sort(interior.begin(), interior.end());
  auto basis = BSplineBasis::FromInteriorKnots(interior);
  EXPECT_TRUE(basis.ok());
  return *basis;
}

TEST(BSpline, PartitionOfUnityAndClampedEnds) {
  std::mt19937_64 rng(1);
  const BSplineBasis basis = RandomBasis(12, rng);
  for (int k = 0; k <= 1000; ++k) {
    const double s = k / 1000.0;
    const auto v = basis.Evaluate(s);
    double sum = 0.0, d1 = 0.0, d2 = 0.0;
    for (int i = 0; i < 4; ++i) {
      sum += v.value[i];
      d1 += v.d1[i];
      d2 += v.d2[i];
      EXPECT_GE(v.value[i], -1e-15);
    }
    EXPECT_NEAR(sum, 1.0, 1e-13) << "s = " << s;
    EXPECT_NEAR(d1, 0.0, 1e-9) << "s = " << s;
    EXPECT_NEAR(d2, 0.0, 1e-7) << "s = " << s;
  }
  Eigen::MatrixXd cp = Eigen::MatrixXd::Random(12, 3);
  const JointPath path{basis, cp};
  EXPECT_LT((path.Position(0.0) - cp.row(0).transpose()).norm(), 1e-14);
  EXPECT_LT((path.Position(1.0) - cp.row(11).transpose()).norm(), 1e-14);
}

TEST(BSpline, NanOrOutOfRangeParametersStayInsideTheControlPoints) {
  std::mt19937_64 rng(2);
  const BSplineBasis basis = RandomBasis(9, rng);
  const Eigen::MatrixXd cp = Eigen::MatrixXd::Random(9, 2);
  const JointPath path{basis, cp};
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  const auto v = basis.Evaluate(nan);
  EXPECT_GE(v.first, 0);
  EXPECT_LE(v.first + 3, 8);
  EXPECT_TRUE(std::isnan(v.value[0]));
  EXPECT_TRUE(path.Position(nan).array().isNaN().all());
  EXPECT_LT((path.Position(-inf) - cp.row(0).transpose()).norm(), 1e-14);
  EXPECT_LT((path.Position(inf) - cp.row(8).transpose()).norm(), 1e-14);
  EXPECT_LT((path.Position(7.0) - cp.row(8).transpose()).norm(), 1e-14);
}

TEST(BSpline, DerivativesMatchFiniteDifferences) {
  std::mt19937_64 rng(2);
  const BSplineBasis basis = RandomBasis(10, rng);
  const JointPath path{basis, Eigen::MatrixXd::Random(10, 2)};
  const double h = 1e-6;
  for (int k = 1; k < 200; ++k) {
    const double s = k / 200.0;
    // Skip the knots themselves, where the second derivative jumps.
    bool near_knot = false;
    for (double knot : basis.knots()) near_knot |= std::abs(knot - s) < 3 * h;
    if (near_knot) continue;
    Eigen::VectorXd q, dq, ddq;
    path.Evaluate(s, &q, &dq, &ddq);
    const Eigen::VectorXd fd1 = (path.Position(s + h) - path.Position(s - h)) / (2 * h);
    Eigen::VectorXd dqp, dqm;
    path.Evaluate(s + h, nullptr, &dqp);
    path.Evaluate(s - h, nullptr, &dqm);
    const Eigen::VectorXd fd2 = (dqp - dqm) / (2 * h);
    EXPECT_LT((dq - fd1).norm(), 1e-6 * (1 + dq.norm())) << "s = " << s;
    EXPECT_LT((ddq - fd2).norm(), 1e-5 * (1 + ddq.norm())) << "s = " << s;
  }
}

TEST(BSpline, SecondDerivativeGramIsTheExactIntegral) {
  std::mt19937_64 rng(3);
  const BSplineBasis basis = RandomBasis(9, rng);
  const Eigen::MatrixXd gram = basis.SecondDerivativeGram();
  const Eigen::VectorXd p = Eigen::VectorXd::Random(9);
  const JointPath path{basis, p};
  // Fine midpoint rule as the reference.
  double integral = 0.0;
  const int m = 200000;
  for (int k = 0; k < m; ++k) {
    Eigen::VectorXd ddq;
    path.Evaluate((k + 0.5) / m, nullptr, nullptr, &ddq);
    integral += ddq.squaredNorm() / m;
  }
  EXPECT_NEAR(p.dot(gram * p), integral, 1e-6 * integral);
}

TEST(BSpline, RejectsBadKnotVectors) {
  EXPECT_FALSE(BSplineBasis::Create({0, 0, 0, 1, 1, 1}).ok());
  EXPECT_FALSE(BSplineBasis::Create({0, 0, 0, 0, 0.6, 0.4, 1, 1, 1, 1}).ok());
  EXPECT_FALSE(BSplineBasis::Create({0, 0, 0, 0.1, 0.5, 1, 1, 1, 1}).ok());
  EXPECT_FALSE(BSplineBasis::Create({0, 0, 0, 0, NAN, 1, 1, 1, 1}).ok());
  EXPECT_TRUE(BSplineBasis::Create({0, 0, 0, 0, 0.5, 1, 1, 1, 1}).ok());
}

TEST(BSpline, ArgMaxOfBasisIsWhereTheBasisPeaks) {
  const BSplineBasis basis = BSplineBasis::Uniform(8);
  for (int i = 0; i < 8; ++i) {
    const double s = basis.ArgMaxOfBasis(i);
    const auto value = [&](double x) {
      const auto v = basis.Evaluate(x);
      const int k = i - v.first;
      return (k >= 0 && k < 4) ? v.value[k] : 0.0;
    };
    EXPECT_GE(value(s) + 1e-9, value(std::clamp(s + 0.01, 0.0, 1.0))) << i;
    EXPECT_GE(value(s) + 1e-9, value(std::clamp(s - 0.01, 0.0, 1.0))) << i;
  }
}

TEST(Knots, CurvatureBasedKnotsCrowdIntoTheCorner) {
  // An L-shaped stroke: straight, a sharp corner at the middle, straight.
  Sketch s;
  s.source = "L";
  for (int i = 0; i <= 400; ++i) {
    const double u = i / 400.0;
    s.t.push_back(u);
    s.x.push_back(u < 0.5 ? Eigen::Vector3d(2 * u, 0, 0) : Eigen::Vector3d(1, 2 * (u - 0.5), 0));
  }
  auto p = SketchParameterization::Create({&s}, {1.0});
  ASSERT_TRUE(p.ok());
  KnotOptions options;
  options.epsilon = 0.2;
  const BSplineBasis basis = CurvatureBasedBasis(p->curves(), 20, options);
  ASSERT_EQ(basis.num_control_points(), 20);
  int near_corner = 0;
  for (double k : basis.InteriorKnots()) near_corner += std::abs(k - 0.5) < 0.1;
  // Uniform knots would put 3 of the 16 interior knots within 0.1 of the corner.
  EXPECT_GE(near_corner, 6);
  options.epsilon = 1.0;  // uniform allocation
  const auto uniform = CurvatureBasedBasis(p->curves(), 20, options).InteriorKnots();
  for (size_t i = 0; i < uniform.size(); ++i) EXPECT_NEAR(uniform[i], (i + 1) / 17.0, 2e-3);
}

}  // namespace
}  // namespace sketchmimic
