// Why the robot is slow here: at every node of the timing grid, the limit
// that binds (its kind and joint) and the largest path speed the velocity
// limits admit there (the velocity-limit curve of the phase plane), with a
// summary of how much of the motion's time each kind and joint binds.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "robot/robot_model.hpp"
#include "timing/feasibility.hpp"
#include "timing/scaling/time_scaling.hpp"

namespace sketchmimic {

/// A limit binds where its ratio is at least this (1 % short of the limit).
inline constexpr double kBindingRatio = 0.99;

struct BindingPoint {
  double s = 0.0, t = 0.0;
  double sd = 0.0;      ///< The path speed there.
  double sd_max = 0.0;  ///< The velocity-limit curve: the largest sd the velocity limits allow (inf where p' = 0).
  LimitKind kind = LimitKind::kNone;
  int joint = -1;       ///< Joint of the binding limit (-1 for none).
  double ratio = 0.0;   ///< Its ratio (the largest of all limits there).
};

struct BindingJoint {
  int joint = -1;
  std::string name;
  double share = 0.0;  ///< Share of the motion's time one of its limits binds.
};

struct BindingSummary {
  std::array<double, kLimitKinds> share{};  ///< Share of the motion's time each kind binds (sums to 1).
  std::vector<BindingJoint> top_joints;     ///< Up to three joints that bind longest.
};

/// Samples per segment of the timing grid: its node and the quarter points,
/// where the smooth profile's limits are also enforced (constraints/smooth_terms.hpp), so
/// a limit that binds between two nodes is seen.
inline constexpr int kBindingSamplesPerSegment = 4;

struct BindingReport {
  /// kBindingSamplesPerSegment per segment of the timing grid plus the end, s = 0..1.
  std::vector<BindingPoint> points;
  BindingSummary summary;
};

/// Evaluates the limits at every node and quarter point of the trajectory's
/// timing grid (the same inverse dynamics as the dense check; torque skipped
/// when check_torque is false, jerk where the robot has jerk limits and the
/// scaling is smooth). Where several limits bind, the largest ratio names it.
BindingReport AnalyzeBinding(const RobotModel& model, const Trajectory& trajectory, bool check_torque);

/// "velocity 35 %, acceleration 20 %, ..., none 10 %; most: joint2 40 %, ...".
std::string DescribeBinding(const RobotModel& model, const BindingSummary& summary);

}  // namespace sketchmimic
