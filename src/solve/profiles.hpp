// Speed profiles of a mimicked point along the normalized path (paper Figs. 6
// and 7): the sketch's speed and the executed speed at the same s.
#pragma once

#include <vector>

#include "core/status.hpp"
#include "robot/kinematics.hpp"
#include "sketch/parameterization.hpp"
#include "timing/scaling/time_scaling.hpp"

namespace sketchmimic {

struct SpeedProfile {
  std::vector<double> s;         ///< Uniform in [0, 1].
  std::vector<double> desired;   ///< |dx/ds| / (dt_x/ds) of sketch `index` (m/s).
  std::vector<double> executed;  ///< |J q'(s)| ds/dt of the robot point (m/s).
};

/// Profile at samples + 1 values of s; the sketch speed is a central
/// difference over +-0.004 in s (smoothing the stroke's sampling noise).
Expected<SpeedProfile> PointSpeedProfile(const RobotModel& model, const SketchParameterization& param, int index,
                                         const RobotPoint& point, const Trajectory& trajectory, int samples = 200);

}  // namespace sketchmimic
