// Rigid-body dynamics on a RobotModel: inverse dynamics (RNEA), the mass
// matrix (CRBA) and the bias terms of M(q) qdd + C(q, qd) + G(q) = tau.
// All vectors are of size nq; the mass matrix is nq x nq. Functions return a
// non-ok Status (and leave outputs untouched) when a size is wrong.
#pragma once

#include <Eigen/Core>

#include "core/status.hpp"
#include "robot/robot_data.hpp"
#include "robot/robot_model.hpp"

namespace sketchmimic {

/// tau = M(q) qdd + C(q, qd) + G(q), with the model's gravity.
Status InverseDynamics(const RobotModel& model, RobotData& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                       const Eigen::Ref<const Eigen::VectorXd>& qd, const Eigen::Ref<const Eigen::VectorXd>& qdd,
                       Eigen::Ref<Eigen::VectorXd> tau);

/// InverseDynamics for sizes known to fit (q, qd, qdd and tau of size nq,
/// `data` made for the model; asserted, as kinematics.hpp's PoseBodies).
void JointTorques(const RobotModel& model, RobotData& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                  const Eigen::Ref<const Eigen::VectorXd>& qd, const Eigen::Ref<const Eigen::VectorXd>& qdd,
                  Eigen::Ref<Eigen::VectorXd> tau);

/// A floating base's motion (issue 29): the root body's pose in the world,
/// its angular velocity and acceleration, and its origin's linear velocity
/// and acceleration, all in world coordinates.
struct BaseMotion {
  Transform world_from_base;
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero(), linear_velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_acceleration = Eigen::Vector3d::Zero(), linear_acceleration = Eigen::Vector3d::Zero();
};

/// The wrench on the base, in world coordinates, the torque about the base's origin.
struct BaseWrench {
  Eigen::Vector3d force = Eigen::Vector3d::Zero(), torque = Eigen::Vector3d::Zero();
};

/// Inverse dynamics on a floating base, with the model's gravity: the joint
/// torques and the wrench that must act on the base (from its contacts:
/// zero for a robot in flight) for the base and joints to move as given.
/// The root body (body 0, its merged links' mass) moves with the base.
Status FloatingInverseDynamics(const RobotModel& model, RobotData& data, const BaseMotion& base,
                               const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& qd,
                               const Eigen::Ref<const Eigen::VectorXd>& qdd, BaseWrench& wrench,
                               Eigen::Ref<Eigen::VectorXd> tau);

/// The mass matrix of the robot on a floating base, (nq + 6) square: the
/// first six coordinates are the base's spatial velocity in its own frame
/// (angular, then its origin's linear velocity), then the joints. It does
/// not depend on the base's pose.
Status FloatingMassMatrix(const RobotModel& model, RobotData& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                          Eigen::Ref<Eigen::MatrixXd> mass_matrix);

/// The joint-space mass matrix M(q) (symmetric positive definite for a robot
/// with mass on every moving body), by the composite rigid-body algorithm.
Status MassMatrix(const RobotModel& model, RobotData& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                  Eigen::Ref<Eigen::MatrixXd> mass_matrix);

/// Coriolis and centrifugal torques C(q, qd) (no gravity). Quadratic in qd.
Status CoriolisForces(const RobotModel& model, RobotData& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                      const Eigen::Ref<const Eigen::VectorXd>& qd, Eigen::Ref<Eigen::VectorXd> coriolis);

/// Gravity torques G(q).
Status GravityForces(const RobotModel& model, RobotData& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                     Eigen::Ref<Eigen::VectorXd> gravity);

/// The coefficients of the torque along a path q(s) (paper eq. 7):
///   tau = a sdd + b sd^2 + c,  with  a = M(q) q',  b = M(q) q'' + C(q, q'),  c = G(q),
/// where q' = dq/ds and q'' = d2q/ds2 at the path point. One pass computes all three.
/// With `base`, also the coefficients of the wrench on the fixed root (world
/// coordinates, torque about its origin): what a floating base standing on
/// its contacts needs from them, w = a sdd + b sd^2 + c (robot/stance.hpp).
struct PathWrench {
  BaseWrench a, b, c;
};
Status PathDynamics(const RobotModel& model, RobotData& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                    const Eigen::Ref<const Eigen::VectorXd>& dq_ds, const Eigen::Ref<const Eigen::VectorXd>& d2q_ds2,
                    Eigen::Ref<Eigen::VectorXd> a, Eigen::Ref<Eigen::VectorXd> b, Eigen::Ref<Eigen::VectorXd> c,
                    PathWrench* base = nullptr);

}  // namespace sketchmimic
