// Collision proxies: their spheres hold every point of the shape, a point's
// bound never exceeds its exact distance (FCL), and a pair's proxy bound
// never exceeds the pair's exact distance on every shipped robot, with
// obstacles of every kind, at random configurations.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "collision/collision_world.hpp"
#include "collision/convex_hull.hpp"
#include "collision/fcl_distance.hpp"
#include "collision/proxy.hpp"
#include "io/collision_io.hpp"
#include "robot/kinematics.hpp"
#include "support/test_support.hpp"

namespace sketchmimic {
namespace {

using namespace testing;
using Kind = CollisionShape::Kind;

std::vector<CollisionShape> ShapesOfEveryKind() {
  std::vector<CollisionShape> shapes;
  CollisionShape s;
  s.kind = Kind::kSphere;
  s.radius = 0.07;
  shapes.push_back(s);
  s = CollisionShape{};
  s.kind = Kind::kBox;
  s.box_size = Eigen::Vector3d(0.5, 0.04, 0.12);  // long and thin: several spheres
  shapes.push_back(s);
  s.box_size = Eigen::Vector3d(0.1, 0.1, 0.1);
  shapes.push_back(s);
  s = CollisionShape{};
  s.kind = Kind::kCapsule;
  s.radius = 0.03;
  s.length = 0.4;
  shapes.push_back(s);
  s.length = 0.0;  // a capsule of no length is a sphere
  shapes.push_back(s);
  s = CollisionShape{};
  s.kind = Kind::kCylinder;
  s.radius = 0.05;
  s.length = 0.3;
  shapes.push_back(s);
  s.radius = 0.3;  // a disc
  s.length = 0.02;
  shapes.push_back(s);
  std::mt19937_64 rng(5);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 300; ++i) {
    points.emplace_back(0.25 * normal(rng), 0.06 * normal(rng), 0.03 * normal(rng) + 0.1);  // off-centre, skewed
  }
  auto hull = ConvexHullShape(points, "test points");
  EXPECT_TRUE(hull.ok()) << hull.status().message();
  shapes.push_back(*hull);
  return shapes;
}

// Points of the shape: rejection-sampled in its bounding cube, kept where
// the exact signed distance (FCL against a point-sized sphere) is <= 0.
double Exact(const CollisionShape& shape, const Eigen::Vector3d& p) {
  CollisionShape dot;
  dot.kind = Kind::kSphere;
  dot.radius = 1e-9;
  auto a = MakeFclGeometry(shape);
  auto b = MakeFclGeometry(dot);
  EXPECT_TRUE(a.ok() && b.ok());
  return FclDistance(**a, Transform::Identity(), **b, Transform{Eigen::Matrix3d::Identity(), p}).distance;
}

TEST(CollisionProxy, SpheresHoldEveryPointOfTheShape) {
  std::mt19937_64 rng(7);
  for (const CollisionShape& shape : ShapesOfEveryKind()) {
    const ShapeProxy proxy = MakeShapeProxy(shape);
    ASSERT_FALSE(proxy.spheres.empty()) << ShapeKindName(shape.kind);
    EXPECT_LE(proxy.spheres.size(), 12u);
    const double r = shape.BoundingRadius();
    std::uniform_real_distribution<double> u(-r, r);
    int inside = 0;
    for (int trial = 0; trial < 20000 && inside < 2000; ++trial) {
      const Eigen::Vector3d p(u(rng), u(rng), u(rng));
      if (PointLowerBound(shape, proxy, p) > 0.0) continue;  // exact inside test for every kind
      ++inside;
      bool held = false;
      for (const ProxySphere& s : proxy.spheres) held = held || (p - s.center).norm() <= s.radius;
      ASSERT_TRUE(held) << ShapeKindName(shape.kind) << " point " << p.transpose();
    }
    EXPECT_GT(inside, 100) << ShapeKindName(shape.kind);
    for (const Eigen::Vector3d& v : shape.vertices) {  // a hull's corners, exactly
      bool held = false;
      for (const ProxySphere& s : proxy.spheres) held = held || (v - s.center).norm() <= s.radius;
      EXPECT_TRUE(held) << "vertex " << v.transpose();
    }
    // Never looser than the bounding sphere, and for long shapes much tighter.
    const ShapeProxy bounding{{ProxySphere{Eigen::Vector3d::Zero(), r}}, proxy.planes};
    const double overshoot = ProxyOvershoot(shape, proxy), loose = ProxyOvershoot(shape, bounding);
    EXPECT_LE(overshoot, loose + 1e-8) << ShapeKindName(shape.kind);
    if (proxy.spheres.size() > 2) EXPECT_LT(overshoot, 0.5 * loose) << ShapeKindName(shape.kind);
  }
}

TEST(CollisionProxy, PointBoundNeverExceedsTheExactDistance) {
  std::mt19937_64 rng(9);
  for (const CollisionShape& shape : ShapesOfEveryKind()) {
    const ShapeProxy proxy = MakeShapeProxy(shape);
    const double r = shape.BoundingRadius();
    std::uniform_real_distribution<double> u(-2 * r, 2 * r);
    for (int trial = 0; trial < 500; ++trial) {
      const Eigen::Vector3d p(u(rng), u(rng), u(rng));
      const double bound = PointLowerBound(shape, proxy, p), exact = Exact(shape, p);
      if (exact <= 0.0) {
        EXPECT_LE(bound, 1e-9) << ShapeKindName(shape.kind);
        continue;
      }
      EXPECT_LE(bound, exact + 1e-7) << ShapeKindName(shape.kind) << " at " << p.transpose();
      if (shape.kind != Kind::kConvex) EXPECT_NEAR(bound, exact, 1e-6) << ShapeKindName(shape.kind);  // closed forms
    }
  }
}

ObstacleSet ObstaclesOfEveryKind() {
  ObstacleSet set;
  int n = 0;
  for (CollisionShape shape : ShapesOfEveryKind()) {
    shape.frame_from_shape = Transform{Eigen::AngleAxisd(0.4 * n, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix(),
                                       Eigen::Vector3d(0.3 * std::cos(n), 0.3 * std::sin(n), 0.4 + 0.05 * n)};
    set.obstacles.push_back(Obstacle{"obstacle " + std::to_string(++n), shape, "", Eigen::Vector3d::Ones()});
  }
  CollisionShape floor;
  floor.kind = Kind::kPlane;
  floor.normal = Eigen::Vector3d(0.1, 0, 1).normalized();
  floor.offset = -0.3;
  set.obstacles.push_back(Obstacle{"floor", floor, "", Eigen::Vector3d::Ones()});
  return set;
}

// Every pair of every shipped robot, near and far: the proxies' bound is at
// most the exact distance, and close to it often enough to skip GJK.
TEST(CollisionProxy, PairBoundNeverExceedsTheExactDistanceOnShippedRobots) {
  for (const std::string& path : ShippedRobotPaths()) {
    auto model = LoadOrDie(path);
    std::vector<std::string> warnings;
    auto world = LoadCollisionWorld(*model, ObstaclesOfEveryKind(), CollisionOptions{}, &warnings);
    ASSERT_TRUE(world.ok()) << world.status().message();
    RobotData data(*model);
    std::mt19937_64 rng(13);
    PosedShapes poses;
    int checked = 0, screened = 0;
    for (int trial = 0; trial < (model->nq() > 10 ? 20 : 100); ++trial) {
      ASSERT_TRUE(ForwardKinematics(*model, data, RandomConfiguration(*model, rng)).ok());
      (*world)->ShapePoses(*model, data, &poses);
      for (int p = 0; p < static_cast<int>((*world)->pairs().size()); ++p) {
        const double exact = (*world)->Distance(poses, p).distance;
        const double bound = (*world)->LowerBound(poses, p, -1e9);  // no early stop: the whole bound
        // Overlapping pairs: the proxies overlap too (FCL's depth is an
        // estimate, so only the sign is compared there).
        if (exact <= 0.0) {
          ASSERT_LE(bound, 1e-9) << path << " " << (*world)->PairName(p);
        } else {
          ASSERT_LE(bound, exact + 1e-9) << path << " " << (*world)->PairName(p);
        }
        // With an early stop a result above `within` is still a bound.
        const double within = exact - 0.01;
        const double early = (*world)->LowerBound(poses, p, within);
        if (early > within && exact > 0.0) ASSERT_LE(early, exact + 1e-9) << path << " " << (*world)->PairName(p);
        ++checked;
        if (bound > 0.05) ++screened;
      }
    }
    EXPECT_GT(checked, 100) << path;
    EXPECT_GT(screened, checked / 4) << path << ": the proxies rule out too few pairs";
  }
}

}  // namespace
}  // namespace sketchmimic
