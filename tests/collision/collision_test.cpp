// Signed distances through FCL against closed forms, convex hulls, the
// distance gradient against finite differences, and the sampled pair list.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>
#include <map>

#include "collision/clearance.hpp"
#include "collision/collision_world.hpp"
#include "collision/convex_hull.hpp"
#include "collision/fcl_distance.hpp"
#include "collision/robot_shapes.hpp"
#include "core/parallel.hpp"
#include "io/collision_io.hpp"
#include "io/mesh_loader.hpp"
#include "robot/kinematics.hpp"
#include "support/test_support.hpp"

namespace sketchmimic {
namespace {

using namespace testing;
using Kind = CollisionShape::Kind;

CollisionShape Sphere(double r) {
  CollisionShape s;
  s.kind = Kind::kSphere;
  s.radius = r;
  return s;
}
CollisionShape Box(const Eigen::Vector3d& size) {
  CollisionShape s;
  s.kind = Kind::kBox;
  s.box_size = size;
  return s;
}
CollisionShape Capsule(double r, double length) {
  CollisionShape s;
  s.kind = Kind::kCapsule;
  s.radius = r;
  s.length = length;
  return s;
}
CollisionShape Plane(const Eigen::Vector3d& normal, double offset) {
  CollisionShape s;
  s.kind = Kind::kPlane;
  s.normal = normal.normalized();
  s.offset = offset;
  return s;
}
Transform At(const Eigen::Vector3d& t, const Eigen::Matrix3d& r = Eigen::Matrix3d::Identity()) {
  return Transform{r, t};
}
ShapeDistance Fcl(const CollisionShape& a, const Transform& ta, const CollisionShape& b, const Transform& tb) {
  auto ga = MakeFclGeometry(a);
  auto gb = MakeFclGeometry(b);
  EXPECT_TRUE(ga.ok() && gb.ok());
  return FclDistance(**ga, ta, **gb, tb);
}
Eigen::Matrix3d Rotation(double angle, const Eigen::Vector3d& axis) {
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

TEST(CollisionDistance, SphereToPlaneIsTheCentreHeightLessTheRadius) {
  const CollisionShape floor = Plane({0, 0, 1}, 0.0);
  for (double z : {1.0, 0.35, 0.0, -0.1}) {
    const ShapeDistance d = PlaneDistance(Sphere(0.25), At({0.3, -2, z}), floor);
    EXPECT_NEAR(d.distance, z - 0.25, 1e-12);
    EXPECT_TRUE(d.point_a.isApprox(Eigen::Vector3d(0.3, -2, z - 0.25)));
    EXPECT_NEAR(d.point_b.z(), 0.0, 1e-12);
    EXPECT_TRUE(d.normal.isApprox(Eigen::Vector3d::UnitZ()));
  }
  // A tilted plane with an offset: free where n . p >= 1.
  const Eigen::Vector3d n = Eigen::Vector3d(1, 1, 0).normalized();
  const ShapeDistance d = PlaneDistance(Sphere(0.5), At({2, 2, 7}), Plane(n, 1.0));
  EXPECT_NEAR(d.distance, n.dot(Eigen::Vector3d(2, 2, 7)) - 1.0 - 0.5, 1e-12);
}

TEST(CollisionDistance, BoxToPlaneIsItsLowestCorner) {
  const CollisionShape floor = Plane({0, 0, 1}, 0.0);
  const Eigen::Vector3d size(0.4, 0.2, 0.1);
  EXPECT_NEAR(PlaneDistance(Box(size), At({0, 0, 1}), floor).distance, 1.0 - 0.05, 1e-12);
  // Tilted 30 degrees about x: the lowest corner sits at z - (0.1 cos30 + 0.05 sin30).
  const double a = M_PI / 6;
  const ShapeDistance d = PlaneDistance(Box(size), At({0, 0, 1}, Rotation(a, Eigen::Vector3d::UnitX())), floor);
  EXPECT_NEAR(d.distance, 1.0 - (0.1 * std::sin(a) + 0.05 * std::cos(a)), 1e-12);
  // Sunk through the floor: negative by the depth of the lowest corner.
  EXPECT_NEAR(PlaneDistance(Box(size), At({0, 0, 0.02}), floor).distance, 0.02 - 0.05, 1e-12);
}

TEST(CollisionDistance, CapsuleToCapsuleIsTheSegmentDistanceLessBothRadii) {
  // Two capsules along z and along x, crossing at a vertical offset of 1 m.
  const CollisionShape a = Capsule(0.1, 2.0);
  const CollisionShape b = Capsule(0.2, 2.0);
  const ShapeDistance d = Fcl(a, At({0, 0, 0}), b, At({0, 1.0, 0}, Rotation(M_PI / 2, Eigen::Vector3d::UnitY())));
  EXPECT_NEAR(d.distance, 1.0 - 0.3, 1e-6);
  EXPECT_TRUE(d.normal.isApprox(-Eigen::Vector3d::UnitY(), 1e-6)) << d.normal.transpose();
  // Parallel and end to end along z: 0.5 m between the segments' ends.
  const ShapeDistance e = Fcl(a, At({0, 0, 0}), b, At({0, 0, 2.5}));
  EXPECT_NEAR(e.distance, 0.5 - 0.3, 1e-6);
  EXPECT_NEAR(e.point_a.z(), 1.1, 1e-6);
  EXPECT_NEAR(e.point_b.z(), 1.3, 1e-6);
}

TEST(CollisionDistance, OverlapGivesTheNegativeDepthAndTheWayOut) {
  // Spheres 1.5 apart with radii 1: 0.5 deep; a moves away along -x.
  const ShapeDistance d = Fcl(Sphere(1.0), At({0, 0, 0}), Sphere(1.0), At({1.5, 0, 0}));
  EXPECT_NEAR(d.distance, -0.5, 1e-6);
  EXPECT_TRUE(d.normal.isApprox(-Eigen::Vector3d::UnitX(), 1e-6)) << d.normal.transpose();
  // Boxes of 1 m overlapping by 0.2 m along y (convex GJK/EPA).
  const ShapeDistance b = Fcl(Box({1, 1, 1}), At({0, 0, 0}), Box({1, 1, 1}), At({0.05, 0.8, 0.1}));
  EXPECT_NEAR(b.distance, -0.2, 1e-6);
  EXPECT_TRUE(b.normal.isApprox(-Eigen::Vector3d::UnitY(), 1e-6)) << b.normal.transpose();
}

TEST(ConvexHull, OfACubesCornersAndInnerPointsIsTheCube) {
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 8; ++i) points.emplace_back(i & 1 ? 0.5 : -0.5, i & 2 ? 0.5 : -0.5, i & 4 ? 0.5 : -0.5);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> inside(-0.4, 0.4);
  for (int i = 0; i < 50; ++i) points.emplace_back(inside(rng), inside(rng), inside(rng));
  auto hull = ConvexHullShape(points, "cube");
  ASSERT_TRUE(hull.ok()) << hull.status().message();
  EXPECT_EQ(hull->vertices.size(), 8u);
  EXPECT_EQ(hull->faces.size(), 12u * 4u);  // triangulated: two per side
  // Same distances as the box itself, to the floor and to a sphere beside it.
  const CollisionShape floor = Plane({0, 0, 1}, 0.0);
  const Transform pose = At({0, 0, 1}, Rotation(0.4, Eigen::Vector3d(1, 2, 3)));
  EXPECT_NEAR(PlaneDistance(*hull, pose, floor).distance, PlaneDistance(Box({1, 1, 1}), pose, floor).distance, 1e-12);
  EXPECT_NEAR(Fcl(*hull, pose, Sphere(0.1), At({1.5, 0.2, 1})).distance,
              Fcl(Box({1, 1, 1}), pose, Sphere(0.1), At({1.5, 0.2, 1})).distance, 1e-6);
}

TEST(ConvexHull, RefusesFlatAndTooFewPoints) {
  auto few = ConvexHullShape({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, "mesh 'tri.stl'");
  ASSERT_FALSE(few.ok());
  EXPECT_EQ(few.status().message(), "mesh 'tri.stl': needs at least 4 vertices for a convex hull, has 3");
  auto flat = ConvexHullShape({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0.5, 0.5, 0}}, "mesh 'flat.stl'");
  ASSERT_FALSE(flat.ok());
  EXPECT_NE(flat.status().message().find("mesh 'flat.stl': has no volume"), std::string::npos)
      << flat.status().message();
}

MeshVertexLoader LoadVertices() {
  return [](const Geometry& g) -> Expected<std::vector<Eigen::Vector3d>> {
    auto mesh = LoadMesh(g.mesh_path, g.mesh_scale);
    if (!mesh.ok()) return mesh.status();
    std::vector<Eigen::Vector3d> out;
    for (const Eigen::Vector3f& p : mesh->positions) out.push_back(p.cast<double>());
    return out;
  };
}

CollisionWorld MakeWorld(const RobotModel& model, const ObstacleSet& obstacles, const CollisionPairs& disabled) {
  std::vector<std::string> warnings;
  auto shapes = RobotCollisionShapes(model, LoadVertices(), &warnings);
  EXPECT_TRUE(shapes.ok()) << shapes.status().message();
  auto world = CollisionWorld::Create(model, *shapes, obstacles, disabled, CollisionOptions{});
  EXPECT_TRUE(world.ok()) << world.status().message();
  return *world;
}

ObstacleSet Floor() {
  ObstacleSet set;
  set.obstacles.push_back(Obstacle{"floor", Plane({0, 0, 1}, 0.0), "", Eigen::Vector3d::Ones()});
  return set;
}

// d(distance)/dq of every pair within 1 m against central differences, at
// random configurations of each shipped robot (meshes as hulls, primitives,
// the floor), where the closest points are unique.
TEST(CollisionWorld, DistanceGradientsMatchFiniteDifferences) {
  for (const std::string& path : ShippedRobotPaths()) {
    auto model = LoadOrDie(path);
    const CollisionWorld world = MakeWorld(*model, Floor(), CollisionPairs{});
    ASSERT_FALSE(world.empty()) << path;
    RobotData data(*model);
    std::mt19937_64 rng(11);
    int checked = 0;
    for (int trial = 0; trial < (model->nq() > 10 ? 2 : 5); ++trial) {
      const Eigen::VectorXd q = RandomConfiguration(*model, rng);
      ASSERT_TRUE(ForwardKinematics(*model, data, q).ok());
      std::vector<PairDistance> near;
      world.Distances(*model, data, 1.0, &near);
      for (const PairDistance& d : near) {
        if (d.distance < 1e-3) continue;  // witness points jump where shapes touch
        Eigen::RowVectorXd gradient(model->nq());
        world.Gradient(*model, data, d, gradient);
        const double h = 1e-5;
        for (int i = 0; i < model->nq(); ++i) {
          Eigen::VectorXd qp = q, qm = q;
          qp[i] += h;
          qm[i] -= h;
          ASSERT_TRUE(ForwardKinematics(*model, data, qp).ok());
          const double dp = world.Distance(*model, data, d.pair).distance;
          ASSERT_TRUE(ForwardKinematics(*model, data, qm).ok());
          const double dm = world.Distance(*model, data, d.pair).distance;
          const double fd = (dp - dm) / (2 * h);
          // Nearly parallel faces of two hulls make a kink (the closest point
          // jumps between corners): skip where the one-sided slopes differ by
          // more than a smooth curvature would make them over h.
          if (std::abs((dp - d.distance) / h - (d.distance - dm) / h) > 2e-5) continue;
          EXPECT_NEAR(gradient[i], fd, 1e-4 * std::max(1.0, std::abs(fd)))
              << path << " " << world.PairName(d.pair) << " dof " << i;
          ++checked;
        }
        ASSERT_TRUE(ForwardKinematics(*model, data, q).ok());
      }
    }
    EXPECT_GT(checked, 20) << path;
  }
}

TEST(CollisionWorld, Planar4LinksBelowTheFloorHaveNegativeDistances) {
  auto model = LoadOrDie(SourcePath("robots/planar4.urdf"));
  const CollisionWorld world = MakeWorld(*model, Floor(), CollisionPairs{});
  RobotData data(*model);
  // Arm straight out along +x at q = 0 (link radius 0.09 at the base): touching
  // the floor through its thickness; pointing down at joint1 = pi/2: deep.
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model->nq());
  q[0] = -M_PI / 2;  // joint axes are -y: a negative angle turns the arm down? find out from FK
  ASSERT_TRUE(ForwardKinematics(*model, data, q).ok());
  const Eigen::Vector3d tip = PointPosition(*model, data, RobotPoint{model->FindLink("link1").value(), {1.5, 0, 0}});
  const double sign = tip.z() < 0 ? 1.0 : -1.0;
  q[0] = sign * -M_PI / 2;
  ASSERT_TRUE(ForwardKinematics(*model, data, q).ok());
  const PairDistance closest = world.Closest(*model, data);
  EXPECT_LT(closest.distance, -1.0) << world.PairName(closest.pair);
  EXPECT_NE(world.PairName(closest.pair).find("/ floor"), std::string::npos);
}

TEST(CollisionPairs, Planar4SkipsAdjacentLinksAndKeepsFoldingPairs) {
  auto model = LoadOrDie(SourcePath("robots/planar4.urdf"));
  std::vector<std::string> warnings;
  auto shapes = RobotCollisionShapes(*model, LoadVertices(), &warnings);
  ASSERT_TRUE(shapes.ok());
  auto pairs = ComputeCollisionPairs(*model, *shapes, 2000, 7, {{"link1", "link4", "user"}});
  ASSERT_TRUE(pairs.ok()) << pairs.status().message();
  std::map<std::pair<std::string, std::string>, std::string> reason;
  for (const DisabledPair& p : pairs->disabled) reason[{p.link_a, p.link_b}] = p.reason;
  EXPECT_EQ(reason[std::make_pair(std::string("link1"), std::string("link2"))], "adjacent");
  EXPECT_EQ(reason[std::make_pair(std::string("link2"), std::string("link3"))], "adjacent");
  EXPECT_EQ(reason[std::make_pair(std::string("link1"), std::string("link4"))], "user");
  // link1 and link3 can fold onto each other within the joint limits: checked.
  EXPECT_EQ(reason.count(std::make_pair(std::string("link1"), std::string("link3"))), 0u);
  // The same seed gives the same file.
  auto again = ComputeCollisionPairs(*model, *shapes, 2000, 7, {{"link1", "link4", "user"}});
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(again->disabled, pairs->disabled);
}


TEST(CollisionWorld, AllowedContactsAreNotCheckedAndUnknownNamesAreRefused) {
  auto model = LoadOrDie(SourcePath("robots/planar4.urdf"));
  std::vector<std::string> warnings;
  auto shapes = RobotCollisionShapes(*model, LoadVertices(), &warnings);
  ASSERT_TRUE(shapes.ok());
  ObstacleSet obstacles = Floor();
  obstacles.obstacles.push_back(Obstacle{"anvil", Box({0.4, 0.4, 0.4}), "", Eigen::Vector3d::Ones()});
  obstacles.obstacles.back().shape.frame_from_shape.translation = Eigen::Vector3d(2.0, 0.0, 0.5);
  auto names = [](const CollisionWorld& world) {
    std::set<std::string> out;
    for (int p = 0; p < static_cast<int>(world.pairs().size()); ++p) out.insert(world.PairName(p));
    return out;
  };
  auto all = CollisionWorld::Create(*model, *shapes, obstacles, CollisionPairs{}, CollisionOptions{});
  ASSERT_TRUE(all.ok()) << all.status().message();
  ASSERT_TRUE(names(*all).count("tip / anvil"));
  ASSERT_TRUE(names(*all).count("link1 / link3"));
  CollisionOptions options;
  options.allowed = {{"tip", "anvil", "scene"}, {"link3", "link1", "scene"}};
  auto allowed = CollisionWorld::Create(*model, *shapes, obstacles, CollisionPairs{}, options);
  ASSERT_TRUE(allowed.ok()) << allowed.status().message();
  EXPECT_FALSE(names(*allowed).count("tip / anvil"));
  EXPECT_FALSE(names(*allowed).count("link1 / link3"));
  EXPECT_TRUE(names(*allowed).count("link4 / anvil"));
  EXPECT_EQ(names(*allowed).size() + 2, names(*all).size());
  options.allowed = {{"tip", "table", "scene"}};
  auto unknown = CollisionWorld::Create(*model, *shapes, obstacles, CollisionPairs{}, options);
  ASSERT_FALSE(unknown.ok());
  EXPECT_EQ(unknown.status().message(),
            "allowed contact tip / table: no link with collision geometry or obstacle is named 'table'");
}

// An obstacle's own margin: its pairs are held to it (distances less its
// extra over the world's margin, bounds likewise), the others to the world's.
TEST(CollisionWorld, AnObstaclesOwnMarginHoldsItsPairsToIt) {
  auto model = LoadOrDie(SourcePath("robots/planar4.urdf"));
  std::vector<std::string> warnings;
  auto shapes = RobotCollisionShapes(*model, LoadVertices(), &warnings);
  ASSERT_TRUE(shapes.ok());
  ObstacleSet plain = Floor();
  plain.obstacles.push_back(Obstacle{"anvil", Box({0.4, 0.4, 0.4}), "", Eigen::Vector3d::Ones()});
  plain.obstacles.back().shape.frame_from_shape.translation = Eigen::Vector3d(2.0, 0.0, 1.5);
  ObstacleSet own = plain;
  own.obstacles.back().margin = 0.05;
  auto a = CollisionWorld::Create(*model, *shapes, plain, CollisionPairs{}, CollisionOptions{});
  auto b = CollisionWorld::Create(*model, *shapes, own, CollisionPairs{}, CollisionOptions{});
  ASSERT_TRUE(a.ok() && b.ok());
  ASSERT_EQ(a->pairs().size(), b->pairs().size());
  RobotData data(*model);
  ASSERT_TRUE(ForwardKinematics(*model, data, model->NeutralConfiguration()).ok());
  PosedShapes pa, pb;
  a->ShapePoses(*model, data, &pa);
  b->ShapePoses(*model, data, &pb);
  int anvil_pairs = 0;
  for (int p = 0; p < static_cast<int>(a->pairs().size()); ++p) {
    const bool anvil = a->PairName(p).find("anvil") != std::string::npos;
    anvil_pairs += anvil;
    const double extra = anvil ? 0.05 - 0.01 : 0.0;
    EXPECT_DOUBLE_EQ(b->PairMargin(p), anvil ? 0.05 : 0.01) << a->PairName(p);
    EXPECT_NEAR(b->Distance(pb, p).distance, a->Distance(pa, p).distance - extra, 1e-12) << a->PairName(p);
    EXPECT_NEAR(b->LowerBound(pb, p, -1e9), a->LowerBound(pa, p, -1e9) - extra, 1e-12) << a->PairName(p);
  }
  EXPECT_GT(anvil_pairs, 0);
}

// A robot standing still in its neutral pose keeps the default margin on every
// pair its NAME.collision.json leaves checked (the G1 is built with its pelvis
// 0.2 mm from its right hip roll link: that pair is skipped as "default").
TEST(CollisionPairs, EveryShippedRobotAtRestKeepsTheDefaultMargin) {
  for (const std::string& path : ShippedRobotPaths()) {
    auto model = LoadOrDie(path);
    std::vector<std::string> warnings;
    auto world = LoadCollisionWorld(*model, ObstacleSet{}, CollisionOptions{}, &warnings);
    ASSERT_TRUE(world.ok()) << world.status().message();
    RobotData data(*model);
    ASSERT_TRUE(ForwardKinematics(*model, data, model->NeutralConfiguration()).ok());
    const PairDistance closest = (*world)->Closest(*model, data);
    EXPECT_GE(closest.distance, CollisionOptions{}.margin) << path << ": " << (*world)->PairName(closest.pair);
  }
}

// The dense check's skipping (conservative advancement) finds the same
// minimum and the same violating samples as measuring every pair everywhere,
// and the per-sample closest pair (the editor's plot) is the same at each.
TEST(Clearance, DenseCheckAgreesWithMeasuringEveryPairAtEverySample) {
  for (const std::string& path : ShippedRobotPaths()) {
    auto model = LoadOrDie(path);
    std::vector<std::string> warnings;
    auto world = LoadCollisionWorld(*model, Floor(), CollisionOptions{}, &warnings);
    ASSERT_TRUE(world.ok()) << world.status().message();
    std::mt19937_64 rng(3);
    const Eigen::VectorXd a = RandomConfiguration(*model, rng), b = RandomConfiguration(*model, rng);
    std::vector<Eigen::VectorXd> q;
    const int n = model->nq() > 10 ? 60 : 400;
    for (int k = 0; k < n; ++k) {
      const double u = static_cast<double>(k) / (n - 1);
      q.push_back(a + (b - a) * (u + 0.1 * std::sin(6 * M_PI * u)));  // there and back again, in places
    }
    const ClearanceReport report = CheckClearance(*model, **world, q, {});
    const ClosestAlong along = ClosestPairAlong(*model, **world, q);
    RobotData data(*model);
    double min = std::numeric_limits<double>::infinity();
    std::vector<int> violations;
    for (int k = 0; k < n; ++k) {
      ASSERT_TRUE(ForwardKinematics(*model, data, q[k]).ok());
      double here = std::numeric_limits<double>::infinity();
      for (int p = 0; p < static_cast<int>((*world)->pairs().size()); ++p) {
        here = std::min(here, (*world)->Distance(*model, data, p).distance);
      }
      // The editor's clearance plot: the closest pair at every sample, exactly.
      ASSERT_NEAR(along.distance[k], here, 1e-12) << path << " sample " << k;
      min = std::min(min, here);
      if (here < report.margin - 1e-4) violations.push_back(k);
    }
    EXPECT_NEAR(report.min_distance, min, 1e-12) << path;
    EXPECT_EQ(report.violations, violations) << path;
    EXPECT_LT(report.distance_queries, static_cast<long>(n * (*world)->pairs().size())) << path << ": nothing skipped";
  }
}

// The dense check runs ranges of samples on the solver's threads: one
// thread and two find the same minimum, at the same sample and pair, and the
// same violating samples (a path through the floor and back).
TEST(Clearance, DenseCheckIsTheSameOnOneAndTwoThreads) {
  auto model = LoadOrDie(SourcePath("robots/planar4.urdf"));
  std::vector<std::string> warnings;
  auto world = LoadCollisionWorld(*model, Floor(), CollisionOptions{}, &warnings);
  ASSERT_TRUE(world.ok()) << world.status().message();
  std::mt19937_64 rng(5);
  const Eigen::VectorXd a = RandomConfiguration(*model, rng), b = RandomConfiguration(*model, rng);
  std::vector<Eigen::VectorXd> q;
  std::vector<double> times;
  const int n = 1300;
  for (int k = 0; k < n; ++k) {
    const double u = static_cast<double>(k) / (n - 1);
    q.push_back(a + (b - a) * (u + 0.1 * std::sin(6 * M_PI * u)));
    times.push_back(1e-3 * k);
  }
  const int saved = SolverThreads();
  SetSolverThreads(1);
  const ClearanceReport one = CheckClearance(*model, **world, q, times);
  SetSolverThreads(2);
  const ClearanceReport two = CheckClearance(*model, **world, q, times);
  SetSolverThreads(saved);
  EXPECT_FALSE(one.violations.empty()) << "the path dips through the floor";
  EXPECT_EQ(one.min_distance, two.min_distance);
  EXPECT_EQ(one.min_sample, two.min_sample);
  EXPECT_EQ(one.min_time, two.min_time);
  EXPECT_EQ(one.min_pair, two.min_pair);
  EXPECT_EQ(one.violations, two.violations);
}

// The editor's floor: under planar4's base box, under the G1's feet (not
// through its pelvis, the link fixed to the world), and the feet it stands on
// may touch it while every other link keeps the margin.
TEST(CollisionWorld, SceneFloorLiesUnderTheRobotAndItsFeetMayTouchIt) {
  for (const char* robot : {"robots/planar4.urdf", "robots/unitree_g1_29dof.urdf"}) {
    auto model = LoadOrDie(SourcePath(robot));
    std::vector<std::string> warnings;
    auto shapes = LoadRobotCollisionShapes(*model, &warnings);
    ASSERT_TRUE(shapes.ok());
    const Obstacle floor = FloorObstacle(*model, *shapes);
    auto pairs = LoadCollisionPairsFor(*model, *shapes, &warnings);
    ASSERT_TRUE(pairs.ok());
    CollisionSettings c;
    auto world = SceneCollisionWorld(*model, *shapes, *pairs, c);
    ASSERT_TRUE(world.ok()) << world.status().message();
    std::set<std::string> names;
    for (int p = 0; p < static_cast<int>((*world)->pairs().size()); ++p) names.insert((*world)->PairName(p));
    RobotData data(*model);
    ASSERT_TRUE(ForwardKinematics(*model, data, model->NeutralConfiguration()).ok());
    const PairDistance closest = (*world)->Closest(*model, data);
    EXPECT_GE(closest.distance, c.margin) << robot << ": " << (*world)->PairName(closest.pair);
    if (model->nq() > 10) {
      EXPECT_LT(floor.shape.offset, -0.7) << "the G1's floor is under its feet";
      EXPECT_FALSE(names.count("left_ankle_roll_link / floor"));
      EXPECT_FALSE(names.count("right_ankle_roll_link / floor"));
      EXPECT_TRUE(names.count("left_knee_link / floor"));
      EXPECT_TRUE(names.count("left_rubber_hand / floor"));
    } else {
      EXPECT_NEAR(floor.shape.offset, -0.3, 1e-9) << "planar4's base box reaches 0.3 m below its origin";
      EXPECT_TRUE(names.count("tip / floor"));
    }
  }
}

// Regressions (issue 24, items 3, 4, 11): an obstacle the robot is inside in
// every pose was dropped as "always near" (a robot inside a box was
// "collision-free"); a link fixed to the world was never checked against an
// obstacle; an obstacle named like a link took that link's skipped pairs; an
// overlap's depth from MPR was 672 mm for a 0.1 m box.
TEST(CollisionWorld, ObstaclesNearInEveryPoseAreCheckedAndNamedUpFront) {
  auto model = LoadOrDie(SourcePath("robots/planar4.urdf"));
  std::vector<std::string> warnings;
  auto shapes = RobotCollisionShapes(*model, LoadVertices(), &warnings);
  ASSERT_TRUE(shapes.ok());
  const auto create = [&](const std::vector<Obstacle>& list, const CollisionOptions& o = CollisionOptions{}) {
    ObstacleSet set;
    set.source_path = "scene.obstacles.json";
    set.obstacles = list;
    return CollisionWorld::Create(*model, *shapes, set, CollisionPairs{}, o);
  };
  Obstacle crate{"crate", Box({20, 20, 20}), "", Eigen::Vector3d::Ones()};
  auto inside = create({crate});
  ASSERT_TRUE(inside.ok());
  EXPECT_GE(inside->always_colliding().size(), 5u);
  EXPECT_EQ(inside->always_colliding().front(), "base / crate") << "the fixed base is checked too";
  for (double margin : {0.01, 0.0}) {
    CollisionOptions o;
    o.margin = margin;
    auto w = create({crate}, o);
    ASSERT_TRUE(w.ok());
    const std::vector<Eigen::VectorXd> q = {model->NeutralConfiguration()};
    EXPECT_FALSE(CheckClearance(*model, *w, q, {}).clear()) << "margin " << margin;
  }
  // The same box named like a link is refused, whatever that link's pairs.
  Obstacle named = crate;
  named.name = "link3";
  auto refused = create({named});
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.status().message(),
            "scene.obstacles.json: obstacle 'link3' has the name of a link of robot 'planar4': give it another name");
  // A support plane under the base holds the base; the arm's links stay checked.
  Obstacle floor{"floor", Plane({0, 0, 1}, -0.3), "", Eigen::Vector3d::Ones(), /*support=*/true};
  auto standing = create({floor});
  ASSERT_TRUE(standing.ok());
  EXPECT_TRUE(standing->always_colliding().empty());
  std::set<std::string> checked, supported;
  for (int p = 0; p < static_cast<int>(standing->pairs().size()); ++p) checked.insert(standing->PairName(p));
  for (const DisabledPair& p : standing->skipped()) {
    if (p.reason == "support") supported.insert(p.link_a + " / " + p.link_b);
  }
  EXPECT_TRUE(supported.count("base / floor"));
  EXPECT_TRUE(checked.count("tip / floor"));
  EXPECT_TRUE(checked.count("link2 / floor"));
  // The reported depth of a 0.1 m box inside link1 (a 0.09 m cylinder): at most
  // the shortest way out, 0.05 + 0.09 m.
  Obstacle small{"small", Box({0.1, 0.1, 0.1}), "", Eigen::Vector3d::Ones()};
  small.shape.frame_from_shape.translation = Eigen::Vector3d(0.75, 0.0, 0.0);
  auto overlap = create({small});
  ASSERT_TRUE(overlap.ok());
  RobotData data(*model);
  ASSERT_TRUE(ForwardKinematics(*model, data, model->NeutralConfiguration()).ok());
  const ClearanceReport r = CheckClearance(*model, *overlap, {model->NeutralConfiguration()}, {});
  EXPECT_FALSE(r.clear());
  EXPECT_LT(r.min_distance, -0.05);
  EXPECT_GE(r.min_distance, -0.14 - 1e-9) << r.min_pair;
}


