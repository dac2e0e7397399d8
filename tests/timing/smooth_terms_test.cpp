// The jerk-limited problem's pieces: segment times and terms against finite
// differences, the terms against the profile's own jerk, and the interior
// point method's banded Newton solve against a dense matrix.
#include "timing/constraints/smooth_terms.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <limits>
#include <random>

#include "optim/segment_barrier.hpp"
#include "support/test_support.hpp"
#include "timing/solvers/smooth_rounds.hpp"
#include "timing/scaling/time_scaling.hpp"

namespace sketchmimic {
namespace {

struct Fixture {
  std::shared_ptr<const RobotModel> model;
  JointPath path;
};

const Fixture& Planar() {
  static const Fixture f = [] {
    const auto base = testing::LoadOrDie(testing::SourcePath("robots/planar4.urdf"));
    RobotDescription d = base->description();
    for (DofLimits& l : d.limits) l.jerk = 10.0 * l.acceleration;
    Fixture out;
    out.model = std::make_shared<const RobotModel>(RobotModel(std::move(d)));
    out.path.basis = BSplineBasis::Uniform(7);
    std::mt19937_64 rng(7);
    out.path.control_points.resize(7, 4);
    for (int i = 0; i < 7; ++i) {
      out.path.control_points.row(i) = testing::RandomConfiguration(*out.model, rng).transpose() * 0.5;
    }
    return out;
  }();
  return f;
}

SmoothTerms MakeRows(int k) {
  auto rows = SmoothTerms::Create(Planar().model, Planar().path, k, 2.0, true);
  EXPECT_TRUE(rows.ok()) << rows.status().message();
  rows->ActivateAll();
  return std::move(rows).value();
}

Eigen::VectorXd RandomV(int n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.05, 0.3);
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = u(rng);
  return v;
}

TEST(SmoothTerms, SegmentTimeDerivativesMatchFiniteDifferences) {
  const SmoothTerms rows = MakeRows(9);
  const Eigen::VectorXd v = RandomV(rows.num_variables(), 1);
  const double e = 1e-6;
  for (int m = 0; m < rows.num_segments(); ++m) {
    double d = 0.0;
    WindowVector g;
    WindowMatrix h;
    ASSERT_TRUE(rows.SegmentTime(v, m, d, g, &h));
    for (int a = 0; a < g.window.count; ++a) {
      Eigen::VectorXd vp = v, vm = v;
      vp[g.window.first + a] += e;
      vm[g.window.first + a] -= e;
      double dp, dm;
      WindowVector gp, gm;
      rows.SegmentTime(vp, m, dp, gp, nullptr);
      rows.SegmentTime(vm, m, dm, gm, nullptr);
      EXPECT_NEAR(g.g[a], (dp - dm) / (2 * e), 1e-6 * (1 + std::abs(g.g[a]))) << "segment " << m;
      for (int b = 0; b < g.window.count; ++b) {
        EXPECT_NEAR(h[3 * a + b], (gp.g[b] - gm.g[b]) / (2 * e), 1e-5 * (1 + std::abs(h[3 * a + b])))
            << "segment " << m << " entry " << a << "," << b;
      }
    }
  }
}

TEST(SmoothTerms, SegmentTimesAreTheProfilesOwn) {
  const SmoothTerms rows = MakeRows(8);
  const Eigen::VectorXd v = RandomV(rows.num_variables(), 2);
  const SmoothProfile profile = rows.Profile(v);
  for (int m = 0; m < rows.num_segments(); ++m) {
    double d = 0.0;
    WindowVector g;
    ASSERT_TRUE(rows.SegmentTime(v, m, d, g, nullptr));
    // Scaled time d = t / t_ref with y = x t_ref^2.
    EXPECT_NEAR(d * rows.t_ref(), profile.SegmentTime(m + 1), 1e-10 * profile.SegmentTime(m + 1));
  }
  EXPECT_NEAR((rows.Free(profile) - v).norm(), 0.0, 1e-12);
}

TEST(SmoothTerms, TermGradientsAndHessiansMatchFiniteDifferences) {
  const SmoothTerms rows = MakeRows(7);
  const Eigen::VectorXd v = RandomV(rows.num_variables(), 3);
  std::vector<WindowVector> grads;
  rows.TermGradients(v, grads);
  Eigen::VectorXd c0, cp, cm;
  rows.TermValues(v, c0);
  const double e = 1e-6;
  for (int i = 0; i < rows.num_variables(); ++i) {
    Eigen::VectorXd vp = v, vm = v;
    vp[i] += e;
    vm[i] -= e;
    rows.TermValues(vp, cp);
    rows.TermValues(vm, cm);
    for (int k = 0; k < rows.num_terms(); ++k) {
      const VarWindow& w = grads[k].window;
      const double analytic = (i >= w.first && i < w.first + w.count) ? grads[k].g[i - w.first] : 0.0;
      EXPECT_NEAR(analytic, (cp[k] - cm[k]) / (2 * e), 1e-5 * (1 + std::abs(analytic))) << "term " << k << " var " << i;
    }
  }
  // The jerk terms' curvature.
  for (int k = 0; k < rows.num_terms(); ++k) {
    WindowMatrix h;
    if (!rows.TermHessian(v, k, h)) continue;
    const VarWindow& w = grads[k].window;
    for (int a = 0; a < w.count; ++a) {
      Eigen::VectorXd vp = v, vm = v;
      vp[w.first + a] += e;
      vm[w.first + a] -= e;
      std::vector<WindowVector> gp, gm;
      rows.TermGradients(vp, gp);
      rows.TermGradients(vm, gm);
      for (int b = 0; b < w.count; ++b) {
        EXPECT_NEAR(h[3 * a + b], (gp[k].g[b] - gm[k].g[b]) / (2 * e), 1e-4 * (1 + std::abs(h[3 * a + b])));
      }
    }
  }
}

// A term is >= 0 exactly where its limit holds: check the jerk terms against
// the jerk of the trajectory itself at the constraint points.
TEST(SmoothTerms, JerkTermsHoldExactlyWhereTheJerkDoes) {
  const SmoothTerms rows = MakeRows(10);
  const Eigen::VectorXd v = RandomV(rows.num_variables(), 4);
  const Trajectory trajectory{Planar().path, TimeScaling(rows.Profile(v))};
  Eigen::VectorXd values;
  rows.TermValues(v, values);
  // Worst jerk ratio at the constraint points (start, middle and end of every segment).
  double worst = 0.0;
  for (int m = 1; m <= rows.segments(); ++m) {
    for (double lambda : {0.0, 0.5, 1.0}) {
      const TrajectoryPoint p = trajectory.AtState(trajectory.scaling.AtSegment(m, lambda), 0.0);
      for (int j = 0; j < 4; ++j) worst = std::max(worst, std::abs(p.qddd[j]) / Planar().model->limits()[j].jerk);
    }
  }
  // Terms hold the jerk kPointMargin inside its limit.
  const double target = 1.0 - SmoothTerms::kPointMargin;
  const Eigen::VectorXd scaled = (v * std::pow(target / worst, 2.0 / 3.0)).eval();
  rows.TermValues(scaled, values);
  // Scaling by (target / worst)^(2/3) puts the worst jerk at the terms' limit:
  // no jerk term is negative, and at least one is (nearly) zero.
  double smallest_jerk_term = 1e300;
  for (int k = 0; k < rows.num_terms(); ++k) {
    WindowMatrix h;
    if (rows.TermHessian(scaled, k, h)) smallest_jerk_term = std::min(smallest_jerk_term, values[k]);
  }
  EXPECT_GT(smallest_jerk_term, -1e-9);
  EXPECT_LT(smallest_jerk_term, 1e-9 * std::sqrt(1.0 / scaled.minCoeff()));
}

// Screening activates the side of a jerk limit that is used, not its
// other side (far from binding there); the Ipopt cross-check then takes the
// lone side as the limit's polynomial.
TEST(SmoothTerms, ScreeningActivatesTheUsedSideOfAJerkLimitAlone) {
  auto rows = SmoothTerms::Create(Planar().model, Planar().path, 10, 2.0, true);
  ASSERT_TRUE(rows.ok()) << rows.status().message();
  const Eigen::VectorXd v = RandomV(rows->num_variables(), 4);
  const int before = rows->num_terms();
  rows->Activate(v, 0.0);  // every term used at all
  // Active jerk terms from `from` on, and how many of them stand for their limit.
  int jerk = 0, representatives = 0;
  const auto count = [&](int from, const auto& each) {
    jerk = representatives = 0;
    for (int k = from; k < rows->num_terms(); ++k) {
      VarWindow w;
      std::array<double, 3> y{}, l{};
      bool first = false;
      if (!rows->JerkPolynomial(k, w, y, l, first)) continue;
      ++jerk;
      representatives += first;
      each(k, w, y, l);
    }
  };
  count(before, [&](int k, const VarWindow& w, const std::array<double, 3>& y, const std::array<double, 3>& l) {
    // Its use sqrt(y) L is >= 0: the side that is used.
    double yv = 0.0, lv = 0.0;
    for (int j = 0; j < w.count; ++j) {
      yv += y[j] * v[w.first + j];
      lv += l[j] * v[w.first + j];
    }
    EXPECT_GE(-lv * std::sqrt(yv), -1e-12) << "term " << k;
  });
  EXPECT_GT(jerk, 0);
  EXPECT_EQ(representatives, jerk) << "each active side stands for its limit alone";
  // Every side activated: both sides of each limit, one representative per limit.
  rows->ActivateAll();
  count(0, [](int, const VarWindow&, const std::array<double, 3>&, const std::array<double, 3>&) {});
  EXPECT_EQ(2 * representatives, jerk);
}

TEST(SmoothTerms, BandedNewtonSolveMatchesADenseOne) {
  const SmoothTerms rows = MakeRows(11);
  const int n = rows.num_variables(), k = rows.num_segments();
  const Eigen::VectorXd v = RandomV(n, 5);
  SegmentObjective objective;
  objective.beta = 0.7;
  objective.gamma = 0.3;
  objective.h = 1.0 / k;
  for (int i = 0; i <= k; ++i) objective.c.push_back(std::pow(static_cast<double>(i) / k, 1.3));
  const NewtonCheck check = SegmentNewtonDirectionForTesting(rows, objective, v);
  // Dense Gauss-Newton matrix: g sum d2 delta + J^T (2 b h R^T R) J.
  Eigen::MatrixXd jac = Eigen::MatrixXd::Zero(k, n), a = Eigen::MatrixXd::Zero(n, n);
  for (int m = 0; m < k; ++m) {
    double d;
    WindowVector g;
    WindowMatrix h;
    rows.SegmentTime(v, m, d, g, &h);
    for (int p = 0; p < g.window.count; ++p) {
      jac(m, g.window.first + p) = g.g[p];
      for (int q = 0; q < g.window.count; ++q) a(g.window.first + p, g.window.first + q) += objective.gamma * h[3 * p + q];
    }
  }
  Eigen::MatrixXd lower = Eigen::MatrixXd::Zero(k, k);  // tau = L delta
  for (int i = 0; i < k; ++i) lower.row(i).head(i + 1).setOnes();
  Eigen::MatrixXd r = Eigen::MatrixXd::Zero(k - 1, k);
  for (int i = 1; i < k; ++i) {
    r(i - 1, i - 1) = 1.0;
    r(i - 1, k - 1) -= objective.c[i];
  }
  const Eigen::MatrixXd dense =
      a + jac.transpose() * lower.transpose() * (2 * objective.beta * objective.h * r.transpose() * r) * lower * jac;
  EXPECT_LT((dense * check.dy - check.rhs).norm(), 1e-8 * check.rhs.norm());
  // The gradient against finite differences of the objective.
  const double e = 1e-7;
  for (int i = 0; i < n; ++i) {
    Eigen::VectorXd vp = v, vm = v;
    vp[i] += e;
    vm[i] -= e;
    const double fd = (SegmentObjectiveValue(rows, objective, vp) - SegmentObjectiveValue(rows, objective, vm)) / (2 * e);
    EXPECT_NEAR(check.grad[i], fd, 1e-6 * (1 + std::abs(fd))) << "var " << i;
  }
}

// The interior point's convergence is relative to the objective's own
// scale: stage 2 divides it by the sketch's duration, and a long sketch of a
// fast motion has gradients of 1e-4 or less, where an absolute tolerance
// called a point 4x off the optimum converged (a G1 bench stroke). The same
// problem scaled by 1e-5 has the same minimizer.
TEST(SmoothTerms, ScreeningLeavesOutOnlyTermsFarFromTheirLimitsAlongAWalk) {
  // Screening skips terms (and blocks of them) that cannot have come near
  // since their last look; a full look at every iterate of a walk (small
  // steps, where it skips most, and jumps) must find none it left out used
  // kScreenUsage or more.
  auto rows = SmoothTerms::Create(Planar().model, Planar().path, 60, 2.0, true);
  ASSERT_TRUE(rows.ok()) << rows.status().message();
  std::mt19937_64 rng(12);
  std::normal_distribution<double> step(0.0, 1.0);
  Eigen::VectorXd v = RandomV(rows->num_variables(), 9) * 0.2;
  int activated = 0;
  for (int it = 0; it < 200; ++it) {
    const double size = it % 25 == 24 ? 0.3 : 0.01;
    for (int i = 0; i < v.size(); ++i) v[i] = std::max(1e-4, v[i] * (1.0 + size * step(rng)));
    bool violated = false;
    activated += rows->ScreenTerms(v, violated);
    SmoothTerms full = *rows;
    int added = 0;
    full.Activate(v, SmoothTerms::kScreenUsage * (1.0 - 1e-12), &added);  // below kScreenUsage: every term looked at
    ASSERT_EQ(added, 0) << "step " << it;
  }
  EXPECT_GT(activated, 0) << "the walk comes near some limits";
  EXPECT_LT(rows->num_terms(), rows->num_all_terms()) << "and stays far from others";
}

TEST(SmoothTerms, AScanAfterATinyStepSkipsWholeBlocks) {
  // Blocks whose records all kept a distance to coming near are not visited
  // while the parameters they touch moved less than it.
  auto rows = SmoothTerms::Create(Planar().model, Planar().path, 60, 2.0, true);
  ASSERT_TRUE(rows.ok()) << rows.status().message();
  Eigen::VectorXd v = RandomV(rows->num_variables(), 9) * 0.2;
  bool violated = false;
  rows->ScreenTerms(v, violated);
  const size_t first = rows->records_visited();
  v *= 1.0 + 1e-9;
  rows->ScreenTerms(v, violated);
  const size_t second = rows->records_visited() - first;
  EXPECT_LT(second, first / 4) << "first scan visited " << first << ", the next " << second;
}

TEST(SmoothTerms, AJointThePathHoldsGetsOnlyItsTorqueTerms) {
  // A held joint (every control point the same) never moves, accelerates
  // or jerks: its terms for those are left out, as if it had no such
  // limits; its torque terms stay (the other joints' motion pulls on it).
  JointPath held = Planar().path;
  held.control_points.col(1).setConstant(0.3);
  RobotDescription d = Planar().model->description();
  d.limits[1].acceleration = std::numeric_limits<double>::infinity();
  d.limits[1].jerk = std::numeric_limits<double>::infinity();
  const auto unlimited = std::make_shared<const RobotModel>(RobotModel(std::move(d)));
  auto rows = SmoothTerms::Create(Planar().model, held, 30, 2.0, true);
  auto expected = SmoothTerms::Create(unlimited, held, 30, 2.0, true);
  auto moving = SmoothTerms::Create(Planar().model, Planar().path, 30, 2.0, true);
  ASSERT_TRUE(rows.ok() && expected.ok() && moving.ok());
  EXPECT_EQ(rows->num_all_terms(), expected->num_all_terms());
  EXPECT_LT(rows->num_all_terms(), moving->num_all_terms());
  // Its torque still counts: with a tiny effort limit on it, no timing exists.
  RobotDescription weak = Planar().model->description();
  weak.limits[1].effort = 1e-3;
  EXPECT_FALSE(SmoothTerms::Create(std::make_shared<const RobotModel>(RobotModel(std::move(weak))), held, 30,
                                   2.0, true)
                   .ok())
      << "it cannot hold the path at rest against gravity";
}

TEST(SmoothTerms, TheInteriorPointConvergesAtAnyScaleOfTheObjective) {
  SmoothTerms rows = MakeRows(40);
  auto start = ShrinkToInterior(rows, RandomV(rows.num_variables(), 8) * 0.01);
  ASSERT_TRUE(start.ok()) << start.status().message();
  BarrierOptions options;
  const auto solve = [&](double scale) {
    SegmentObjective objective;
    objective.h = 1.0 / 40;
    objective.gamma = scale;
    return SolveSegmentBarrier(rows, objective, *start, options, {}, {});
  };
  const BarrierResult unit = solve(1.0), tiny = solve(1e-5);
  ASSERT_EQ(unit.status, BarrierStatus::kConverged);
  ASSERT_EQ(tiny.status, BarrierStatus::kConverged);
  SegmentObjective objective;
  objective.h = 1.0 / 40;
  const double f_unit = SegmentObjectiveValue(rows, objective, unit.y);
  const double f_tiny = SegmentObjectiveValue(rows, objective, tiny.y);
  EXPECT_NEAR(f_tiny, f_unit, 1e-4 * f_unit) << "the duration each reached, in the same units";
}

TEST(SmoothTerms, TimeOptimalWithoutBetaSolvesTheBandedSystemDirectly) {
  const SmoothTerms rows = MakeRows(9);
  const Eigen::VectorXd v = RandomV(rows.num_variables(), 6);
  SegmentObjective objective;
  objective.h = 1.0 / 9;
  const NewtonCheck check = SegmentNewtonDirectionForTesting(rows, objective, v);
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(rows.num_variables(), rows.num_variables());
  for (int m = 0; m < rows.num_segments(); ++m) {
    double d;
    WindowVector g;
    WindowMatrix h;
    rows.SegmentTime(v, m, d, g, &h);
    for (int p = 0; p < g.window.count; ++p) {
      for (int q = 0; q < g.window.count; ++q) a(g.window.first + p, g.window.first + q) += h[3 * p + q];
    }
  }
  EXPECT_LT((a * check.dy - check.rhs).norm(), 1e-10 * check.rhs.norm());
}

}  // namespace
}  // namespace sketchmimic
