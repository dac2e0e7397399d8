// The collision worlds are built off the UI thread (issue 26, item 4): each
// robot and settings once, on CollisionWorlds' thread; the editor's state
// takes a finished one when it polls and solves with the world its request
// names; closing with builds queued never leaves a solve waiting.
#include "state/collision_worlds.hpp"

#include <gtest/gtest.h>

#include <chrono>

#include "state/editor_state.hpp"
#include "io/collision_io.hpp"
#include "io/sketch_io.hpp"
#include "editor_state/editor_state_support.hpp"
#include "support/test_support.hpp"

namespace sketchmimic::ui {
namespace {

LoadedRobot LoadTx90l(RobotLibrary& library) { return testing_support::Load(library, "robots/staubli_tx90l.urdf"); }

CollisionSettings WithFloor(double margin) {
  CollisionSettings settings;
  settings.floor = true;
  settings.margin = margin;
  return settings;
}

TEST(CollisionWorlds, EachRobotAndSettingsIsBuiltOnceAsTheCoreBuildsIt) {
  RobotLibrary library;
  const LoadedRobot robot = LoadTx90l(library);
  CollisionWorlds worlds;
  const auto first = worlds.Request(robot.model, robot.collision, WithFloor(0.01));
  const auto again = worlds.Request(robot.model, robot.collision, WithFloor(0.01));
  const auto wider = worlds.Request(robot.model, robot.collision, WithFloor(0.05));
  worlds.WaitIdle();
  EXPECT_EQ(worlds.builds(), 2);
  ASSERT_TRUE(first.get().ok() && *first.get()) << first.get().status().message();
  EXPECT_EQ(*first.get(), *again.get()) << "the same world, not a second build";
  EXPECT_DOUBLE_EQ((*wider.get())->options().margin, 0.05);
  auto core = SceneCollisionWorld(*robot.model, robot.collision->shapes, robot.collision->pairs, WithFloor(0.01));
  ASSERT_TRUE(core.ok());
  EXPECT_EQ((*first.get())->pairs().size(), (*core)->pairs().size());
  EXPECT_EQ((*first.get())->always_near(), (*core)->always_near());
}

TEST(CollisionWorlds, ClosingWithBuildsQueuedLeavesNoOneWaiting) {
  RobotLibrary library;
  const LoadedRobot robot = LoadTx90l(library);
  std::vector<std::shared_future<BuiltWorld>> futures;
  {
    CollisionWorlds worlds;
    for (int i = 0; i < 6; ++i) futures.push_back(worlds.Request(robot.model, robot.collision, WithFloor(0.01 * (i + 1))));
  }
  for (const auto& f : futures) {
    ASSERT_EQ(f.wait_for(std::chrono::seconds(0)), std::future_status::ready);
    if (!f.get().ok()) EXPECT_EQ(f.get().status().code(), StatusCode::kCancelled);
  }
}

TEST(CollisionWorlds, TheEditorSolvesWithTheWorldOfItsSettingsAndShowsItOncePolled) {
  RobotLibrary library;
  EditorState state(library);
  const LoadedRobot robot = LoadTx90l(library);
  Document doc;
  doc.robot_path = robot.path;
  const Sketch hello = *ReadSketchCsv(testing::SourcePath("assets/sketches/hello_tx90l.csv"));
  doc.points.push_back(MimicTarget{RobotPoint{*robot.model->FindLink("tool0"), Eigen::Vector3d::Zero()}, hello, 1.0});
  doc.active_point = 0;
  doc.collision = WithFloor(0.01);
  state.Reset(doc, robot);
  state.WaitForSolve();
  ASSERT_TRUE(state.collision_world());
  EXPECT_DOUBLE_EQ(state.collision_world()->options().margin, 0.01);
  ASSERT_TRUE(state.has_current_result()) << state.solve_message();
  EXPECT_TRUE(state.view()->result.metrics.clearance.checked);
  state.edit().collision.margin = 0.02;
  state.CommitEdit();
  // Until a poll takes the new world, the UI draws with the last one.
  EXPECT_DOUBLE_EQ(state.collision_world()->options().margin, 0.01);
  state.WaitForSolve();
  EXPECT_DOUBLE_EQ(state.collision_world()->options().margin, 0.02);
  ASSERT_TRUE(state.has_current_result()) << state.solve_message();
  EXPECT_NEAR(state.view()->margin_mm, 20.0f, 1e-3);
  state.edit().collision.self = false;
  state.edit().collision.floor = false;
  state.CommitEdit();
  state.WaitForSolve();
  EXPECT_FALSE(state.collision_world()) << "nothing checked: no world";
}

}  // namespace
}  // namespace sketchmimic::ui
