// Degenerate problems have defined behaviour: a clear error, or a solve that
// does the sensible thing and says so.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>

#include "io/robot_loader.hpp"
#include "solve/certificate.hpp"
#include "solve/sketch_solver.hpp"
#include "support/cli_fixture.hpp"
#include "support/test_support.hpp"
#include "io/sketch_io.hpp"

namespace sketchmimic {
namespace {

using testing::Slurp;

using ::testing::HasSubstr;
using ::testing::Not;

std::shared_ptr<const RobotModel> Planar4() { return testing::LoadOrDie(testing::SourcePath("robots/planar4.urdf")); }

Sketch Loops() {
  auto s = ReadSketchCsv(testing::SourcePath("assets/sketches/planar4_loops.csv"));
  EXPECT_TRUE(s.ok());
  return *s;
}

Sketch Stroke(std::vector<double> t, std::vector<Eigen::Vector3d> x) {
  Sketch s;
  s.source = "test stroke";
  s.t = std::move(t);
  s.x = std::move(x);
  return s;
}

// control_points 0: automatic (from the stroke's turning).
Expected<SolveResult> Solve(std::shared_ptr<const RobotModel> model, const std::string& link, Sketch sketch,
                            double beta = 1.0, int control_points = 0) {
  auto solver = SketchSolver::Create(model, {MimicTarget{RobotPoint{*model->FindLink(link), Eigen::Vector3d::Zero()},
                                                          std::move(sketch), 1.0}});
  if (!solver.ok()) return solver.status();
  SolveOptions o;
  o.geometric.control_points = control_points;
  o.timing.beta = beta;
  o.timing.gamma = 0.01;
  return (*solver)->Solve(o);
}

// planar4 with edits: its URDF text through a regex, its limits as given.
std::shared_ptr<const RobotModel> Planar4Variant(const testing::TempDir& dir, const std::string& pattern,
                                                 const std::string& replacement, const std::string& limits_json) {
  const std::string urdf = std::regex_replace(Slurp(testing::SourcePath("robots/planar4.urdf")),
                                              std::regex(pattern), replacement);
  const std::string path = dir.Write("variant.urdf", urdf);
  RobotLoadOptions o;
  o.limits_path = dir.Write("variant.limits.json", limits_json);
  auto m = LoadRobot(path, o);
  EXPECT_TRUE(m.ok()) << m.status().message();
  return m.ok() ? *m : nullptr;
}

const char* kPlanar4Accelerations = R"("acceleration": {"joint1": 8, "joint2": 12, "joint3": 16, "joint4": 20})";

TEST(Degenerate, SingleSampleStrokeIsRefused) {
  auto r = Solve(Planar4(), "tip", Stroke({0.0}, {Eigen::Vector3d(1, 0, 1)}));
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kInvalidInput);
  EXPECT_THAT(r.status().message(), HasSubstr("at least 2 samples, got 1"));
}

TEST(Degenerate, ZeroLengthStrokeIsRefused) {
  const Eigen::Vector3d p(2, 0, 1);
  auto r = Solve(Planar4(), "tip", Stroke({0, 0.5, 1.0}, {p, p, p}));
  ASSERT_FALSE(r.ok());
  EXPECT_THAT(r.status().message(), HasSubstr("zero length"));
}

TEST(Degenerate, DuplicateTimestampsAreRefusedWithTheirLine) {
  auto s = ParseSketchCsv("t,x,y,z\n0,1,0,1\n0.1,1.1,0,1\n0.1,1.2,0,1\n", "dup.csv");
  ASSERT_FALSE(s.ok());
  EXPECT_THAT(s.status().message(), HasSubstr("dup.csv:4: time must increase"));
}

TEST(Degenerate, TwoSampleStrokeSolves) {
  auto r = Solve(Planar4(), "tip", Stroke({0, 1}, {Eigen::Vector3d(3, 0, 1), Eigen::Vector3d(3.5, 0, 1.5)}));
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_TRUE(r->metrics.feasible);
  EXPECT_LT(r->metrics.geometric_mse, 1e-4);
}

TEST(Degenerate, StrokeWhollyOutOfReachIsFollowedAsCloselyAsPossibleWithAWarning) {
  // 100 m away from a 6 m arm.
  auto r = Solve(Planar4(), "tip", Stroke({0, 1, 2}, {Eigen::Vector3d(100, 0, 100), Eigen::Vector3d(101, 0, 100),
                                                      Eigen::Vector3d(102, 0, 101)}));
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_TRUE(r->metrics.feasible);
  EXPECT_GT(std::sqrt(r->metrics.geometric_mse), 100.0);
  ASSERT_EQ(r->metrics.warnings.size(), 1u);
  EXPECT_THAT(r->metrics.warnings[0], HasSubstr("out of reach"));
  // A reachable stroke has no such warning.
  auto ok = Solve(Planar4(), "tip", Loops());
  ASSERT_TRUE(ok.ok());
  EXPECT_TRUE(ok->metrics.warnings.empty());
}

// A stroke whose nearest path holds every joint still (the G1's head bowed
// far past its waist's 0.52 rad: each control point's IK ends at the same
// limits): the timing stage used to squeeze that nothing into 54 us, with a
// jerk between its samples the certificate then refused while printing only
// ratios under 1. Now refused before timing, naming the point and how far
// it stays; the certificate's refusal names a disagreement between columns.
TEST(Degenerate, AStrokeWhoseNearestPathHoldsStillIsRefusedNamingThePoint) {
  std::vector<double> t;
  std::vector<Eigen::Vector3d> x;
  for (int i = 0; i <= 100; ++i) {
    const double u = 0.5 - 0.5 * std::cos(M_PI * i / 100.0);
    t.push_back(0.02 * i);
    x.emplace_back(0.06 + 0.40 * u, 0.0, 0.40 - 0.35 * u);
  }
  const auto g1 = testing::LoadOrDie(testing::SourcePath("robots/unitree_g1_29dof.urdf"));
  auto r = Solve(g1, "head_link", Stroke(t, x));
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kInvalidInput);
  EXPECT_THAT(r.status().message(), HasSubstr("the path does not move"));
  EXPECT_THAT(r.status().message(), HasSubstr("'head_link'"));
  EXPECT_THAT(r.status().message(), HasSubstr("m (RMS) from it"));
  // Why a result is refused includes its columns' disagreement (the jerk between samples).
  ColumnAgreement a;
  a.ratio = 10.8;
  a.joint = 14;
  a.step = 5e-5;
  a.positions = false;
  const std::string why = DescribeLimits(*g1, LimitRatios{}, a, true);
  EXPECT_THAT(why, HasSubstr("velocities and accelerations disagree: waist_pitch_joint"));
  EXPECT_THAT(why, HasSubstr("jerk limit"));
}

