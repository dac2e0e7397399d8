// Stage 1: analytic derivatives against finite differences, the bounded
// Newton method against Ipopt, limits, and exact fits of reachable strokes.
#include "geometric/initial_path.hpp"
#include "geometric/path_fit.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <optional>

#include "support/examples.hpp"
#include "support/test_support.hpp"

namespace sketchmimic {
namespace {

TEST(PathFit, GradientAndExactHessianMatchFiniteDifferences) {
  const auto ex = testing::Planar4Loops();
  GeometricOptions options;
  options.control_points = 8;
  const BSplineBasis basis = CurvatureBasedBasis(ex.param->curves(), 8);
  auto cp = InitialControlPoints(*ex.model, ex.targets, *ex.param, basis, 1, 1);
  ASSERT_TRUE(cp.ok()) << cp.status().message();
  JointPath path{basis, *cp};
  const double alpha = 1e-6;
  auto at = EvaluatePathFit(*ex.model, ex.targets, *ex.param, path, alpha, 64, HessianMode::kExact);
  ASSERT_TRUE(at.ok());
  const int n = static_cast<int>(at->gradient.size());
  const double h = 1e-6;
  for (int v = 0; v < n; ++v) {
    JointPath plus = path, minus = path;
    plus.control_points(v / 4, v % 4) += h;
    minus.control_points(v / 4, v % 4) -= h;
    auto fp = EvaluatePathFit(*ex.model, ex.targets, *ex.param, plus, alpha, 64, HessianMode::kExact);
    auto fm = EvaluatePathFit(*ex.model, ex.targets, *ex.param, minus, alpha, 64, HessianMode::kExact);
    const double fd = (fp->objective - fm->objective) / (2 * h);
    EXPECT_NEAR(at->gradient[v], fd, 1e-6 * std::max(1e-3, std::abs(fd))) << "variable " << v;
    const Eigen::VectorXd fd_col = (fp->gradient - fm->gradient) / (2 * h);
    EXPECT_LT((at->hessian.col(v) - fd_col).norm(), 1e-5 * std::max(1e-3, fd_col.norm())) << "Hessian column " << v;
  }
}

// With joints held (the G1 holds its legs under the hands' strokes) the
// Hessian blocks leave their rows and columns out: the free entries still
// match finite differences of the gradient, the held ones are zero, and Ipopt
// is given the same entries. Planar4 with its point on link3: joint 4 held.
TEST(PathFit, HeldJointsLeaveTheHessianBlocksAndTheFreeEntriesStayExact) {
  auto ex = testing::Planar4Loops();
  const std::optional<int> link3 = ex.model->FindLink("link3");
  ASSERT_TRUE(link3.has_value());
  ex.targets[0].point.link = *link3;
  const std::vector<bool> held = UnusedJoints(*ex.model, ex.targets);
  ASSERT_EQ(std::count(held.begin(), held.end(), true), 1) << "joint 4 moves only link4 and the tip";
  const BSplineBasis basis = CurvatureBasedBasis(ex.param->curves(), 8);
  auto cp = InitialControlPoints(*ex.model, ex.targets, *ex.param, basis, 1, 1);
  ASSERT_TRUE(cp.ok()) << cp.status().message();
  JointPath path{basis, *cp};
  for (const HessianMode mode : {HessianMode::kExact, HessianMode::kGaussNewton}) {
    auto at = EvaluatePathFit(*ex.model, ex.targets, *ex.param, path, 1e-6, 64, mode, held);
    auto all = EvaluatePathFit(*ex.model, ex.targets, *ex.param, path, 1e-6, 64, mode);
    ASSERT_TRUE(at.ok() && all.ok());
    const int n = static_cast<int>(at->gradient.size());
    for (int u = 0; u < n; ++u) {
      for (int v = 0; v < n; ++v) {
        const bool free = !held[u % 4] && !held[v % 4];
        if (free) {
          EXPECT_NEAR(at->hessian(u, v), all->hessian(u, v), 1e-12 * (1.0 + std::abs(all->hessian(u, v)))) << u << ", " << v;
        } else {
          EXPECT_EQ(at->hessian(u, v), 0.0) << u << ", " << v;
        }
        EXPECT_NEAR(at->ipopt_hessian(u, v), at->hessian(u, v), 1e-9 * (1.0 + std::abs(at->hessian(u, v))))
            << u << ", " << v;
      }
    }
    EXPECT_LT((at->gradient - all->gradient).norm(), 1e-12 * all->gradient.norm());
  }
}

// Stage 1 is not convex: from one start the two methods may settle in
// different minima (planar4's loops: the bounded Newton method 2.166e-4,
// Ipopt 2.061e-4; either may be the lower one). What must hold is that each
// ends at a minimum: the other method, started there, cannot improve it.
TEST(PathFit, BoundedNewtonAndIpoptEndAtMinimaTheOtherCannotImprove) {
  for (auto ex : {testing::Planar4Loops(), testing::Tx90lHello()}) {
    GeometricOptions options;
    options.alpha = 1e-8;
    options.control_points = ex.model->nq() == 4 ? 16 : 24;
    auto newton = FitPath(*ex.model, ex.targets, *ex.param, options);
    ASSERT_TRUE(newton.ok()) << newton.status().message();
    options.solver = GeometricSolver::kIpopt;
    auto ipopt = FitPath(*ex.model, ex.targets, *ex.param, options);
    ASSERT_TRUE(ipopt.ok()) << ipopt.status().message();
    auto ipopt_from_newton = FitPath(*ex.model, ex.targets, *ex.param, options, &newton->path);
    ASSERT_TRUE(ipopt_from_newton.ok()) << ipopt_from_newton.status().message();
    options.solver = GeometricSolver::kBoundedNewton;
    auto newton_from_ipopt = FitPath(*ex.model, ex.targets, *ex.param, options, &ipopt->path);
    ASSERT_TRUE(newton_from_ipopt.ok()) << newton_from_ipopt.status().message();
    EXPECT_GE(ipopt_from_newton->objective, newton->objective * (1 - 1e-6)) << ex.model->name();
    EXPECT_GE(newton_from_ipopt->objective, ipopt->objective * (1 - 1e-6)) << ex.model->name();
    EXPECT_LE(newton_from_ipopt->objective, ipopt->objective * (1 + 1e-9)) << ex.model->name();
  }
}

TEST(PathFit, ControlPointsStayWithinJointLimits) {
  auto ex = testing::Planar4Loops();
  GeometricOptions options;
  options.alpha = 0.0;
  auto result = FitPath(*ex.model, ex.targets, *ex.param, options);
  ASSERT_TRUE(result.ok());
  for (int a = 0; a < result->path.control_points.rows(); ++a) {
    for (int j = 0; j < ex.model->nq(); ++j) {
      EXPECT_GE(result->path.control_points(a, j), ex.model->limits()[j].lower) << a << "," << j;
      EXPECT_LE(result->path.control_points(a, j), ex.model->limits()[j].upper) << a << "," << j;
    }
  }
}

TEST(PathFit, ReachableStrokeIsFollowedClosely) {
  for (const auto& [name, link] : {std::pair<std::string, std::string>{"planar4", "tip"}, {"staubli_tx90l", "tool0"}}) {
    const auto model = testing::LoadOrDie(testing::SourcePath("robots/" + name + ".urdf"));
    const RobotPoint tip{*model->FindLink(link), Eigen::Vector3d::Zero()};
    const Sketch stroke = testing::ReachableStroke(*model, tip, 2.0);
    auto param = SketchParameterization::Create({&stroke}, {1.0});
    ASSERT_TRUE(param.ok());
    GeometricOptions options;
    options.alpha = 0.0;
    options.control_points = 20;
    auto result = FitPath(*model, {MimicTarget{tip, stroke, 1.0}}, *param, options);
    ASSERT_TRUE(result.ok()) << result.status().message();
    const double length = stroke.Length();
    EXPECT_LT(std::sqrt(result->geometric_error), 2e-3 * length) << name << ": RMS error over the stroke";
  }
}

TEST(PathFit, PointOnTheFixedBaseIsRejected) {
  auto ex = testing::Planar4Loops();
  auto result = FitPath(*ex.model, {MimicTarget{RobotPoint{*ex.model->FindLink("base"), Eigen::Vector3d::Zero()}, ex.sketch, 1.0}},
                        *ex.param, GeometricOptions{});
  ASSERT_FALSE(result.ok());
  EXPECT_NE(result.status().message().find("fixed to the robot's base"), std::string::npos) << result.status().message();
}

TEST(PathFit, StopTokenCancels) {
  auto ex = testing::Planar4Loops();
  StopSource stop;
  int reports = 0;
  auto result = FitPath(*ex.model, ex.targets, *ex.param, GeometricOptions{}, nullptr,
                        [&](const ProgressReport&) {
                          if (++reports == 3) stop.RequestStop();
                        },
                        stop.token());
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.status().code(), StatusCode::kCancelled);
}

}  // namespace
}  // namespace sketchmimic

