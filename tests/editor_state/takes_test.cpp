// Takes (issue 27, item 10): several strokes for one point, each change one
// undo step; a compared take's result comes from the remembered ones or from
// a background solve that leaves the shown result alone; scenes keep them.
// Also run under ThreadSanitizer.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "editor_state/editor_state_support.hpp"
#include "io/scene_io.hpp"
#include "state/editor_state.hpp"
#include "state/scene_document.hpp"
#include "support/test_support.hpp"

namespace sketchmimic::ui {
namespace {

using ::testing::HasSubstr;
using testing_support::Load;
using testing_support::Planar4WithLoops;

// The loops drawn 40 % smaller about their start: another take, with a
// shorter motion (the relative tempo's duration follows the path, not the
// pace it was drawn at).
Sketch Smaller(Sketch s) {
  const Eigen::Vector3d start = s.x.front();
  for (Eigen::Vector3d& x : s.x) x = start + 0.6 * (x - start);
  return s;
}

TEST(Takes, ANewTakeKeepsTheStrokeAndItsPinsAndASwitchSwapsThem) {
  RobotLibrary library;
  const LoadedRobot planar4 = Load(library, "robots/planar4.urdf");
  Document doc = Planar4WithLoops(planar4);
  const Sketch first = doc.points[0].stroke;
  doc.pins = {PosePin{0, 40, 1.0}};
  EXPECT_FALSE(doc.NewTake(1)) << "no such point";
  ASSERT_TRUE(doc.NewTake(0));
  ASSERT_EQ(doc.takes.size(), 2u);
  EXPECT_EQ(doc.takes[0].name, "take 1");
  EXPECT_FALSE(doc.takes[0].active);
  EXPECT_EQ(doc.takes[0].stroke, first);
  EXPECT_EQ(doc.takes[0].pins.size(), 1u);
  EXPECT_EQ(doc.takes[1].name, "take 2");
  EXPECT_TRUE(doc.takes[1].active);
  EXPECT_TRUE(doc.takes[1].stroke.t.empty()) << "the active take's stroke is the point's";
  EXPECT_EQ(doc.points[0].stroke, first) << "the new take starts as a copy";
  EXPECT_EQ(doc.pins.size(), 1u);
  // A redraw changes the new take only.
  doc.SetStroke(0, Smaller(first));
  EXPECT_TRUE(doc.pins.empty());
  EXPECT_EQ(doc.ActiveTake(0), 1);
  EXPECT_FALSE(doc.UseTake(1)) << "already active";
  ASSERT_TRUE(doc.UseTake(0));
  EXPECT_EQ(doc.points[0].stroke, first);
  ASSERT_EQ(doc.pins.size(), 1u) << "take 1's pin came back with it";
  EXPECT_EQ(doc.pins[0].sample, 40);
  EXPECT_EQ(doc.takes[1].stroke, Smaller(first));
  EXPECT_TRUE(doc.takes[0].stroke.t.empty());
  // Deleting the active take hands over to the next one.
  ASSERT_TRUE(doc.DeleteTake(0));
  ASSERT_EQ(doc.takes.size(), 1u);
  EXPECT_TRUE(doc.takes[0].active);
  EXPECT_EQ(doc.points[0].stroke, Smaller(first));
  EXPECT_TRUE(doc.pins.empty());
  EXPECT_FALSE(doc.DeleteTake(3));
}

// A take whose stroke was cleared (the point's clear button) is not kept
// when another is shown: a scene could not hold it (a take needs a stroke).
TEST(Takes, AClearedTakeIsDroppedWhenAnotherIsShown) {
  RobotLibrary library;
  const LoadedRobot planar4 = Load(library, "robots/planar4.urdf");
  Document doc = Planar4WithLoops(planar4);
  const Sketch first = doc.points[0].stroke;
  ASSERT_TRUE(doc.NewTake(0));
  doc.SetStroke(0, Sketch{});
  ASSERT_TRUE(doc.UseTake(0));
  ASSERT_EQ(doc.takes.size(), 1u);
  EXPECT_TRUE(doc.takes[0].active);
  EXPECT_EQ(doc.takes[0].name, "take 1");
  EXPECT_EQ(doc.points[0].stroke, first);
  const testing::TempDir dir;
  const std::string path = dir.path() + "/cleared.scene.json";
  ASSERT_TRUE(WriteSceneFile(path, SceneFromDocument(doc, planar4.model, path)).ok());
  EXPECT_TRUE(ReadSceneFile(path).ok());
}

TEST(Takes, ErasingAPointErasesItsTakesAndRenumbersTheOthers) {
  RobotLibrary library;
  const LoadedRobot planar4 = Load(library, "robots/planar4.urdf");
  Document doc = Planar4WithLoops(planar4);
  doc.points.push_back(doc.points[0]);
  ASSERT_TRUE(doc.NewTake(0));
  ASSERT_TRUE(doc.NewTake(1));
  doc.takes[2].pins = {PosePin{1, 3, 0.5}};
  doc.ErasePoint(0);
  ASSERT_EQ(doc.takes.size(), 2u);
  for (const StrokeTake& t : doc.takes) EXPECT_EQ(t.point, 0);
  EXPECT_EQ(doc.takes[0].pins.at(0).target, 0);
}

TEST(Takes, ASwitchShowsTheTakesResultAtOnceAndUndoes) {
  RobotLibrary library;
  EditorState state(library);
  const LoadedRobot planar4 = Load(library, "robots/planar4.urdf");
  state.Reset(Planar4WithLoops(planar4), planar4);
  state.WaitForSolve();
  ASSERT_TRUE(state.has_current_result()) << state.solve_message();
  const double first = state.view()->result.metrics.duration;
  ASSERT_TRUE(state.NewTake());
  EXPECT_TRUE(state.has_current_result()) << "a copy of the stroke: nothing to solve";
  state.edit().SetStroke(0, Smaller(state.doc().points[0].stroke));
  state.CommitEdit();
  state.WaitForSolve();
  ASSERT_TRUE(state.has_current_result()) << state.solve_message();
  const double second = state.view()->result.metrics.duration;
  EXPECT_LT(second, first * 0.97) << "the smaller take is quicker";
  // Back to take 1: its result was remembered, so it is current at once.
  ASSERT_TRUE(state.UseTake(0));
  EXPECT_TRUE(state.has_current_result());
  EXPECT_EQ(state.view()->result.metrics.duration, first);
  state.Undo();
  EXPECT_EQ(state.doc().ActiveTake(0), 1);
  EXPECT_TRUE(state.has_current_result());
  EXPECT_EQ(state.view()->result.metrics.duration, second);
  state.Undo();  // the redraw
  state.Undo();  // the new take
  EXPECT_TRUE(state.doc().takes.empty());
}

TEST(Takes, AComparedTakeIsSolvedInTheBackgroundAndThenSwitchedToAtOnce) {
  RobotLibrary library;
  EditorState state(library);
  const LoadedRobot planar4 = Load(library, "robots/planar4.urdf");
  // A scene's takes: take 1 (the loops, active) and take 2 (smaller), never solved.
  Document doc = Planar4WithLoops(planar4);
  doc.takes = {StrokeTake{0, "take 1", true, {}, {}}, StrokeTake{0, "take 2", false, Smaller(doc.points[0].stroke), {}}};
  state.Reset(doc, planar4);
  state.CompareTake(1);
  EXPECT_EQ(state.compare_take(), 1);
  EXPECT_EQ(state.compare_view(), nullptr) << "the shown take is solved first";
  state.WaitForSolve();
  ASSERT_TRUE(state.has_current_result()) << state.solve_message();
  ASSERT_NE(state.compare_view(), nullptr) << state.compare_message();
  const double shown = state.view()->result.metrics.duration;
  const double compared = state.compare_view()->result.metrics.duration;
  EXPECT_LT(compared, shown * 0.97);
  EXPECT_TRUE(state.compare_view()->result.metrics.feasible);
  // A re-tune of the shown take is not disturbed: its solver kept its path.
  state.edit().settings.beta = 5.0;
  state.CommitEdit();
  state.WaitForSolve();
  ASSERT_TRUE(state.has_current_result());
  EXPECT_EQ(state.view()->result.metrics.diagnostics.geometric_iterations, 0) << "only re-timed";
  state.edit().settings.beta = 1.0;
  state.CommitEdit();
  state.WaitForSolve();
  ASSERT_TRUE(state.has_current_result());
  // Timed again from beta = 5's timing: within 0.3 % of the first solve, and
  // the newest result of a document is the one remembered.
  const double retuned = state.view()->result.metrics.duration;
  // Switching to the compared take shows its result at once; the compare
  // follows the take by name, so it ends (take 2 is active now).
  ASSERT_TRUE(state.UseTake(1));
  EXPECT_TRUE(state.has_current_result());
  EXPECT_EQ(state.view()->result.metrics.duration, compared);
  EXPECT_EQ(state.compare_take(), -1);
  state.Poll();
  EXPECT_EQ(state.compare_view(), nullptr);
  // Take 1 compared from take 2: it was solved (as shown) before.
  state.CompareTake(0);
  ASSERT_NE(state.compare_view(), nullptr);
  EXPECT_EQ(state.compare_view()->result.metrics.duration, retuned);
  EXPECT_NEAR(retuned, shown, 0.01 * shown);
}

TEST(Takes, ScenesKeepThemAndRefuseBrokenOnes) {
  RobotLibrary library;
  const LoadedRobot planar4 = Load(library, "robots/planar4.urdf");
  Document doc = Planar4WithLoops(planar4);
  doc.pins = {PosePin{0, 10, 0.5}};
  ASSERT_TRUE(doc.NewTake(0));
  doc.SetStroke(0, Smaller(doc.points[0].stroke));
  ASSERT_TRUE(doc.NewTake(0));
  const testing::TempDir dir;
  const std::string path = dir.path() + "/takes.scene.json";
  ASSERT_TRUE(WriteSceneFile(path, SceneFromDocument(doc, planar4.model, path)).ok());
  auto scene = ReadSceneFile(path);
  ASSERT_TRUE(scene.ok()) << scene.status().message();
  const Document back = DocumentFromScene(*scene);
  ASSERT_EQ(back.takes.size(), 3u);
  for (size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(back.takes[k].name, doc.takes[k].name);
    EXPECT_EQ(back.takes[k].active, doc.takes[k].active);
    EXPECT_EQ(back.takes[k].stroke.t, doc.takes[k].stroke.t);
    EXPECT_EQ(back.takes[k].pins, doc.takes[k].pins);
  }
  const std::string robot = testing::SourcePath("robots/planar4.urdf");
  const std::string point = R"({"link": "tip", "sketch": [[0, 1, 0, 1], [1, 1.1, 0, 1]], "takes": )";
  const auto refusal = [&](const std::string& takes) {
    auto parsed = ParseSceneJson(R"({"robot": ")" + robot + R"(", "points": [)" + point + takes + "}]}", "t.scene.json", "");
    return parsed.ok() ? std::string("accepted") : parsed.status().message();
  };
  EXPECT_THAT(refusal(R"([{"name": "a"}, {"name": "b", "active": true}])"), HasSubstr("points[0].takes[0].sketch"));
  EXPECT_THAT(refusal(R"([{"name": "a", "active": true}, {"name": "a", "sketch": [[0, 1, 0, 1], [1, 1, 0, 2]]}])"),
              HasSubstr("a second take named 'a'"));
  EXPECT_THAT(refusal(R"([{"name": "a", "active": true}, {"name": "b", "active": true}])"), HasSubstr("2 takes are active"));
  EXPECT_THAT(refusal(R"([{"name": "a", "active": true, "sketch": [[0, 1, 0, 1], [1, 1, 0, 2]]}])"),
              HasSubstr("give it only a name"));
  EXPECT_THAT(refusal(R"([{"name": "a", "active": true}, {"name": "b", "sketch": [[0, 1, 0, 1], [1, 1, 0, 2]],
                           "pins": [{"sample": 2, "time": 1}]}])"),
              HasSubstr("points[0].takes[1].pins[0].sample"));
  EXPECT_THAT(refusal(R"({"name": "a"})"), HasSubstr("points[0].takes: expected"));
  EXPECT_THAT(refusal(R"([{"name": "a", "active": true, "colour": 1}])"), HasSubstr("unknown key \"colour\""));
  EXPECT_EQ(refusal(R"([{"name": "a", "active": true}, {"name": "b", "sketch": [[0, 1, 0, 1], [1, 1, 0, 2]]}])"),
            "accepted");
}

}  // namespace
}  // namespace sketchmimic::ui
