// Dense feasibility checks: how close a trajectory comes to each limit.
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "robot/robot_data.hpp"
#include "robot/robot_model.hpp"
#include "timing/scaling/time_scaling.hpp"

namespace sketchmimic {

/// The kinds of limit a trajectory can bind (kNone: nothing binds).
/// kBalance: a standing robot's ZMP in its support polygon and contact force
/// in its friction cone (robot/stance.hpp's BalanceRatio; joint -1).
enum class LimitKind { kNone, kVelocity, kAcceleration, kJerk, kTorque, kBalance };
inline constexpr int kLimitKinds = 6;
/// "none", "velocity", "acceleration", "jerk", "torque", "balance".
const char* LimitKindName(LimitKind kind);
/// The kinds of a dynamic limit, in the order reports list them.
inline constexpr std::array<LimitKind, 5> kDynamicLimits = {LimitKind::kVelocity, LimitKind::kAcceleration,
                                                            LimitKind::kTorque, LimitKind::kJerk,
                                                            LimitKind::kBalance};

/// The worst |value| / limit of one kind over joints (1 = at the limit), and where it happened.
struct LimitExtreme {
  double ratio = 0.0;  ///< Jerk: only where the robot has jerk limits; infinite where the acceleration jumps.
  int joint = -1;
  double time = 0.0;
  /// The worst value was not a value of the samples but implied by them: a
  /// mean velocity from two positions, a mean acceleration from two
  /// velocities, a divided difference of positions (timing/sampling.hpp).
  bool implied = false;
};

/// The worst ratio of each kind of limit, and the largest excess over a position limit.
struct LimitRatios {
  std::array<LimitExtreme, kLimitKinds> kinds;  ///< Indexed by LimitKind (kNone unused).
  double position_excess = 0.0;  ///< Largest distance beyond a position limit (rad or m); 0 if within.
  int position_joint = -1;
  double position_time = 0.0;
  /// The largest ratio stage 2's rows can answer for (Max() but for a
  /// standing robot's balance and legs' torques, which the certificate
  /// judges with the soles carrying the body: here what the rows see, the
  /// ZMP, the total friction and the root-held torques). A sample over a
  /// limit only by what the rows leave free gets no constraint point.
  double refinable = 0.0;

  LimitExtreme& operator[](LimitKind kind) { return kinds[static_cast<int>(kind)]; }
  const LimitExtreme& operator[](LimitKind kind) const { return kinds[static_cast<int>(kind)]; }
  /// The largest ratio of the four kinds.
  double Max() const;
  /// Merges another sample's ratios into this one.
  void Merge(const LimitRatios& other);
};

/// Ratios of one state; torques by inverse dynamics (skipped when
/// check_torque is false or the robot has no inertials), and for a standing
/// robot (model.stance()) its balance from the same pass (the fixed root's
/// wrench). tau receives the torques.
/// Jerks are checked when qddd is given (joints without a jerk limit skipped).
LimitRatios EvaluateLimits(const RobotModel& model, RobotData& data, const Eigen::VectorXd& q,
                           const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd, bool check_torque, double t,
                           Eigen::VectorXd* tau = nullptr, const Eigen::VectorXd* qddd = nullptr);

struct FeasibilityReport {
  LimitRatios ratios;
  int samples = 0;
  /// States whose worst ratio exceeded the threshold (for refinement).
  std::vector<PathState> violations;
  std::vector<double> violation_ratios;
  bool Feasible(double tolerance) const { return ratios.Max() <= 1.0 + tolerance && ratios.position_excess <= 1e-9; }
};

/// Samples the trajectory at `rate_hz` plus its end point and at every
/// segment boundary (both sides), and records states whose worst ratio
/// exceeds 1 + record_threshold. Where the robot has jerk limits, jerk is
/// checked too: a smooth scaling's at every sample, a piecewise-linear
/// scaling's is infinite (its acceleration jumps at the nodes).
FeasibilityReport CheckTrajectory(const RobotModel& model, const Trajectory& trajectory, double rate_hz,
                                  bool check_torque, double record_threshold = 1e300);

/// A human-readable summary, e.g. "velocity 0.98 (joint2 at 1.23 s), ...";
/// jerk is included where the robot has jerk limits.
std::string DescribeRatios(const RobotModel& model, const LimitRatios& ratios, bool torque_checked);

}  // namespace sketchmimic
