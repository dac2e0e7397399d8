// What the editor-state tests share: a robot loaded through the library (as
// the editor's library thread loads it) and planar4 with its example stroke.
#pragma once

#include <gtest/gtest.h>

#include <optional>
#include <string>

#include "io/sketch_io.hpp"
#include "state/document.hpp"
#include "state/robot_library.hpp"
#include "support/test_support.hpp"

namespace sketchmimic::ui::testing_support {

inline LoadedRobot Load(RobotLibrary& library, const std::string& urdf) {
  const uint64_t id = library.LoadRobot(testing::SourcePath(urdf), "");
  library.WaitIdle();
  std::optional<LoadOutcome> outcome;
  while (auto o = library.Poll()) {
    if (o->id == id) outcome = std::move(o);
  }
  EXPECT_TRUE(outcome && outcome->status.ok()) << (outcome ? outcome->status.message() : "no outcome");
  return *outcome->robot;
}

inline Document Planar4WithLoops(const LoadedRobot& robot) {
  Document doc;
  doc.robot_path = robot.path;
  const Sketch loops = *ReadSketchCsv(testing::SourcePath("assets/sketches/planar4_loops.csv"));
  doc.points.push_back(MimicTarget{RobotPoint{*robot.model->FindLink("tip"), Eigen::Vector3d::Zero()}, loops, 1.0});
  doc.active_point = 0;
  return doc;
}

}  // namespace sketchmimic::ui::testing_support