namespace sketchmimic {
namespace {

// Joints on no mimicked point's chain (the G1's legs and right arm under a
// left-hand stroke) only cost smoothness: they are held at the neutral pose,
// and the ones on the chain (waist and left arm) do the work.
TEST(PathFit, JointsThatMoveNoMimickedPointAreHeldAtTheNeutralPose) {
  auto model = testing::LoadOrDie(testing::SourcePath("robots/unitree_g1_29dof.urdf"));
  const int hand = *model->FindLink("left_rubber_hand");
  Sketch arc;
  for (int i = 0; i <= 60; ++i) {
    const double a = 0.05 * i;
    arc.t.push_back(0.05 * i);
    arc.x.push_back(Eigen::Vector3d(0.30 + 0.08 * std::cos(a), 0.15 + 0.08 * std::sin(a), 0.15));
  }
  const std::vector<MimicTarget> targets{MimicTarget{RobotPoint{hand}, arc, 1.0}};
  auto param = SketchParameterization::Create({&targets[0].stroke}, {1.0});
  ASSERT_TRUE(param.ok());
  GeometricOptions options;
  options.alpha = 1e-8;
  auto fit = FitPath(*model, targets, *param, options);
  ASSERT_TRUE(fit.ok()) << fit.status().message();
  EXPECT_LT(std::sqrt(fit->geometric_error), 0.01);
  const Eigen::VectorXd neutral = model->NeutralConfiguration();
  int held = 0, moved = 0;
  for (int j = 0; j < model->nq(); ++j) {
    const std::string& name = model->DofName(j);
    const bool on_chain = name.rfind("waist", 0) == 0 || name.rfind("left_shoulder", 0) == 0 ||
                          name.rfind("left_elbow", 0) == 0 || name.rfind("left_wrist", 0) == 0;
    const Eigen::VectorXd column = fit->path.control_points.col(j);
    if (on_chain) {
      moved += (column.maxCoeff() - column.minCoeff()) > 1e-3;
    } else {
      EXPECT_EQ(column.minCoeff(), neutral[j]) << name;
      EXPECT_EQ(column.maxCoeff(), neutral[j]) << name;
      ++held;
    }
  }
  EXPECT_EQ(held, 29 - 10);  // legs (12) and the right arm (7)
  EXPECT_GT(moved, 3);
}

}  // namespace
}  // namespace sketchmimic
