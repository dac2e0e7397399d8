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
#include "timing/scaling/time_scaling.hpp"

namespace sketchmimic {

/// A trajectory sampled at fixed times: row k of each matrix is sample k.
struct SampledTrajectory {
  std::vector<std::string> joint_names;
  std::vector<double> t;
  Eigen::MatrixXd q, qd, qdd, tau;  ///< samples x joints; tau may be empty (no inertials).
  Eigen::MatrixXd qddd;  ///< samples x joints for a jerk-limited (smooth) trajectory; else empty.
  /// samples x 7 for a robot on a floating base (a standing replay's pelvis:
  /// x y z, quaternion w x y z, in the world); else empty.
  Eigen::Matrix<double, Eigen::Dynamic, 7> base;
  std::vector<std::string> header_notes;  ///< Lines written as comments at the top of CSV/YAML.
  /// Whether qd and qdd came with the samples. A file may give positions only
  /// (or positions and velocities): then its reader leaves the missing
  /// matrices empty and the check derives them from what is there.
  bool has_velocities = true, has_accelerations = true;

  int samples() const { return static_cast<int>(t.size()); }
};

/// Samples at `rate_hz` from t = 0, plus the exact end point; torques by
/// inverse dynamics when the robot has inertials, jerks when the scaling is
/// smooth (a piecewise-linear one's acceleration jumps: it has none to give).
Expected<SampledTrajectory> SampleTrajectory(const RobotModel& model, const Trajectory& trajectory, double rate_hz);

/// Samples at the given increasing times, with torques when `torques` (and
/// the robot has inertials); `path_parameters` (optional) gets s at each.
Expected<SampledTrajectory> SampleTrajectoryAt(const RobotModel& model, const Trajectory& trajectory,
                                               const std::vector<double>& times, bool torques,
                                               std::vector<double>* path_parameters);

/// Every stride-th sample of `samples` (and always the last) so that the rate
/// is at most `rate_hz`: the samples of a fixed-rate trajectory (e.g. 1 kHz
/// tracking) thinned for a file.
Expected<SampledTrajectory> ThinSamples(const SampledTrajectory& samples, double source_rate_hz, double rate_hz);

/// Where two columns of a sampled trajectory disagree: positions against
/// velocities (the trapezoid rule over each step: no motion within the
/// acceleration limit a moves farther from h (v0 + v1) / 2 than a h^2 / 4), or
/// velocities against accelerations for a joint with a jerk limit j (j h^2 / 4).
struct ColumnAgreement {
  double ratio = 0.0;      ///< Worst |disagreement| / what the limits allow (above 1: both columns cannot be right).
  int joint = -1;
  double time = 0.0;       ///< Start of the step.
  double step = 0.0;       ///< Its length (s).
  double changed = 0.0;    ///< How much the position (velocity) changed over the step.
  double integrated = 0.0; ///< What the velocities (accelerations) at its ends integrate to.
  double allowed = 0.0;    ///< The largest difference a motion within the limits allows (with rounding).
  bool positions = true;   ///< Positions against velocities; else velocities against accelerations.
};

/// Written values carry this much relative rounding at most in the
/// agreement check (6 significant digits): a file written by another tool
/// with fewer digits than ours is not called inconsistent for its rounding.
inline constexpr double kWrittenRelativeResolution = 5e-7;

struct SampleCheck {
  int samples = 0;            ///< Rows checked.
  double duration = 0.0;      ///< From the first row to the last (s).
  LimitRatios ratios;         ///< Rows, and what the rows imply between them (LimitRatios::*_implied).
  ColumnAgreement agreement;  ///< Worst disagreement between columns (none when a column is derived).
  bool torque_checked = false;
  bool jerk_checked = false;
  /// "velocities", "accelerations": columns the samples did not give, derived from the others.
  std::vector<std::string> derived;
  bool Feasible(double tolerance) const {
    return ratios.Max() <= 1.0 + tolerance && ratios.position_excess <= 1e-9 && agreement.ratio <= 1.0 + tolerance;
  }
};

/// What `sketchmimic check` and every solver's final check measure of
/// samples (the same code for both: solve/certificate.hpp):
///  * every row's positions, velocities, accelerations and torques (inverse
///    dynamics; the file's own torques are never trusted), and torques at
///    1 kHz between rows (states interpolated linearly);
///  * what the rows imply between them, at the file's own times: the mean
///    velocity over each step from the positions, the mean acceleration from
///    the velocities, the torque at the middle of each step with that mean
///    acceleration, and, where the robot has jerk limits, the mean jerk from
///    the accelerations (the robot rests with zero acceleration before the
///    first row and after the last). A mean cannot exceed the largest value,
///    so none of these can call a motion within its limits infeasible;
///  * that the columns agree (ColumnAgreement);
///  * samples without velocities (accelerations) have them derived: central
///    differences of the positions (velocities) at the rows, and the divided
///    differences of the positions (2 [q0, q1, q2] is a weighted mean of the
///    acceleration, 6 [q0..q3] of the jerk) checked against the limits.
/// Values are taken as written: they are what a controller is sent.
SampleCheck CheckSamples(const RobotModel& model, const SampledTrajectory& trajectory, bool check_torque);

/// The times a result is certified at: every millisecond from 0, every
/// segment boundary of its time scaling (where accelerations may jump) and
/// the end.
std::vector<double> CertificateTimes(const Trajectory& trajectory);

/// A result sampled at CertificateTimes, without torques (the check computes them).
Expected<SampledTrajectory> CertificateSamples(const RobotModel& model, const Trajectory& trajectory);

/// The limits part of a result's certificate (solve/certificate.hpp):
/// CheckSamples of CertificateSamples. The timing stage slows down until
/// this passes, so its verdict is the certificate's.
Expected<SampleCheck> CheckResultSamples(const RobotModel& model, const Trajectory& trajectory, bool check_torque);

/// The largest |acceleration| / limit at the first and last rows (0 for a
/// motion that starts and ends with zero acceleration), and its joint.
struct EndAcceleration {
  double ratio = 0.0;
  int joint = -1;
  bool at_start = true;
};
EndAcceleration EndAccelerations(const RobotModel& model, const SampledTrajectory& trajectory);

}  // namespace sketchmimic
