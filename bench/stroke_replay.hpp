// The stroke bench's --simulate: a certified cold solve replayed in MuJoCo
// (sim/simulate.hpp's defaults), then the same motion at twice its speed,
// which must not be tracked.
#pragma once

#include <string>
#include <vector>

#include "collision/collision_world.hpp"
#include "robot/robot_model.hpp"
#include "sketch/target.hpp"
#include "timing/scaling/time_scaling.hpp"

namespace sketchmimic {

struct ReplayFigures {
  bool simulated = false, tracked = false, fast_rejected = false;
  double max_error = 0.0, saturated = 0.0, drift = 0.0;  // worst joint (rad), worst share, worst point (m)
  int contacts = 0;
};

ReplayFigures ReplayInMujoco(const RobotModel& model, const CollisionWorld* world,
                             const std::vector<MimicTarget>& targets, const Trajectory& trajectory);
/// "MuJoCo: tracked, max error ..., 2x speed rejected".
std::string ReplayLine(const ReplayFigures& f);

inline constexpr const char* kReplayTableHeader =
    "\nThe certified results replayed in MuJoCo (pd + feedforward at 1 kHz, sim/simulate.hpp's thresholds):\n\n"
    "| robot | replayed | tracked | max joint error (rad): median / worst | saturated share: worst "
    "| point drift (mm): median / worst | with contacts | at 2x speed: rejected |\n"
    "|---|---|---|---|---|---|---|---|\n";
/// One row of that table (strokes not replayed are counted, not summarized).
std::string ReplaySummary(const std::string& robot, const std::vector<ReplayFigures>& strokes);

}  // namespace sketchmimic
