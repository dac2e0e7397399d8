// A Pollard et al. (2002)-style retargeting baseline: the robot keeps the
// sketch's timing exactly and deviates from the path wherever its limits do
// not allow following it.
//
// As in Pollard's "adapting human motion for the control of a humanoid
// robot", the target motion (here: IK of the sketch at each instant, seeded
// from the previous instant) is tracked under joint-angle and velocity limits.
// So that the result is executable and comparable, this implementation also
// bounds accelerations and torques: each 1 ms step takes the largest fraction
// of the desired acceleration that keeps every limit, and the motion ends when
// the sketch ends.
#pragma once

#include <memory>
#include <vector>

#include "core/status.hpp"
#include "robot/robot_model.hpp"
#include "sketch/target.hpp"
#include "solve/metrics.hpp"
#include "timing/sampling.hpp"

namespace sketchmimic {

struct PollardOptions {
  double rate_hz = 1000.0;   ///< Control rate of the tracking filter.
  double gain = 400.0;       ///< Position gain (1/s^2) of the tracking law; damping is critical.
};

struct PollardResult {
  SampledTrajectory trajectory;  ///< At rate_hz, t from 0 to the sketch duration.
  double rate_hz = 1000.0;       ///< Its sample rate.
  /// geometric_mse: eq. 3 with t_q = t_x (the timing is the sketch's);
  /// ratios: worst over the samples; duration = sketch duration; total_ms.
  SolveMetrics metrics;
};

/// check_torque: whether the torque ratios count for feasibility (they are
/// always respected by the tracking law when the robot has inertials).
Expected<PollardResult> SolvePollard(std::shared_ptr<const RobotModel> model, const std::vector<MimicTarget>& targets,
                                     const PollardOptions& options = {}, bool check_torque = true);

}  // namespace sketchmimic
