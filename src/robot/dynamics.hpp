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
Status PathDynamics(const RobotModel& model, RobotData& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                    const Eigen::Ref<const Eigen::VectorXd>& dq_ds, const Eigen::Ref<const Eigen::VectorXd>& d2q_ds2,
                    Eigen::Ref<Eigen::VectorXd> a, Eigen::Ref<Eigen::VectorXd> b, Eigen::Ref<Eigen::VectorXd> c);

}  // namespace sketchmimic
