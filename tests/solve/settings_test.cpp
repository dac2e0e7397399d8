// One settings type (solve/settings.hpp): its defaults are the ones every
// holder starts from, its validation names the setting, its conversion sets
// what the solver reads, and its planning model is the one the CLI and the
// editor plan with.
#include "solve/settings.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "io/scene_io.hpp"
#include "support/test_support.hpp"

namespace sketchmimic {
namespace {

using ::testing::HasSubstr;

TEST(Settings, TheDefaultsAreThePapersWeightsAndEveryGuaranteeOn) {
  const SolveSettings s;
  EXPECT_EQ(s.alpha, 1e-8);
  EXPECT_EQ(s.beta, 1.0);
  EXPECT_EQ(s.gamma, 0.01);
  EXPECT_EQ(s.control_points, 0);
  EXPECT_EQ(s.limit_scale, 1.0);
  EXPECT_TRUE(s.jerk_limits);
  EXPECT_EQ(s.tempo, Tempo::kRelative);
  EXPECT_EQ(s.align, StrokeAlignment::kHold);
  EXPECT_FALSE(s.time_aware);
  EXPECT_TRUE(ValidateSettings(s).ok());
  const CollisionSettings c;
  EXPECT_TRUE(c.self && c.floor);
  EXPECT_EQ(c.margin, 0.01);
}

TEST(Settings, ASceneWithoutASolverBlockHasTheDefaults) {
  const std::string text = "{\"format\": \"sketchmimic-scene\", \"version\": 1, \"robot\": " +
                           nlohmann::json(testing::SourcePath("robots/planar4.urdf")).dump() + "}";
  auto scene = ParseSceneJson(text, "plain.scene.json", testing::SourcePath(""));
  ASSERT_TRUE(scene.ok()) << scene.status().message();
  EXPECT_EQ(scene->settings, SolveSettings{});
}

TEST(Settings, ValidationNamesTheSetting) {
  SolveSettings s;
  s.limit_scale = 0.0;
  EXPECT_THAT(ValidateSettings(s).message(), HasSubstr("limit scale"));
  s = SolveSettings{};
  s.beta = s.gamma = 0.0;
  EXPECT_THAT(ValidateSettings(s).message(), HasSubstr("beta and gamma"));
  s = SolveSettings{};
  s.alpha = -1.0;
  EXPECT_THAT(ValidateSettings(s).message(), HasSubstr("alpha"));
  s = SolveSettings{};
  s.control_points = 3;
  EXPECT_THAT(ValidateSettings(s).message(), HasSubstr("control points"));
}

TEST(Settings, ASceneWhoseWeightsCannotBeSolvedTogetherIsRefusedByName) {
  // Each weight alone is allowed to be 0; both at once leave nothing to optimize.
  const std::string text = "{\"format\": \"sketchmimic-scene\", \"version\": 1, \"robot\": " +
                           nlohmann::json(testing::SourcePath("robots/planar4.urdf")).dump() +
                           ", \"solver\": {\"beta\": 0, \"gamma\": 0}}";
  auto scene = ParseSceneJson(text, "zero.scene.json", testing::SourcePath(""));
  ASSERT_FALSE(scene.ok());
  EXPECT_THAT(scene.status().message(), HasSubstr("zero.scene.json"));
  EXPECT_THAT(scene.status().message(), HasSubstr("solver"));
  EXPECT_THAT(scene.status().message(), HasSubstr("beta and gamma"));
}

TEST(Settings, TheSolverReadsTheWeightsControlPointsAndTempo) {
  SolveSettings s;
  s.alpha = 1e-6;
  s.beta = 3.0;
  s.gamma = 0.2;
  s.control_points = 24;
  s.tempo = Tempo::kSketch;
  SolveOptions base;
  base.timing.segments = 77;
  const SolveOptions o = ApplySettings(s, base);
  EXPECT_EQ(o.geometric.alpha, 1e-6);
  EXPECT_EQ(o.geometric.control_points, 24);
  EXPECT_EQ(o.timing.beta, 3.0);
  EXPECT_EQ(o.timing.gamma, 0.2);
  EXPECT_EQ(o.timing.tempo, Tempo::kSketch);
  EXPECT_EQ(o.timing.segments, 77) << "what no setting names is kept";
}

TEST(Settings, ThePlanningModelDropsJerkLimitsAndScalesTheRest) {
  const auto robot = testing::LoadOrDie(testing::SourcePath("robots/planar4.urdf"));
  ASSERT_TRUE(robot->has_jerk_limits());
  SolveSettings s;
  EXPECT_EQ(PlanningModel(robot, s), robot) << "the robot itself when nothing changes";
  s.jerk_limits = false;
  EXPECT_FALSE(PlanningModel(robot, s)->has_jerk_limits());
  s = SolveSettings{};
  s.limit_scale = 0.5;
  const auto scaled = PlanningModel(robot, s);
  for (int j = 0; j < robot->nq(); ++j) {
    EXPECT_DOUBLE_EQ(scaled->limits()[j].velocity, 0.5 * robot->limits()[j].velocity);
    EXPECT_DOUBLE_EQ(scaled->limits()[j].acceleration, 0.5 * robot->limits()[j].acceleration);
  }
}

}  // namespace
}  // namespace sketchmimic