// Strokes of different lengths are mimicked over their common span, and the
// result says so (the editor once cut a 5.9 s stroke to a 2.1 s one silently).
TEST(Degenerate, StrokesOfDifferentLengthsSayWhatIsLeftOut) {
  auto model = Planar4();
  const Sketch loops = Loops();  // 3 s
  Sketch short_one;
  short_one.source = "short";
  for (size_t k = 0; k < loops.size() && loops.t[k] <= 1.0; ++k) {
    short_one.t.push_back(loops.t[k]);
    short_one.x.push_back(loops.x[k] - Eigen::Vector3d(1.5, 0, 0));
  }
  auto solver = SketchSolver::Create(model, {MimicTarget{RobotPoint{*model->FindLink("tip")}, loops, 1.0},
                                             MimicTarget{RobotPoint{*model->FindLink("link3")}, short_one, 1.0}});
  ASSERT_TRUE(solver.ok()) << solver.status().message();
  SolveOptions o;
  o.timing.gamma = 0.01;
  auto r = (*solver)->Solve(o);
  ASSERT_TRUE(r.ok()) << r.status().message();
  ASSERT_FALSE(r->metrics.warnings.empty());
  EXPECT_THAT(r->metrics.warnings.back(), HasSubstr("the strokes cover different times (tip 0.00-3.00 s, link3 0.00-1.00 s)"));
  EXPECT_THAT(r->metrics.warnings.back(), HasSubstr("only their common 1.00 s"));
  // Strokes over the same time have no such warning.
  auto same = SketchSolver::Create(model, {MimicTarget{RobotPoint{*model->FindLink("tip")}, loops, 1.0}});
  ASSERT_TRUE(same.ok());
  EXPECT_EQ(TimeSpanWarning(*model, {MimicTarget{RobotPoint{*model->FindLink("tip")}, loops, 1.0},
                                     MimicTarget{RobotPoint{*model->FindLink("link3")}, loops, 1.0}}),
            "");
}

