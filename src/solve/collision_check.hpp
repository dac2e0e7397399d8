// The timed result against the collision world: every checked pair at every
// millisecond (collision/clearance.hpp), with the path parameters where a pair
// came closer than the margin, for stage 1's refinement.
#pragma once

#include <string>
#include <vector>

#include "collision/clearance.hpp"
#include "sketch/parameterization.hpp"
#include "sketch/target.hpp"
#include "timing/sampling.hpp"
#include "timing/scaling/time_scaling.hpp"

namespace sketchmimic {

/// Checks the trajectory at the certificate's samples (every millisecond,
/// every segment boundary and the end: solve/certificate.hpp). `violation_s`
/// (optional) gets the path parameters of failing samples, at most 200
/// spread over them. A trial_rate_hz > 0 samples at that rate instead (a
/// search's trial step, never a verdict).
ClearanceReport CheckTrajectoryClearance(const RobotModel& model, const CollisionWorld& world,
                                         const Trajectory& trajectory, std::vector<double>* violation_s,
                                         double trial_rate_hz = 0.0);

/// The same check of samples already taken at the certificate's times
/// (TimingResult::certified_samples of `scaling`): their positions, with
/// the path parameters of failing samples from `scaling`.
ClearanceReport CheckSampledClearance(const RobotModel& model, const CollisionWorld& world,
                                      const SampledTrajectory& samples, const TimeScaling& scaling,
                                      std::vector<double>* violation_s);

/// Where the path gave way to keep clear: along 400 points of the path, the
/// stretches where some pair is within 5 mm of the margin while a point is
/// more than 1 cm off its stroke. Empty when there are none; else e.g. "kept
/// clear of link2 / floor: from 23 % to 41 % of the sketch (t = 0.69-1.23 s)
/// the points are up to 0.312 m off their strokes".
std::string GaveWayWarning(const RobotModel& model, const CollisionWorld& world, const std::vector<MimicTarget>& targets,
                           const SketchParameterization& sketch, const JointPath& path);

/// The one description of a check, for the CLI, the export gate and the
/// warnings: "collision-free at 1 kHz: closest link4 / floor 10.8 mm at t =
/// 4.566 s (margin 10 mm)" or "COLLIDING (checked at 1 kHz): 151 of 1282
/// samples closer than the margin (10 mm); closest link2 / floor overlap
/// 65.4 mm at t = 4.664 s". `where` says how it was checked.
std::string DescribeClearance(const ClearanceReport& report, const std::string& where = "at 1 kHz");

}  // namespace sketchmimic