// The command line and a scene build their worlds from one CollisionSettings
// through one builder: the same pairs in the same order. They differ only in
// a contact allowed with a floor that is off: a scene keeps it for when the
// floor is back; the command line refuses it as an unknown name (a typo).
TEST(CollisionWorld, TheCommandLineAndASceneBuildTheSameWorldFromOneSettings) {
  auto model = LoadOrDie(SourcePath("robots/planar4.urdf"));
  std::vector<std::string> warnings;
  auto shapes = LoadRobotCollisionShapes(*model, &warnings);
  ASSERT_TRUE(shapes.ok());
  auto pairs = LoadCollisionPairsFor(*model, *shapes, &warnings);
  ASSERT_TRUE(pairs.ok());
  Obstacle crate;
  crate.name = "crate";
  crate.shape.kind = CollisionShape::Kind::kBox;
  crate.shape.box_size = Eigen::Vector3d(0.4, 0.4, 0.4);
  crate.shape.frame_from_shape.translation = Eigen::Vector3d(2.5, 0.0, 1.0);
  CollisionSettings c;
  c.obstacles = {crate};
  c.allowed = {{"tip", "crate", "scene"}};
  auto from_files = LoadCollisionWorld(*model, c, &warnings, "crate.obstacles.json");
  auto from_scene = SceneCollisionWorld(*model, *shapes, *pairs, c);
  ASSERT_TRUE(from_files.ok()) << from_files.status().message();
  ASSERT_TRUE(from_scene.ok()) << from_scene.status().message();
  ASSERT_EQ((*from_files)->pairs().size(), (*from_scene)->pairs().size());
  for (int p = 0; p < static_cast<int>((*from_scene)->pairs().size()); ++p) {
    EXPECT_EQ((*from_files)->PairName(p), (*from_scene)->PairName(p));
  }

  c.floor = false;
  c.allowed = {{"tip", "floor", "scene"}};
  EXPECT_TRUE(SceneCollisionWorld(*model, *shapes, *pairs, c).ok());
  auto typo = LoadCollisionWorld(*model, c, &warnings, "crate.obstacles.json");
  ASSERT_FALSE(typo.ok());
  EXPECT_NE(typo.status().message().find("floor"), std::string::npos) << typo.status().message();
}

}  // namespace
}  // namespace sketchmimic