TEST(Degenerate, PointOnTheFixedBaseIsRefused) {
  auto r = Solve(Planar4(), "base", Loops());
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kInvalidInput);
  EXPECT_THAT(r.status().message(), HasSubstr("point on link 'base' is fixed to the robot's base"));
}

TEST(Degenerate, RobotWithNoMovableJointsIsRefused) {
  testing::TempDir dir;
  auto model = Planar4Variant(dir, "type=\"(revolute|continuous)\"", "type=\"fixed\"", "{}");
  ASSERT_TRUE(model);
  EXPECT_EQ(model->nq(), 0);
  auto r = Solve(model, "tip", Loops());
  ASSERT_FALSE(r.ok());
  EXPECT_THAT(r.status().message(), HasSubstr("has no movable joints"));
}

TEST(Degenerate, MissingInertialsTurnTorqueLimitsOffWithAWarning) {
  testing::TempDir dir;
  auto model = Planar4Variant(dir, "<inertial>[^]*?</inertial>", "", std::string("{") + kPlanar4Accelerations + "}");
  ASSERT_TRUE(model);
  EXPECT_FALSE(model->has_inertials());
  ASSERT_FALSE(model->warnings().empty());
  EXPECT_THAT(model->warnings().back(), HasSubstr("torque limits are unavailable"));
  auto r = Solve(model, "tip", Loops());
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_TRUE(r->metrics.feasible);
  EXPECT_FALSE(r->metrics.torque_checked);
  // Without gravity loads and torque limits the motion is no slower than with them.
  auto with = Solve(Planar4(), "tip", Loops());
  ASSERT_TRUE(with.ok());
  EXPECT_LE(r->metrics.duration, with->metrics.duration * 1.001);
}

TEST(Degenerate, TooWeakToHoldAgainstGravityIsInfeasible) {
  testing::TempDir dir;
  auto model = Planar4Variant(dir, "^$", "",
                              std::string("{") + kPlanar4Accelerations +
                                  R"(, "effort": {"joint1": 1, "joint2": 1, "joint3": 1, "joint4": 1}})");
  ASSERT_TRUE(model);
  for (double beta : {0.0, 1.0}) {
    auto r = Solve(model, "tip", Loops(), beta);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.status().code(), StatusCode::kInfeasible);
    EXPECT_THAT(r.status().message(), HasSubstr("against gravity"));
  }
}

TEST(Degenerate, LimitsTooTightForAnyReasonableMotionAreInfeasible) {
  testing::TempDir dir;
  auto model = Planar4Variant(dir, "^$", "",
                              std::string("{") + kPlanar4Accelerations +
                                  R"(, "velocity": {"joint1": 1e-4, "joint2": 1e-4, "joint3": 1e-4, "joint4": 1e-4}})");
  ASSERT_TRUE(model);
  // 16 control points: a path whose end the joints' torques hold at rest (the
  // automatic 25 end with the arm stretched out, which they cannot hold
  // still, and that is another test's message).
  for (double beta : {0.0, 1.0}) {
    auto r = Solve(model, "tip", Loops(), beta, 16);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.status().code(), StatusCode::kInfeasible);
    EXPECT_THAT(r.status().message(), HasSubstr("the limits are too tight for this path"));
    // Small everywhere: no one place is blamed.
    EXPECT_THAT(r.status().message(), Not(HasSubstr("where the limits allow almost no motion")));
  }
}

TEST(Degenerate, SlowButPossibleLimitsGiveALongFeasibleMotion) {
  testing::TempDir dir;
  auto model = Planar4Variant(dir, "^$", "",
                              std::string("{") + kPlanar4Accelerations +
                                  R"(, "velocity": {"joint1": 0.05, "joint2": 0.05, "joint3": 0.05, "joint4": 0.05}})");
  ASSERT_TRUE(model);
  auto r = Solve(model, "tip", Loops(), 1.0, 16);  // as above: a path held at rest
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_TRUE(r->metrics.feasible);
  EXPECT_GT(r->metrics.duration, 60.0);
}

}  // namespace
}  // namespace sketchmimic
