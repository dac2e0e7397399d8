// Forward kinematics and point Jacobians (free functions on a constant model
// and a per-thread RobotData workspace).
#pragma once

#include <Eigen/Core>

#include "core/status.hpp"
#include "robot/robot_data.hpp"
#include "robot/robot_model.hpp"

namespace sketchmimic {

/// A point fixed on a link: the link index and its position in the link frame.
struct RobotPoint {
  int link = 0;
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  bool operator==(const RobotPoint& other) const = default;
};

/// Computes the pose of every body for configuration q (size nq).
/// Results land in data.parent_from_body and data.world_from_body.
Status ForwardKinematics(const RobotModel& model, RobotData& data, const Eigen::Ref<const Eigen::VectorXd>& q);

/// ForwardKinematics for a configuration known to fit: its size checked once
/// where it came in (a trajectory solved or read for this model, the model's
/// neutral pose, joint sliders sized from it) and `data` made for the model.
/// Nothing to report: the sizes are asserted (debug builds), not returned.
void PoseBodies(const RobotModel& model, RobotData& data, const Eigen::Ref<const Eigen::VectorXd>& q);

/// Pose of a link in the root frame. Requires ForwardKinematics first.
Transform LinkPose(const RobotModel& model, const RobotData& data, int link);

/// Root-frame position of a point on a link. Requires ForwardKinematics first.
Eigen::Vector3d PointPosition(const RobotModel& model, const RobotData& data, const RobotPoint& point);

/// The robot's centre of mass in the root frame (the root body's origin
/// when it has no mass). Requires ForwardKinematics (or posed bodies) first.
Eigen::Vector3d CentreOfMass(const RobotModel& model, const RobotData& data);
/// Its 3 x nq Jacobian d(centre of mass)/dq (zero without mass). Requires
/// ForwardKinematics first; `jacobian` must be 3 x nq.
void CentreOfMassJacobian(const RobotModel& model, const RobotData& data, Eigen::Ref<Eigen::Matrix3Xd> jacobian);

/// The 3 x nq Jacobian d(position)/dq of a point on a link, in the root frame.
/// Columns of dofs that do not move the point are zero. Requires
/// ForwardKinematics first. `jacobian` must be 3 x nq.
Status PointJacobian(const RobotModel& model, const RobotData& data, const RobotPoint& point,
                     Eigen::Ref<Eigen::Matrix3Xd> jacobian);

/// The root-frame velocity J(q) qd of a valid point (ValidatePoint) at the
/// pose PoseBodies or ForwardKinematics left in `data`; qd of size nq
/// (asserted, like PoseBodies).
Eigen::Vector3d PointVelocity(const RobotModel& model, const RobotData& data, const RobotPoint& point,
                              const Eigen::Ref<const Eigen::VectorXd>& qd);

/// Contraction of the point's position Hessian with a vector r:
/// out(i, j) = sum_c r_c d2p_c / dq_i dq_j (nq x nq, symmetric). Uses
/// d(col_j)/dq_i = a_i x col_j for a revolute joint i at or before j on the
/// chain (0 for prismatic i), where col_j is column j of the point Jacobian.
/// Requires ForwardKinematics first.
Status PointHessianContraction(const RobotModel& model, const RobotData& data, const RobotPoint& point,
                               const Eigen::Vector3d& r, Eigen::Ref<Eigen::MatrixXd> out);

/// Checks that a point refers to an existing link and has a finite offset.
Status ValidatePoint(const RobotModel& model, const RobotPoint& point);

}  // namespace sketchmimic
