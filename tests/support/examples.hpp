// Shared test fixtures: shipped robots with their example strokes.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "geometric/path_fit.hpp"
#include "sketch/parameterization.hpp"
#include "sketch/sketch.hpp"
#include "sketch/target.hpp"

namespace sketchmimic::testing {

struct Example {
  std::shared_ptr<const RobotModel> model;
  Sketch sketch;
  std::shared_ptr<SketchParameterization> param;
  std::vector<MimicTarget> targets;  ///< One: the point and the sketch.
};

/// planar4 with assets/sketches/planar4_loops.csv on its tip.
Example Planar4Loops();
/// The TX90L's tool0 with assets/sketches/hello_tx90l.csv.
Example Tx90lHello();

/// The CMU golf swing's three strokes on the G1 (`model`, standing or not):
/// the left and right rubber hands and a point 0.4 m above the head, as the
/// shipped golf scenes mimic them (assets/sketches/golf_*.csv).
std::vector<MimicTarget> G1GolfTargets(const RobotModel& model);

/// A stroke the robot can follow exactly: the FK of a smooth joint motion.
Sketch ReachableStroke(const RobotModel& model, const RobotPoint& point, double duration);

}  // namespace sketchmimic::testing
