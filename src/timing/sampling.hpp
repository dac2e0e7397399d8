// A trajectory as a robot controller receives it: samples at fixed times,
// with velocities, accelerations and torques (inverse dynamics), and the
// check `sketchmimic check` makes of such samples.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/status.hpp"
#include "robot/robot_model.hpp"
#include "timing/feasibility.hpp"
#include "timing/time_scaling.hpp"

namespace sketchmimic {

/// A trajectory sampled at fixed times: row k of each matrix is sample k.
struct SampledTrajectory {
  std::vector<std::string> joint_names;
  std::vector<double> t;
  Eigen::MatrixXd q, qd, qdd, tau;  ///< samples x joints; tau may be empty (no inertials).
  Eigen::MatrixXd qddd;  ///< samples x joints for a jerk-limited (smooth) trajectory; else empty.
  std::vector<std::string> header_notes;  ///< Lines written as comments at the top of CSV/YAML.

  int samples() const { return static_cast<int>(t.size()); }
};

/// Samples at `rate_hz` from t = 0, plus the exact end point; torques by
/// inverse dynamics when the robot has inertials, jerks when the scaling is
/// smooth (a piecewise-linear one's acceleration jumps: it has none to give).
Expected<SampledTrajectory> SampleTrajectory(const RobotModel& model, const Trajectory& trajectory, double rate_hz);

/// Every stride-th sample of `samples` (and always the last) so that the rate
/// is at most `rate_hz`: the samples of a fixed-rate trajectory (e.g. 1 kHz
/// tracking) thinned for a file.
Expected<SampledTrajectory> ThinSamples(const SampledTrajectory& samples, double source_rate_hz, double rate_hz);

/// What `sketchmimic check` measures: every row's velocities, accelerations
/// and torques, and torques at 1 kHz between rows (states interpolated
/// linearly, which cannot exceed the rows' own velocities and accelerations).
/// Where the robot has jerk limits, jerk too: the file's qddd columns when it
/// has them, and always the change of acceleration between consecutive rows
/// over their time step (the mean jerk over the step, which a controller
/// sees and which no pointwise-feasible motion can exceed). The robot rests
/// with zero acceleration before the first row and after the last, so an
/// acceleration there counts as a jump within one time step.
LimitRatios CheckSampledTrajectory(const RobotModel& model, const SampledTrajectory& trajectory, bool check_torque);

/// The largest |acceleration| / limit at the first and last rows (0 for a
/// motion that starts and ends with zero acceleration), and its joint.
struct EndAcceleration {
  double ratio = 0.0;
  int joint = -1;
  bool at_start = true;
};
EndAcceleration EndAccelerations(const RobotModel& model, const SampledTrajectory& trajectory);

}  // namespace sketchmimic
