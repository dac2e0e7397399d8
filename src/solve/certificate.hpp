// The certificate: what "feasible" and "collision-free" mean, for every
// solver's final verdict and for `sketchmimic check` alike (one code path).
// A motion is certified from samples: a trajectory file's rows at its own
// times, or a solver's result sampled at 1 kHz and at every segment boundary
// of its time scaling. The samples' limits, what they imply between them and
// the agreement of their columns are timing/sampling.hpp's CheckSamples; the
// collision world is checked at every row and at 1 kHz between rows.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "collision/clearance.hpp"
#include "collision/collision_world.hpp"
#include "core/status.hpp"
#include "robot/robot_model.hpp"
#include "timing/sampling.hpp"
#include "timing/scaling/time_scaling.hpp"

namespace sketchmimic {

struct CertificateOptions {
  double tolerance = 1e-3;  ///< Accepted relative excess over a limit (and over what the columns may disagree by).
  bool torque = true;       ///< Check torque limits (where the robot has inertials).
  /// Null: collisions are not checked.
  std::shared_ptr<const CollisionWorld> world;
};

struct Certificate {
  SampleCheck limits;
  ClearanceReport clearance;  ///< checked is false without a world (or one with no pairs).
  double tolerance = 1e-3;

  bool feasible() const { return limits.Feasible(tolerance); }
  bool collision_free() const { return !clearance.checked || clearance.clear(); }
};

/// Certifies samples (a file's rows, or CertificateSamples of a result).
/// Collisions are checked at every row and, between rows more than 1 ms
/// apart, at 1 kHz on positions interpolated linearly.
Certificate CertifySamples(const RobotModel& model, const SampledTrajectory& samples, const CertificateOptions& options);

/// CertifySamples(CertificateSamples(trajectory)) (CertificateSamples and
/// CertificateTimes are in timing/sampling.hpp). `limits` and `clearance` (optional) are checks of
/// the same samples already made (the timing stage's final check, the
/// solver's last collision round), used instead of making them again.
Expected<Certificate> CertifyTrajectory(const RobotModel& model, const Trajectory& trajectory,
                                        const CertificateOptions& options, const ClearanceReport* clearance = nullptr,
                                        const SampleCheck* limits = nullptr);

/// "positions and velocities disagree: joint1 moves 2.8 rad from t = 0.000 s
/// to 0.010 s where its velocities integrate to 0 rad (a motion within its
/// acceleration limit differs by at most 0.0001 rad)"; empty when they agree
/// within the tolerance.
std::string DescribeAgreement(const RobotModel& model, const ColumnAgreement& agreement, double tolerance);

/// Why a result is not feasible: its worst ratios (DescribeRatios) and,
/// where its columns disagree beyond the certificate's default tolerance
/// (a motion that breaks its limits between the samples), that too.
std::string DescribeLimits(const RobotModel& model, const LimitRatios& ratios, const ColumnAgreement& agreement,
                           bool torque_checked);

}  // namespace sketchmimic
