// Our GJK against FCL's on every pair of shape kinds (hulls of random points,
// the G1's link hulls) at random poses: the same distance and closest points
// where the shapes are apart, and a refusal (FCL's turn) where they overlap.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "collision/collision_world.hpp"
#include "collision/convex_hull.hpp"
#include "collision/gjk.hpp"
#include "collision/proxy.hpp"
#include "io/collision_io.hpp"
#include "robot/kinematics.hpp"
#include "support/test_support.hpp"

namespace sketchmimic {
namespace {

using namespace testing;
using Kind = CollisionShape::Kind;

std::vector<CollisionShape> Shapes() {
  std::vector<CollisionShape> shapes(5);
  shapes[0].kind = Kind::kSphere;
  shapes[0].radius = 0.05;
  shapes[1].kind = Kind::kBox;
  shapes[1].box_size = Eigen::Vector3d(0.2, 0.05, 0.1);
  shapes[2].kind = Kind::kCapsule;
  shapes[2].radius = 0.03;
  shapes[2].length = 0.2;
  shapes[3].kind = Kind::kCylinder;
  shapes[3].radius = 0.04;
  shapes[3].length = 0.15;
  std::mt19937_64 rng(2);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 80; ++i) points.emplace_back(0.1 * normal(rng), 0.04 * normal(rng), 0.02 * normal(rng));
  shapes[4] = *ConvexHullShape(points, "points");
  return shapes;
}

Transform RandomPose(std::mt19937_64& rng, double spread) {
  std::uniform_real_distribution<double> u(-spread, spread);
  const Eigen::Vector3d axis = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
  return Transform{Eigen::AngleAxisd(3.0 * u(rng) / spread, axis).toRotationMatrix(),
                   Eigen::Vector3d(u(rng), u(rng), u(rng))};
}

// Points of a box's faces or a hull (its vertices and points on the segments
// between them), posed: the closest two of two such sets bound the distance
// from above.
std::vector<Eigen::Vector3d> SampledPoints(const CollisionShape& shape, const Transform& pose) {
  std::vector<Eigen::Vector3d> points;
  if (shape.kind == Kind::kConvex) {
    for (size_t i = 0; i < shape.vertices.size(); ++i) {
      for (size_t j = i; j < shape.vertices.size(); ++j) {
        for (int k = 0; k <= 10; ++k) points.push_back(pose * Eigen::Vector3d(shape.vertices[i] + (shape.vertices[j] - shape.vertices[i]) * (k / 10.0)));
      }
    }
  } else if (shape.kind == Kind::kBox) {
    const int n = 40;
    for (int f = 0; f < 6; ++f) {
      for (int u = 0; u <= n; ++u) {
        for (int w = 0; w <= n; ++w) {
          Eigen::Vector3d l;
          const int axis = f / 2;
          l[axis] = (f % 2 ? 0.5 : -0.5) * shape.box_size[axis];
          l[(axis + 1) % 3] = (u / double(n) - 0.5) * shape.box_size[(axis + 1) % 3];
          l[(axis + 2) % 3] = (w / double(n) - 0.5) * shape.box_size[(axis + 2) % 3];
          points.push_back(pose * l);
        }
      }
    }
  }
  return points;
}

// Where they differ, ours is the nearer and no farther than sampled points
// are: FCL 0.7's GJK overestimates some distances to hulls by up to ~2 mm
// here (its witness point can lie inside the box; on the G1's link hulls up
// to 17.7 mm), ours certifies its distance by the duality gap of its last
// support point.
TEST(Gjk, AgreesWithFclOnEveryPairOfShapeKindsOrIsCloserToTheTruth) {
  const std::vector<CollisionShape> shapes = Shapes();
  std::mt19937_64 rng(4);
  int apart = 0, refused = 0, fcl_farther = 0;
  for (const CollisionShape& a : shapes) {
    for (const CollisionShape& b : shapes) {
      auto ga = MakeFclGeometry(a);
      auto gb = MakeFclGeometry(b);
      ASSERT_TRUE(ga.ok() && gb.ok());
      const std::string kinds = std::string(ShapeKindName(a.kind)) + "/" + ShapeKindName(b.kind);
      for (int trial = 0; trial < 300; ++trial) {
        const Transform pa = RandomPose(rng, 0.25), pb = RandomPose(rng, 0.25);
        const ShapeDistance fcl = FclDistance(**ga, pa, **gb, pb);
        ShapeDistance ours;
        if (!GjkDistance(a, pa, b, pb, &ours)) {  // FCL's turn: overlaps
          EXPECT_LT(fcl.distance, 1e-5) << kinds << ": refused apart";
          ++refused;
          continue;
        }
        ++apart;
        ASSERT_GT(fcl.distance, 0.0) << kinds << ": apart in overlap";
        // The witness points are as far apart as the distance (a stall's bound
        // is a little less).
        EXPECT_NEAR((ours.point_a - ours.point_b).norm(), ours.distance, 1e-9 + 1e-5 * ours.distance);
        EXPECT_NEAR(ours.normal.dot(ours.point_a - ours.point_b), (ours.point_a - ours.point_b).norm(), 1e-12);
        EXPECT_LE(ours.distance, fcl.distance + 1e-7 + 1e-6 * fcl.distance) << kinds;
        if (std::abs(ours.distance - fcl.distance) <= 1e-7 + 1e-6 * fcl.distance) continue;
        ++fcl_farther;
        // Where FCL is farther, sampled points of the two shapes (boxes and
        // hulls: FCL's misses were all on hulls) are never nearer than ours.
        const std::vector<Eigen::Vector3d> sa = SampledPoints(a, pa), sb = SampledPoints(b, pb);
        if (sa.empty() || sb.empty()) continue;
        double sampled = INFINITY;
        for (const Eigen::Vector3d& x : sa) {
          for (const Eigen::Vector3d& y : sb) sampled = std::min(sampled, (x - y).norm());
        }
        EXPECT_LE(ours.distance, sampled + 1e-9) << kinds << ": FCL " << fcl.distance;
      }
    }
  }
  EXPECT_GT(apart, 2000);
  EXPECT_GT(refused, 100);   // overlaps were tried too
  EXPECT_LT(fcl_farther, apart / 100);  // FCL's misses: rare
}

// FCL alone on one pair: the least over its shape pairs (no planes here).
double FclPairDistance(const CollisionWorld& world, const PosedShapes& poses, int pair) {
  const CollisionWorld::Pair& p = world.pairs()[pair];
  int offset_a = 0, offset_b = 0;
  for (int o = 0; o < p.a; ++o) offset_a += static_cast<int>(world.objects()[o].shapes.size());
  for (int o = 0; o < p.b; ++o) offset_b += static_cast<int>(world.objects()[o].shapes.size());
  const CollisionWorld::Object& a = world.objects()[p.a];
  const CollisionWorld::Object& b = world.objects()[p.b];
  double least = INFINITY;
  for (size_t i = 0; i < a.shapes.size(); ++i) {
    for (size_t j = 0; j < b.shapes.size(); ++j) {
      least = std::min(least,
                       FclDistance(*a.fcl[i], poses.shapes[offset_a + i], *b.fcl[j], poses.shapes[offset_b + j]).distance);
    }
  }
  return least;
}

// Every checked pair of the shipped robots at random configurations: the
// world's distance is FCL's, or a nearer one where FCL misses, and FCL's
// depth in overlap.
TEST(Gjk, WorldDistanceIsFclsOrNearerOnShippedRobots) {
  for (const std::string& path : ShippedRobotPaths()) {
    auto model = LoadOrDie(path);
    std::vector<std::string> warnings;
    auto world = LoadCollisionWorld(*model, ObstacleSet{}, CollisionOptions{}, &warnings);
    ASSERT_TRUE(world.ok()) << world.status().message();
    RobotData data(*model);
    std::mt19937_64 rng(6);
    PosedShapes poses;
    int pairs = 0, fcl_farther = 0;
    for (int trial = 0; trial < 20; ++trial) {
      ASSERT_TRUE(ForwardKinematics(*model, data, RandomConfiguration(*model, rng)).ok());
      (*world)->ShapePoses(*model, data, &poses);
      for (int p = 0; p < static_cast<int>((*world)->pairs().size()); ++p) {
        const double fcl = FclPairDistance(**world, poses, p);
        const double ours = (*world)->Distance(poses, p).distance;
        ASSERT_LE(ours, fcl + 1e-7 + 1e-6 * std::abs(fcl)) << path << " " << (*world)->PairName(p);
        if (fcl <= 0.0) ASSERT_NEAR(ours, fcl, 1e-6) << path << " " << (*world)->PairName(p);
        ++pairs;
        if (fcl - ours > 1e-7 + 1e-6 * std::abs(fcl)) ++fcl_farther;
      }
    }
    EXPECT_LT(fcl_farther, pairs / 50 + 1) << path;
  }
}

}  // namespace
}  // namespace sketchmimic
