#include "sim/stance_replay.hpp"

#include <Eigen/Geometry>
#include <Eigen/Cholesky>
#include <Eigen/QR>
#include <cstdlib>

namespace sketchmimic {

Status StanceFeedforward(const RobotModel& model, RobotData& data, const Eigen::VectorXd& q,
                         const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd, Eigen::VectorXd& tau) {
  const Stance* stance = model.stance();
  if (!stance) return Internal("StanceFeedforward: the model is not standing");
  BaseMotion held;
  BaseWrench w;
  tau.resize(model.nq());
  SM_RETURN_IF_ERROR(FloatingInverseDynamics(model, data, held, q, qd, qdd, w, tau));
  // Sole forces f (3 per point) whose wrench about the base's origin is w:
  // [I ...; [p_c]x ...] f = (force, torque), the least-norm solution.
  SM_RETURN_IF_ERROR(ForwardKinematics(model, data, q));
  const int nc = static_cast<int>(stance->contacts.size());
  Eigen::MatrixXd a(6, 3 * nc);
  std::vector<Eigen::Vector3d> p(nc);
  for (int c = 0; c < nc; ++c) {
    p[c] = PointPosition(model, data, {stance->contacts[c].link, stance->contacts[c].offset});
    Eigen::Matrix3d cross;
    cross << 0.0, -p[c].z(), p[c].y(), p[c].z(), 0.0, -p[c].x(), -p[c].y(), p[c].x(), 0.0;
    a.block<3, 3>(0, 3 * c).setIdentity();
    a.block<3, 3>(3, 3 * c) = cross;
  }
  Eigen::Matrix<double, 6, 1> target;
  target << w.force, w.torque;
  // Weighted least norm, the tangential components 100 times dearer: the
  // moments come from the normal forces' spread, not from shear at the soles
  // (whose lever arm to the base is the legs' length, so plain least norm
  // would prefer it and the legs would push the feet apart along the floor).
  const Eigen::Matrix3d nn = stance->normal * stance->normal.transpose();
  const Eigen::Matrix3d w_inv = nn + 0.01 * (Eigen::Matrix3d::Identity() - nn);  // per point (block diagonal)
  Eigen::MatrixXd aw(6, 3 * nc);
  for (int c = 0; c < nc; ++c) aw.block<6, 3>(0, 3 * c) = a.block<6, 3>(0, 3 * c) * w_inv;
  const Eigen::VectorXd f = aw.transpose() * (aw * a.transpose()).ldlt().solve(target);
  Eigen::Matrix3Xd jac(3, model.nq());
  for (int c = 0; c < nc; ++c) {
    SM_RETURN_IF_ERROR(PointJacobian(model, data, {stance->contacts[c].link, stance->contacts[c].offset}, jac));
    tau -= jac.transpose() * f.segment<3>(3 * c);
  }
  return Status::Ok();
}

Status StanceEffectiveInertia(const RobotModel& model, RobotData& data, const Eigen::VectorXd& q,
                              Eigen::VectorXd& inertia) {
  const Stance* stance = model.stance();
  if (!stance) return Internal("StanceEffectiveInertia: the model is not standing");
  const int n = model.nq(), nv = n + 6;
  Eigen::MatrixXd mass(nv, nv);
  SM_RETURN_IF_ERROR(FloatingMassMatrix(model, data, q, mass));
  SM_RETURN_IF_ERROR(ForwardKinematics(model, data, q));
  const std::vector<bool> chain = StanceChainJoints(model);
  const Eigen::MatrixXd joints = mass.bottomRightCorner(n, n);
  const Eigen::VectorXd free_inverse = joints.llt().solve(Eigen::MatrixXd::Identity(n, n)).diagonal();
  inertia.resize(n);
  for (int j = 0; j < n; ++j) {
    inertia[j] = 1.0 / free_inverse[j];
    if (!chain[j]) continue;
    // The joint's motion in the root's frame (w, v); S^T M_base S is the
    // whole robot's inertia about its axis, M_jj that of what it carries.
    const Body& body = model.bodies()[j + 1];
    const Transform& x = data.world_from_body[j + 1];
    Eigen::Matrix<double, 6, 1> s = Eigen::Matrix<double, 6, 1>::Zero();
    const Eigen::Vector3d axis = x.rotation * body.axis;
    if (body.type == JointType::kPrismatic) {
      s.tail<3>() = axis;
    } else {
      s.head<3>() = axis;
      s.tail<3>() = x.translation.cross(axis);
    }
    inertia[j] = std::max(inertia[j], s.dot(mass.topLeftCorner<6, 6>() * s) - mass(6 + j, 6 + j));
  }
  return Status::Ok();
}

Transform FreeJointPose(const double* qpos) {
  Transform t;
  t.translation = Eigen::Vector3d(qpos[0], qpos[1], qpos[2]);
  t.rotation = Eigen::Quaterniond(qpos[3], qpos[4], qpos[5], qpos[6]).normalized().toRotationMatrix();
  return t;
}

std::vector<Eigen::Vector3d> SolePoints(const RobotModel& model, const RobotData& data, const Transform& base) {
  std::vector<Eigen::Vector3d> out;
  if (!model.stance()) return out;
  for (const StanceContact& c : model.stance()->contacts) out.push_back(base * PointPosition(model, data, {c.link, c.offset}));
  return out;
}

}  // namespace sketchmimic
