// Stage 1's clearance term: its value against the plain sum over every pair
// (the cached distance bounds must never drop a pair that is within the
// target), over a sequence of small and large steps as a solver takes them,
// and its gradient against central differences of the value.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "collision/collision_world.hpp"
#include "geometric/collision_term.hpp"
#include "io/collision_io.hpp"
#include "robot/kinematics.hpp"
#include "support/test_support.hpp"

namespace sketchmimic {
namespace {

using namespace testing;

std::shared_ptr<const CollisionWorld> WorldWithFloor(const RobotModel& model, double height = 0.0,
                                                     double margin = 0.01) {
  ObstacleSet floor;
  CollisionShape plane;
  plane.kind = CollisionShape::Kind::kPlane;
  plane.normal = Eigen::Vector3d::UnitZ();
  plane.offset = height;
  floor.obstacles.push_back(Obstacle{"floor", plane, "", Eigen::Vector3d::Ones(), /*support=*/true});
  std::vector<std::string> warnings;
  CollisionOptions options;
  options.margin = margin;
  auto world = LoadCollisionWorld(model, floor, options, &warnings);
  EXPECT_TRUE(world.ok()) << world.status().message();
  return world.ok() ? *world : nullptr;
}

// The term's definition, pair by pair at every point, with no caching.
double PlainValue(const RobotModel& model, const CollisionWorld& world, const CollocationBasis& colloc,
                  const Eigen::MatrixXd& cp, double target, double weight) {
  RobotData data(model);
  Eigen::VectorXd q;
  double sum = 0.0;
  for (int i = 0; i < static_cast<int>(colloc.s.size()); ++i) {
    colloc.Evaluate(cp, i, &q);
    EXPECT_TRUE(ForwardKinematics(model, data, q).ok());
    for (int p = 0; p < static_cast<int>(world.pairs().size()); ++p) {
      const double d = world.Distance(model, data, p).distance;
      if (d <= target) sum += std::pow(target - d, 3);
    }
  }
  return weight * sum / static_cast<double>(colloc.s.size());
}

// Every pair within `target` at a point of `cp` has distances at `plus` and
// `minus` (cp moved by +-h in one entry) whose one-sided differences agree.
bool EveryPairSmooth(const RobotModel& model, const CollisionWorld& world, const CollocationBasis& colloc,
                     const Eigen::MatrixXd& cp, const Eigen::MatrixXd& plus, const Eigen::MatrixXd& minus,
                     double target) {
  RobotData data(model);
  Eigen::VectorXd q, qp, qm;
  std::vector<PairDistance> near;
  for (int i = 0; i < static_cast<int>(colloc.s.size()); ++i) {
    colloc.Evaluate(cp, i, &q);
    colloc.Evaluate(plus, i, &qp);
    colloc.Evaluate(minus, i, &qm);
    if (qp == q && qm == q) continue;
    EXPECT_TRUE(ForwardKinematics(model, data, q).ok());
    world.Distances(model, data, target, &near);
    for (const PairDistance& d : near) {
      EXPECT_TRUE(ForwardKinematics(model, data, qp).ok());
      const double dp = world.Distance(model, data, d.pair).distance;
      EXPECT_TRUE(ForwardKinematics(model, data, qm).ok());
      const double dm = world.Distance(model, data, d.pair).distance;
      if (std::abs((dp - d.distance) - (d.distance - dm)) > 1e-3 * std::abs(dp - dm) + 1e-13) return false;
    }
  }
  return true;
}

Eigen::MatrixXd RandomControlPoints(const RobotModel& model, int n, std::mt19937_64& rng) {
  Eigen::MatrixXd cp(n, model.nq());
  for (int a = 0; a < n; ++a) cp.row(a) = RandomConfiguration(model, rng).transpose();
  return cp;
}

class ShippedCollisionTerm : public ::testing::TestWithParam<std::string> {};

TEST_P(ShippedCollisionTerm, CachedValueIsThePlainSumAfterEverySortOfStep) {
  auto model = LoadOrDie(SourcePath(GetParam()));
  auto world = WorldWithFloor(*model);
  ASSERT_TRUE(world);
  const BSplineBasis basis = BSplineBasis::Uniform(8);
  const std::vector<double> s = UniformParameters(model->nq() > 10 ? 12 : 40);
  CollisionTerm term(*model, *world, basis, s, world->options().margin);
  term.set_weight(1.0);
  const CollocationBasis colloc = CollocationBasis::Create(basis, s);
  std::mt19937_64 rng(5);
  std::normal_distribution<double> normal;
  Eigen::MatrixXd cp = RandomControlPoints(*model, 8, rng);
  int active = 0;
  // Steps from 1e-5 to 0.3 rad, as Newton and its line search take them:
  // small ones reuse the bounds, large ones renew them.
  for (double step : {0.0, 1e-5, 1e-3, 3e-3, 0.01, 1e-4, 0.03, 0.1, 0.3, 1e-3, 0.003, 0.0}) {
    Eigen::MatrixXd next = cp;
    for (Eigen::Index k = 0; k < next.size(); ++k) next.data()[k] += step * normal(rng);
    cp = next;
    const double plain = PlainValue(*model, *world, colloc, cp, term.target(), 1.0);
    EXPECT_NEAR(term.Value(cp), plain, 1e-12 * std::max(1.0, plain)) << GetParam() << " step " << step;
    if (plain > 0.0) ++active;
  }
  EXPECT_GT(active, 3) << "the random paths should come within the target somewhere";
}

// Where shapes overlap, the depth comes from FCL's contact query, which is
// approximate; the gradient is checked where every pair is apart (exact GJK
// distances), with a wide margin (0.2 m) and a floor below the base so that
// many pairs are within the target.
TEST_P(ShippedCollisionTerm, GradientMatchesCentralDifferencesOfTheValue) {
  auto model = LoadOrDie(SourcePath(GetParam()));
  auto world = WorldWithFloor(*model, model->nq() > 10 ? -0.9 : -0.3, 0.2);  // the G1's feet are 0.8 m below its pelvis
  ASSERT_TRUE(world);
  const BSplineBasis basis = BSplineBasis::Uniform(6);
  const std::vector<double> s = UniformParameters(model->nq() > 10 ? 8 : 30);
  CollisionTerm term(*model, *world, basis, s, world->options().margin);
  term.set_weight(1.0);
  const CollocationBasis colloc = CollocationBasis::Create(basis, s);
  std::mt19937_64 rng(9);
  const int nq = model->nq();
  Eigen::MatrixXd cp;
  std::normal_distribution<double> normal;
  for (int draw = 0; draw < 500; ++draw) {  // a path along which no two shapes overlap, and some come near
    if (nq <= 6) {
      cp = RandomControlPoints(*model, 6, rng);
    } else {  // 29 random joints put the G1's arms through its legs: stay near its neutral pose
      cp = model->NeutralConfiguration().transpose().replicate(6, 1);
      for (Eigen::Index k = 0; k < cp.size(); ++k) cp.data()[k] += 0.2 * normal(rng);
    }
    bool apart = term.Value(cp) > 0.0;
    RobotData data(*model);
    Eigen::VectorXd q;
    for (int i = 0; i < static_cast<int>(s.size()) && apart; ++i) {
      colloc.Evaluate(cp, i, &q);
      ASSERT_TRUE(ForwardKinematics(*model, data, q).ok());
      apart = world->Closest(*model, data).distance > 1e-3;  // limits aside: the term does not need them
    }
    if (apart) break;
    cp.resize(0, 0);
  }
  ASSERT_GT(cp.size(), 0) << "no random path without overlaps";
  Eigen::VectorXd grad = Eigen::VectorXd::Zero(cp.size());
  ASSERT_TRUE(term.AddDerivatives(cp, grad, [](int, int, const Eigen::MatrixXd&) {}));
  ASSERT_GT(grad.norm(), 0.0) << "nothing within the target: the test checks nothing";
  // GJK's distances carry ~1e-13 m of noise: h = 1e-5 keeps it below the
  // tolerance in the differences.
  const double h = 1e-5;
  int checked = 0;
  for (int a = 0; a < cp.rows(); ++a) {
    for (int j = 0; j < nq; ++j) {
      Eigen::MatrixXd plus = cp, minus = cp;
      plus(a, j) += h;
      minus(a, j) -= h;
      // Where two hulls' closest features switch, a pair's distance has a
      // kink (the G1's head and elbow hulls: a local maximum of the distance
      // 0.2 m apart): skip entries where some pair within the target has
      // one-sided differences that disagree beyond smooth curvature.
      if (!EveryPairSmooth(*model, *world, colloc, cp, plus, minus, term.target())) continue;
      const double fp = term.Value(plus), fm = term.Value(minus);
      const double fd = (fp - fm) / (2 * h);
      // GJK stops when the distance has converged (to 1e-10 m); its witness
      // points, and so the gradient's normal, are first-order in the
      // remaining error: on the G1's cylinders and nearly flat hull facets
      // d(distance)/dq comes out within ~3e-5 relative (measured against
      // differences of the distance itself): 1e-4 allows for that and
      // nothing more.
      EXPECT_NEAR(grad[a * nq + j], fd, 1e-4 * std::max(1e-3, std::abs(fd))) << GetParam() << " cp " << a << " dof " << j;
      ++checked;
    }
  }
  EXPECT_GT(checked, static_cast<int>(cp.size()) / 3);
}

INSTANTIATE_TEST_SUITE_P(Robots, ShippedCollisionTerm,
                         ::testing::Values("robots/planar4.urdf", "robots/staubli_tx90l.urdf", "robots/unitree_g1_29dof.urdf"),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           return info.param.find("planar4") != std::string::npos ? std::string("planar4")
                                  : info.param.find("tx90l") != std::string::npos ? std::string("tx90l")
                                                                                   : std::string("g1");
                         });

}  // namespace
}  // namespace sketchmimic
