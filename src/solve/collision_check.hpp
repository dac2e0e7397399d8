// The timed result against the collision world: every checked pair at every
// millisecond (collision/clearance.hpp), with the path parameters where a pair
// came closer than the margin, for stage 1's refinement.
#pragma once

#include <string>
#include <vector>

#include "collision/clearance.hpp"
#include "sketch/parameterization.hpp"
#include "sketch/target.hpp"
#include "timing/time_scaling.hpp"

namespace sketchmimic {

/// Checks the trajectory at `rate_hz` (and its last instant). `violation_s`
/// (optional) gets the path parameters of failing samples, at most 200 spread
/// over them.
ClearanceReport CheckTrajectoryClearance(const RobotModel& model, const CollisionWorld& world,
                                         const Trajectory& trajectory, std::vector<double>* violation_s,
                                         double rate_hz = 1000.0);

/// Where the path gave way to keep clear: along 400 points of the path, the
/// stretches where some pair is within 5 mm of the margin while a point is
/// more than 1 cm off its stroke. Empty when there are none; else e.g. "kept
/// clear of link2 / floor: from 23 % to 41 % of the sketch (t = 0.69-1.23 s)
/// the points are up to 0.312 m off their strokes".
std::string GaveWayWarning(const RobotModel& model, const CollisionWorld& world, const std::vector<MimicTarget>& targets,
                           const SketchParameterization& sketch, const JointPath& path);

/// "collision: link2 / floor 3.1 mm apart at t = 1.204 s (margin 10 mm); 42
/// samples closer than the margin" — for a result that failed the check.
std::string ClearanceWarning(const ClearanceReport& report);

}  // namespace sketchmimic
