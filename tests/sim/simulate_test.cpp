// Replaying in MuJoCo (sim/simulate.hpp): every shipped scene's certified
// result is tracked within the thresholds without a contact; the same
// motion at twice its speed is not, and the report says what failed first;
// the reference between samples is the quintic through them.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "io/collision_io.hpp"
#include "io/scene_replay.hpp"
#include "sim/reference.hpp"
#include "sim/simulate.hpp"
#include "support/test_support.hpp"

namespace sketchmimic {
namespace {

using testing::SourcePath;
using ::testing::HasSubstr;

// A shipped scene's stored result (nothing when it has none).
struct Replay {
  SceneReplay scene;
  std::vector<SimulatedPoint> points;
  bool solved = false;
};

Replay LoadReplay(const std::string& name) {
  Replay r;
  auto scene = LoadSceneReplay(SourcePath("assets/scenes/" + name + ".scene.json"));
  if (!scene.ok()) {
    EXPECT_THAT(scene.status().message(), HasSubstr("no solved result")) << name;
    return r;
  }
  r.scene = std::move(scene).value();
  r.points = r.scene.SimulatedPoints();
  r.solved = true;
  return r;
}

std::vector<std::string> ShippedScenes() {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(SourcePath("assets/scenes"))) {
    const std::string file = e.path().filename().string();
    const std::string suffix = ".scene.json";
    if (file.size() > suffix.size() && file.compare(file.size() - suffix.size(), suffix.size(), suffix) == 0) {
      names.push_back(file.substr(0, file.size() - suffix.size()));
    }
  }
  std::sort(names.begin(), names.end());
  return names;
}

TEST(Simulate, EveryShippedScenesResultIsTrackedWithoutAContact) {
  int replayed = 0;
  for (const std::string& name : ShippedScenes()) {
    SCOPED_TRACE(name);
    const Replay r = LoadReplay(name);
    if (!r.solved) continue;  // a scene shipped unsolved (planar4_loops_music): nothing certified
    ++replayed;
    ASSERT_TRUE(r.scene.world) << "every shipped scene checks collisions";
    auto report = SimulateTrajectory(*r.scene.model, *r.scene.world, r.scene.planned, r.points, SimulateOptions{});
    ASSERT_TRUE(report.ok()) << report.status().message();
    EXPECT_TRUE(report->tracked) << report->first_failure;
    EXPECT_TRUE(report->contacts.empty()) << report->contacts.front().pair;
    EXPECT_FALSE(report->unstable);
    EXPECT_EQ(report->points.size(), r.points.size());
    for (const JointTracking& j : report->joints) {
      EXPECT_LE(j.max_error, 0.02) << j.joint;
      EXPECT_LE(j.settle_error, 0.005) << j.joint;
    }
    for (const PointDrift& p : report->points) {
      EXPECT_LE(p.max_drift, 0.01) << p.name;
      // The replay stays as close to the stroke as the plan, within the drift.
      EXPECT_LE(p.stroke_simulated, p.stroke_planned + p.max_drift + 1e-9) << p.name;
    }
    EXPECT_NEAR(report->duration, r.scene.planned.t.back(), 1e-9);
  }
  EXPECT_GE(replayed, 4);
}

TEST(Simulate, AMotionAtTwiceItsSpeedIsNotTrackedAndTheReportSaysWhatFailedFirst) {
  const Replay r = LoadReplay("planar4_loops");
  ASSERT_TRUE(r.solved && r.scene.world);
  auto report = SimulateTrajectory(*r.scene.model, *r.scene.world, SpeedUp(r.scene.planned, 2.0), r.points, SimulateOptions{});
  ASSERT_TRUE(report.ok()) << report.status().message();
  EXPECT_FALSE(report->tracked);
  ASSERT_FALSE(report->failures.empty());
  EXPECT_EQ(report->first_failure, report->failures.front());
  double saturated = 0.0, worst = 0.0;
  for (const JointTracking& j : report->joints) {
    saturated = std::max(saturated, j.saturated_share);
    worst = std::max(worst, j.max_error);
  }
  EXPECT_GT(saturated, 0.05) << "4x the accelerations need more torque than the motors have";
  EXPECT_GT(worst, 0.02);
}

TEST(Simulate, ComputedTorqueTracksTheCertifiedResultToo) {
  const Replay r = LoadReplay("tx90l_hello");
  ASSERT_TRUE(r.solved && r.scene.world);
  SimulateOptions o;
  o.controller = TrackingController::kComputedTorque;
  auto report = SimulateTrajectory(*r.scene.model, *r.scene.world, r.scene.planned, r.points, o);
  ASSERT_TRUE(report.ok()) << report.status().message();
  EXPECT_TRUE(report->tracked) << report->first_failure;
  EXPECT_EQ(report->controller, "computed-torque");
}

TEST(Simulate, WithoutFeedbackGainsADisturbedMotionDrifts) {
  // kp = kd = 0: feedforward alone; joint friction the planner does not
  // model (the URDF's <dynamics>) is then never compensated.
  const Replay r = LoadReplay("planar4_loops");
  ASSERT_TRUE(r.solved && r.scene.world);
  RobotDescription d = r.scene.model->description();
  for (Joint& j : d.joints) {
    if (j.dof >= 0) j.friction = 5.0;
  }
  const RobotModel rough(std::move(d));
  SimulateOptions open_loop;
  open_loop.kp = open_loop.kd = 0.0;
  auto drifted = SimulateTrajectory(rough, CollisionWorld(), r.scene.planned, r.points, open_loop);
  ASSERT_TRUE(drifted.ok()) << drifted.status().message();
  EXPECT_FALSE(drifted->tracked);
  auto held = SimulateTrajectory(rough, CollisionWorld(), r.scene.planned, r.points, SimulateOptions{});
  ASSERT_TRUE(held.ok());
  double open = 0.0, closed = 0.0;
  for (size_t j = 0; j < held->joints.size(); ++j) {
    open = std::max(open, drifted->joints[j].max_error);
    closed = std::max(closed, held->joints[j].max_error);
  }
  EXPECT_LT(closed, 0.2 * open);
}

TEST(Simulate, AContactOurModelDoesNotAllowIsReportedWithItsPairTimeAndDepth) {
  // A wall the plan never heard of, through the point's first position.
  const Replay r = LoadReplay("planar4_loops");
  ASSERT_TRUE(r.solved);
  Obstacle wall;
  wall.name = "wall";
  wall.shape.kind = CollisionShape::Kind::kBox;
  wall.shape.box_size = Eigen::Vector3d(0.2, 10.0, 10.0);
  // Through the arm's first pose, so that it collides from the start.
  RobotData data(*r.scene.model);
  ASSERT_TRUE(ForwardKinematics(*r.scene.model, data, r.scene.planned.q.row(0).transpose()).ok());
  wall.shape.frame_from_shape.translation = PointPosition(*r.scene.model, data, r.points.front().point);
  std::vector<std::string> warnings;
  CollisionOptions options;
  options.self = false;
  auto world = LoadCollisionWorld(*r.scene.model, ObstacleSet{"", {wall}}, options, &warnings);
  ASSERT_TRUE(world.ok()) << world.status().message();
  auto report = SimulateTrajectory(*r.scene.model, **world, r.scene.planned, r.points, SimulateOptions{});
  ASSERT_TRUE(report.ok()) << report.status().message();
  ASSERT_FALSE(report->contacts.empty());
  EXPECT_THAT(report->contacts.front().pair, HasSubstr("wall"));
  EXPECT_GT(report->contacts.front().max_depth, 0.001);
  EXPECT_FALSE(report->tracked);
  EXPECT_THAT(report->first_failure, HasSubstr("contact"));
}

TEST(TrackingReference, IsTheQuinticThroughTheSamples) {
  // q(t) = t^5 - 2 t^3 + t: a quintic, reproduced exactly between samples.
  auto q = [](double t) { return std::pow(t, 5) - 2 * std::pow(t, 3) + t; };
  auto qd = [](double t) { return 5 * std::pow(t, 4) - 6 * t * t + 1; };
  auto qdd = [](double t) { return 20 * std::pow(t, 3) - 12 * t; };
  auto model = testing::LoadOrDie(SourcePath("robots/planar4.urdf"));
  SampledTrajectory s;
  s.joint_names = model->DofNames();
  const int n = 5;
  s.q = s.qd = s.qdd = Eigen::MatrixXd::Zero(n, model->nq());
  for (int k = 0; k < n; ++k) {
    const double t = 0.3 * k;
    s.t.push_back(t);
    s.q(k, 1) = q(t);
    s.qd(k, 1) = qd(t);
    s.qdd(k, 1) = qdd(t);
  }
  auto ref = TrackingReference::Create(*model, s);
  ASSERT_TRUE(ref.ok()) << ref.status().message();
  Eigen::VectorXd a, b, c;
  for (double t : {0.0, 0.1, 0.45, 0.61, 1.19}) {
    ref->Evaluate(t, a, b, c);
    EXPECT_NEAR(a[1], q(t), 1e-12) << t;
    EXPECT_NEAR(b[1], qd(t), 1e-10) << t;
    EXPECT_NEAR(c[1], qdd(t), 1e-8) << t;
  }
  ref->Evaluate(5.0, a, b, c);  // held at the last pose, at rest
  EXPECT_NEAR(a[1], q(1.2), 1e-12);
  EXPECT_EQ(b.norm(), 0.0);
  EXPECT_EQ(c.norm(), 0.0);
}

TEST(TrackingReference, RefusesTooFewSamplesAndTimesThatDoNotIncrease) {
  auto model = testing::LoadOrDie(SourcePath("robots/planar4.urdf"));
  SampledTrajectory s;
  s.joint_names = model->DofNames();
  s.t = {0.0};
  s.q = s.qd = s.qdd = Eigen::MatrixXd::Zero(1, model->nq());
  EXPECT_THAT(testing::RefusalMessage(TrackingReference::Create(*model, s)), HasSubstr("at least two samples"));
  s.t = {0.0, 0.0};
  s.q = s.qd = s.qdd = Eigen::MatrixXd::Zero(2, model->nq());
  EXPECT_THAT(testing::RefusalMessage(TrackingReference::Create(*model, s)), HasSubstr("increase"));
}

}  // namespace
}  // namespace sketchmimic
