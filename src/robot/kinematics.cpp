#include "robot/kinematics.hpp"

#include <cassert>
#include <cmath>
#include <string>

namespace sketchmimic {

namespace internal {

// Rotation by angle about a unit axis (Rodrigues' formula).
inline Eigen::Matrix3d AxisRotation(const Eigen::Vector3d& axis, double angle) {
  const double c = std::cos(angle);
  const double s = std::sin(angle);
  const double t = 1.0 - c;
  const double x = axis.x(), y = axis.y(), z = axis.z();
  Eigen::Matrix3d r;
  r << t * x * x + c, t * x * y - s * z, t * x * z + s * y,
       t * x * y + s * z, t * y * y + c, t * y * z - s * x,
       t * x * z - s * y, t * y * z + s * x, t * z * z + c;
  return r;
}

// Fills data.parent_from_body for configuration q. Sizes already checked.
void JointTransforms(const RobotModel& model, RobotData& data, const Eigen::Ref<const Eigen::VectorXd>& q) {
  for (int i = 1; i < data.num_bodies; ++i) {
    const Body& body = model.bodies()[i];
    Transform& x = data.parent_from_body[i];
    const double qi = q[i - 1];
    if (body.type == JointType::kPrismatic) {
      x.rotation = body.parent_from_joint.rotation;
      x.translation = body.parent_from_joint.translation + body.parent_from_joint.rotation * (body.axis * qi);
    } else if (body.axis_index >= 0) {
      // Axis along a coordinate axis: R_placement * Rot(e_k, +-q) only mixes two columns.
      const double c = std::cos(qi);
      const double s = body.axis_sign * std::sin(qi);
      const int k = body.axis_index, a = (k + 1) % 3, b = (k + 2) % 3;
      const Eigen::Matrix3d& rp = body.parent_from_joint.rotation;
      x.rotation.col(k) = rp.col(k);
      x.rotation.col(a) = c * rp.col(a) + s * rp.col(b);
      x.rotation.col(b) = c * rp.col(b) - s * rp.col(a);
      x.translation = body.parent_from_joint.translation;
    } else {
      x.rotation.noalias() = body.parent_from_joint.rotation * AxisRotation(body.axis, qi);
      x.translation = body.parent_from_joint.translation;
    }
  }
}

}  // namespace internal

namespace {

// The point Jacobian's non-zero columns, (dof, column) from the point's body
// to the root: a prismatic joint moves it along its axis, a revolute one
// about it (axis x (p - joint)).
template <typename Visit>
void ForEachJacobianColumn(const RobotModel& model, const RobotData& data, const RobotPoint& point, Visit visit) {
  const Eigen::Vector3d p = PointPosition(model, data, point);
  for (int b = model.links()[point.link].body; b > 0; b = model.bodies()[b].parent) {
    const Body& body = model.bodies()[b];
    const Transform& pose = data.world_from_body[b];
    const Eigen::Vector3d axis = pose.rotation * body.axis;
    visit(b - 1, body.type == JointType::kPrismatic ? axis : Eigen::Vector3d(axis.cross(p - pose.translation)));
  }
}

Status CheckConfiguration(const RobotModel& model, const RobotData& data,
                          const Eigen::Ref<const Eigen::VectorXd>& q, const char* what) {
  if (data.nq != model.nq() || data.num_bodies != static_cast<int>(model.bodies().size())) {
    return InvalidInput("RobotData was made for a different robot (nq " + std::to_string(data.nq) +
                        ", model nq " + std::to_string(model.nq()) + ")");
  }
  if (q.size() != model.nq()) {
    return InvalidInput(std::string(what) + " has size " + std::to_string(q.size()) + ", expected nq = " +
                        std::to_string(model.nq()));
  }
  return Status::Ok();
}

}  // namespace

Status ValidatePoint(const RobotModel& model, const RobotPoint& point) {
  if (point.link < 0 || point.link >= static_cast<int>(model.links().size())) {
    return InvalidInput("link index " + std::to_string(point.link) + " is out of range (robot has " +
                        std::to_string(model.links().size()) + " links)");
  }
  if (!point.offset.allFinite()) return InvalidInput("point offset on link '" + model.links()[point.link].name + "' is not finite");
  return Status::Ok();
}

Status ForwardKinematics(const RobotModel& model, RobotData& data, const Eigen::Ref<const Eigen::VectorXd>& q) {
  SM_RETURN_IF_ERROR(CheckConfiguration(model, data, q, "q"));
  PoseBodies(model, data, q);
  return Status::Ok();
}

void PoseBodies(const RobotModel& model, RobotData& data, const Eigen::Ref<const Eigen::VectorXd>& q) {
  assert(CheckConfiguration(model, data, q, "q").ok());
  internal::JointTransforms(model, data, q);
  data.world_from_body[0] = Transform::Identity();
  for (int i = 1; i < data.num_bodies; ++i) {
    const Transform& parent = data.world_from_body[model.bodies()[i].parent];
    const Transform& local = data.parent_from_body[i];
    Transform& out = data.world_from_body[i];
    out.rotation.noalias() = parent.rotation * local.rotation;
    out.translation = parent.rotation * local.translation + parent.translation;
  }
}

Transform LinkPose(const RobotModel& model, const RobotData& data, int link) {
  assert(link >= 0 && link < static_cast<int>(model.links().size()));
  const Link& l = model.links()[link];
  return data.world_from_body[l.body] * l.body_from_link;
}

Eigen::Vector3d CentreOfMass(const RobotModel& model, const RobotData& data) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double mass = 0.0;
  for (size_t b = 0; b < model.bodies().size(); ++b) {
    const double m = model.bodies()[b].mass_properties.mass;
    sum += m * (data.world_from_body[b] * model.bodies()[b].mass_properties.com);
    mass += m;
  }
  return mass > 0.0 ? Eigen::Vector3d(sum / mass) : data.world_from_body.front().translation;
}

