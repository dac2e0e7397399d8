// Replaying a trajectory in MuJoCo before it goes to a robot: a tracking
// controller (our inverse dynamics as feedforward plus PD on the error,
// gains scaled by each joint's effective inertia, or computed torque) drives
// one torque motor per joint, clipped at its effort limit as the hardware
// would, at 1 kHz; then the last pose is held for a while. What comes back:
// per joint the tracking error and the share of time its actuator was
// saturated, the contacts MuJoCo saw that our collision model does not
// allow, how far each mimicked point drifted from its planned path (and its
// stroke), the error left after the hold, and a verdict against thresholds.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "collision/collision_world.hpp"
#include "core/progress.hpp"
#include "core/status.hpp"
#include "robot/kinematics.hpp"
#include "robot/robot_model.hpp"
#include "sim/stance_replay.hpp"
#include "sketch/sketch.hpp"
#include "timing/sampling.hpp"

namespace sketchmimic {

enum class TrackingController {
  kPd,              ///< tau = ID(q_ref, qd_ref, qdd_ref) + m_eff(q) (kp e + kd e'), per joint.
  kComputedTorque,  ///< tau = ID(q, qd, qdd_ref + kp e + kd e'), with the full mass matrix.
};
Expected<TrackingController> ParseTrackingController(const std::string& name);
const char* TrackingControllerName(TrackingController c);

/// The default gains: kp = w^2, kd = 2 w (critically damped at w rad/s),
/// in 1/s^2 and 1/s; the pd controller multiplies them by each joint's
/// effective inertia 1/(M(q)^-1)_jj at the current pose (the inertia the
/// joint feels with the others free), computed torque by M(q).
inline constexpr double kDefaultTrackingBandwidth = 40.0;

struct SimulateOptions {
  TrackingController controller = TrackingController::kPd;
  double kp = kDefaultTrackingBandwidth * kDefaultTrackingBandwidth;  ///< 1/s^2
  double kd = 2.0 * kDefaultTrackingBandwidth;                         ///< 1/s
  /// MuJoCo's step (s); 0: 1 ms, and 0.5 ms for a standing robot (at 1 ms
  /// the soles creep along the floor, 1 mm/s on the G1 standing still; at
  /// 0.5 ms 0.16 mm/s).
  double timestep = 0.0;
  double hold = 0.5;         ///< Seconds the last pose is held after the motion.
  // Thresholds of the verdict.
  double max_error = 0.02;   ///< Joint tracking error (rad, or m for a prismatic joint).
  double max_drift = 0.01;   ///< A mimicked point from its planned path (m).
  double max_settle = 0.005; ///< Joint error at the end of the hold (rad or m).
  double max_depth = 0.001;  ///< A contact deeper than this fails (m).
  /// A joint faster than its velocity limit by more than this share fails:
  /// a drive faults on overspeed, which MuJoCo's motors do not model.
  double max_overspeed = 0.05;
  /// Refuse longer replays (s): ten minutes at 1 kHz, whose kept samples
  /// (keep_samples) take 0.56 GB for the G1's 29 joints.
  double max_duration = 600.0;
  bool keep_samples = false;  ///< Fill SimulateReport::simulated.
  // A standing robot's (model.stance(): the base floats, the soles rest on the floor).
  double max_base_drift = 0.05;  ///< The root link's origin from its planned place (m).
  double max_slip = 0.01;        ///< A sole point's move along the floor (m).
  double max_lift = 0.005;       ///< A sole point's rise off the floor (m).
  double max_tilt = 0.26;        ///< Upright at the end: the base within this rotation of its plan (rad, 15 deg).
  double standing_hold = 1.0;    ///< A standing robot is held at least this long (s) before "upright" is judged.
};
Status ValidateSimulateOptions(const SimulateOptions& options);

/// A mimicked point to follow, and optionally the stroke it mimics.
struct SimulatedPoint {
  std::string name;  ///< As the user gave it ("link6@0,0,0.1").
  RobotPoint point;
  const Sketch* stroke = nullptr;  ///< Optional (owned by the caller).
};

struct JointTracking {
  std::string joint;
  double max_error = 0.0, rms_error = 0.0, max_error_time = 0.0;
  double saturated_share = 0.0;  ///< Of the simulated steps (motion and hold).
  double max_speed_ratio = 0.0;  ///< Largest |qd| / velocity limit of the simulated joint.
  double overspeed_share = 0.0;  ///< Of the steps, faster than its velocity limit.
  double settle_error = 0.0;     ///< |q - q_end| at the end of the hold.
};

struct PointDrift {
  std::string name;
  double max_drift = 0.0, rms_drift = 0.0, max_drift_time = 0.0;  ///< Simulated against planned (m).
  bool has_stroke = false;
  double stroke_planned = 0.0, stroke_simulated = 0.0;  ///< Farthest from the stroke's polyline (m).
};

struct SimContact {
  std::string pair;           ///< "link2 / floor" (CollisionWorld::PairName).
  double first_time = 0.0, last_time = 0.0, max_depth = 0.0, max_depth_time = 0.0;
  int steps = 0;
};

struct SimulateReport {
  std::string controller;
  double kp = 0.0, kd = 0.0, timestep = 0.0, duration = 0.0, hold = 0.0;
  int steps = 0;
  SimulateOptions thresholds;
  std::vector<JointTracking> joints;
  std::vector<PointDrift> points;
  std::vector<SimContact> contacts;
  int checked_pairs = 0, static_pairs = 0;
  bool unstable = false;
  double unstable_time = 0.0;
  bool tracked = false;
  /// What failed first (in time), "" when tracked: "shoulder tracking error 0.031 rad > 0.02 at 1.203 s".
  std::string first_failure;
  std::vector<std::string> failures;  ///< Every threshold that failed, first one first.
  SampledTrajectory simulated;        ///< keep_samples: at the simulator's rate, tau what the motors applied.
  bool standing = false;              ///< The robot stood on its stance (floating base, soles on the floor).
  StanceTracking stance;              ///< When standing.
  /// keep_samples and standing: the base's pose per kept sample (MuJoCo's
  /// free joint: x y z, quaternion w x y z).
  Eigen::Matrix<double, Eigen::Dynamic, 7> base;
};

/// Replays `planned` (its joints named as the model's; missing velocities
/// and accelerations derived from the positions) on `model` in MuJoCo, with
/// `world`'s shapes and checked pairs as its collision model. kCancelled
/// when `stop` is requested.
Expected<SimulateReport> SimulateTrajectory(const RobotModel& model, const CollisionWorld& world,
                                            const SampledTrajectory& planned, const std::vector<SimulatedPoint>& points,
                                            const SimulateOptions& options, const StopToken& stop = {});

}  // namespace sketchmimic
