// A scene's stored result as `simulate` replays it: the robot, the result
// sampled at 1 kHz, the scene's collision world, and each drawn point with
// its stroke (named LINK or LINK@x,y,z, as the command line writes them).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "collision/collision_world.hpp"
#include "core/status.hpp"
#include "sim/simulate.hpp"
#include "sketch/sketch.hpp"
#include "timing/sampling.hpp"

namespace sketchmimic {

struct SceneReplay {
  std::shared_ptr<const RobotModel> model;
  std::shared_ptr<const CollisionWorld> world;  ///< Null when the scene checks nothing (or `collisions` is off).
  SampledTrajectory planned;
  std::vector<std::string> point_names;
  std::vector<RobotPoint> points;
  std::vector<Sketch> strokes;  ///< One per point.
  std::vector<std::string> warnings;

  /// The points for SimulateTrajectory (pointing into `strokes`: keep this alive).
  std::vector<SimulatedPoint> SimulatedPoints() const;
};

/// kInvalidInput naming the file when it is not a scene or has no result.
Expected<SceneReplay> LoadSceneReplay(const std::string& path, bool collisions = true);

}  // namespace sketchmimic