void CentreOfMassJacobian(const RobotModel& model, const RobotData& data, Eigen::Ref<Eigen::Matrix3Xd> jacobian) {
  assert(jacobian.cols() == model.nq());
  jacobian.setZero();
  const double total = model.TotalMass();
  if (!(total > 0.0)) return;
  // Each body's centre of mass moved by the joints between it and the root, weighted by its share of the mass.
  for (size_t b = 1; b < model.bodies().size(); ++b) {
    const double share = model.bodies()[b].mass_properties.mass / total;
    if (share == 0.0) continue;
    const Eigen::Vector3d c = data.world_from_body[b] * model.bodies()[b].mass_properties.com;
    for (int k = static_cast<int>(b); k > 0; k = model.bodies()[k].parent) {
      const Body& body = model.bodies()[k];
      const Transform& pose = data.world_from_body[k];
      const Eigen::Vector3d axis = pose.rotation * body.axis;
      jacobian.col(k - 1) += share * (body.type == JointType::kPrismatic ? axis : Eigen::Vector3d(axis.cross(c - pose.translation)));
    }
  }
}

Eigen::Vector3d PointPosition(const RobotModel& model, const RobotData& data, const RobotPoint& point) {
  assert(point.link >= 0 && point.link < static_cast<int>(model.links().size()));
  const Link& l = model.links()[point.link];
  return data.world_from_body[l.body] * (l.body_from_link * point.offset);
}

Status PointJacobian(const RobotModel& model, const RobotData& data, const RobotPoint& point,
                     Eigen::Ref<Eigen::Matrix3Xd> jacobian) {
  SM_RETURN_IF_ERROR(ValidatePoint(model, point));
  if (jacobian.cols() != model.nq()) {
    return InvalidInput("jacobian has " + std::to_string(jacobian.cols()) + " columns, expected nq = " +
                        std::to_string(model.nq()));
  }
  jacobian.setZero();
  ForEachJacobianColumn(model, data, point, [&](int dof, const Eigen::Vector3d& col) { jacobian.col(dof) = col; });
  return Status::Ok();
}

Eigen::Vector3d PointVelocity(const RobotModel& model, const RobotData& data, const RobotPoint& point,
                              const Eigen::Ref<const Eigen::VectorXd>& qd) {
  assert(ValidatePoint(model, point).ok() && qd.size() == model.nq());
  // The Jacobian's columns, summed as they are made: J qd without J.
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  ForEachJacobianColumn(model, data, point, [&](int dof, const Eigen::Vector3d& col) { v += qd[dof] * col; });
  return v;
}

Status PointHessianContraction(const RobotModel& model, const RobotData& data, const RobotPoint& point,
                               const Eigen::Vector3d& r, Eigen::Ref<Eigen::MatrixXd> out) {
  SM_RETURN_IF_ERROR(ValidatePoint(model, point));
  const int n = model.nq();
  if (out.rows() != n || out.cols() != n) return InvalidInput("Hessian contraction output must be nq x nq");
  out.setZero();
  const Eigen::Vector3d p = PointPosition(model, data, point);
  // Chain of bodies from the point's body to the root, and their axes and columns.
  int chain[256];
  int len = 0;
  for (int b = model.links()[point.link].body; b > 0 && len < 256; b = model.bodies()[b].parent) chain[len++] = b;
  Eigen::Vector3d axis[256], col[256];
  for (int k = 0; k < len; ++k) {
    const int b = chain[k];
    const Transform& pose = data.world_from_body[b];
    axis[k] = pose.rotation * model.bodies()[b].axis;
    col[k] = model.bodies()[b].type == JointType::kPrismatic ? axis[k] : Eigen::Vector3d(axis[k].cross(p - pose.translation));
  }
  // chain[k] is deeper than chain[k + 1]: for i at or above j (index ki >= kj).
  for (int kj = 0; kj < len; ++kj) {
    for (int ki = kj; ki < len; ++ki) {
      if (model.bodies()[chain[ki]].type == JointType::kPrismatic) continue;
      const double v = r.dot(axis[ki].cross(col[kj]));
      const int i = chain[ki] - 1, j = chain[kj] - 1;
      out(i, j) += v;
      if (i != j) out(j, i) += v;
    }
  }
  return Status::Ok();
}

}  // namespace sketchmimic
