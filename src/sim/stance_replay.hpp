// Replaying a standing robot (model.stance()): the root link floats on six
// free degrees of freedom and the soles rest on the floor with friction
// (sim/mjcf.hpp's stance). The joints' feedforward is the floating-base
// inverse dynamics at the reference, the contact wrench the plan needs
// spread over the sole points (least squares) and taken off through the
// legs' Jacobians; what is measured: the base's drift and tilt from its
// planned pose, each stance link's slip along the floor and lift off it, and
// whether the robot is upright at the end.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "robot/kinematics.hpp"
#include "robot/robot_data.hpp"
#include "robot/robot_model.hpp"
#include "robot/stance.hpp"

namespace sketchmimic {

/// Joint torques for the reference (q, qd, qdd) of a standing robot whose
/// root is held where the plan has it: FloatingInverseDynamics less the
/// sole forces' share, J_c^T f_c, of the contact wrench (tau of size nq).
Status StanceFeedforward(const RobotModel& model, RobotData& data, const Eigen::VectorXd& q,
                         const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd, Eigen::VectorXd& tau);

/// The inertia the PD gains of a standing robot scale by: with the feet
/// planted, a joint between the root and a stance link turns the rest of
/// the robot about its axis (not what hangs below it, as with the root
/// fixed), so it gets the larger of that inertia and the one it feels with
/// the others free; the other joints keep the latter.
Status StanceEffectiveInertia(const RobotModel& model, RobotData& data, const Eigen::VectorXd& q,
                              Eigen::VectorXd& inertia);

/// Where the base and the feet went.
struct FootTracking {
  std::string link;
  double max_slip = 0.0, max_slip_time = 0.0;  ///< Largest move of a sole point along the floor (m).
  double max_lift = 0.0, max_lift_time = 0.0;  ///< Largest rise of a sole point off the floor (m).
};

struct StanceTracking {
  double friction = 0.0;
  double max_base_drift = 0.0, max_base_drift_time = 0.0;  ///< The root link's origin from its planned place (m).
  double max_tilt = 0.0, max_tilt_time = 0.0;              ///< Its rotation from its planned attitude (rad).
  double final_tilt = 0.0, final_drop = 0.0;               ///< At the end: tilt (rad), and how far it sank (m).
  bool upright = true;
  std::vector<FootTracking> feet;
};

/// The base's pose from MuJoCo's free joint (position, quaternion w x y z).
Transform FreeJointPose(const double* qpos);

/// The world positions of the stance's sole points with the base at `base`
/// and the joints where `data` was posed (ForwardKinematics first).
std::vector<Eigen::Vector3d> SolePoints(const RobotModel& model, const RobotData& data, const Transform& base);

}  // namespace sketchmimic
