#include "robot/robot_model.hpp"

#include <cmath>

namespace sketchmimic {

namespace {

Eigen::Matrix3d Skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return m;
}

}  // namespace

const char* JointTypeName(JointType type) {
  switch (type) {
    case JointType::kRevolute: return "revolute";
    case JointType::kContinuous: return "continuous";
    case JointType::kPrismatic: return "prismatic";
    case JointType::kFixed: return "fixed";
  }
  return "unknown";
}

Eigen::Matrix3d MassProperties::InertiaAboutOrigin() const {
  const Eigen::Matrix3d c = Skew(com);
  return inertia_com + mass * c * c.transpose();
}

MassProperties MassProperties::Combine(const MassProperties& a, const MassProperties& b) {
  MassProperties out;
  out.mass = a.mass + b.mass;
  if (out.mass <= 0.0) return out;
  out.com = (a.mass * a.com + b.mass * b.com) / out.mass;
  const auto shifted = [&out](const MassProperties& p) {
    const Eigen::Matrix3d d = Skew(p.com - out.com);
    return Eigen::Matrix3d(p.inertia_com + p.mass * d * d.transpose());
  };
  out.inertia_com = shifted(a) + shifted(b);
  return out;
}

MassProperties MassProperties::Transformed(const Transform& parent_from_this) const {
  MassProperties out;
  out.mass = mass;
  out.com = parent_from_this * com;
  out.inertia_com = parent_from_this.rotation * inertia_com * parent_from_this.rotation.transpose();
  return out;
}

std::vector<std::string> RobotModel::DofNames() const {
  std::vector<std::string> names;
  names.reserve(nq());
  for (int i = 0; i < nq(); ++i) names.push_back(DofName(i));
  return names;
}

std::optional<int> RobotModel::FindLink(const std::string& link_name) const {
  for (int i = 0; i < static_cast<int>(d_.links.size()); ++i) {
    if (d_.links[i].name == link_name) return i;
  }
  return std::nullopt;
}

std::optional<int> RobotModel::FindJoint(const std::string& joint_name) const {
  for (int i = 0; i < static_cast<int>(d_.joints.size()); ++i) {
    if (d_.joints[i].name == joint_name) return i;
  }
  return std::nullopt;
}

std::optional<int> RobotModel::FindDof(const std::string& joint_name) const {
  const auto joint = FindJoint(joint_name);
  if (!joint || d_.joints[*joint].dof < 0) return std::nullopt;
  return d_.joints[*joint].dof;
}

double RobotModel::TotalMass() const {
  double mass = 0.0;
  for (const Link& link : d_.links) mass += link.has_inertial ? link.mass_properties.mass : 0.0;
  return mass;
}

Eigen::VectorXd RobotModel::LowerLimits() const {
  Eigen::VectorXd v(nq());
  for (int i = 0; i < nq(); ++i) v[i] = d_.limits[i].lower;
  return v;
}

Eigen::VectorXd RobotModel::UpperLimits() const {
  Eigen::VectorXd v(nq());
  for (int i = 0; i < nq(); ++i) v[i] = d_.limits[i].upper;
  return v;
}

Eigen::VectorXd RobotModel::NeutralConfiguration() const {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(nq());
  for (int i = 0; i < nq(); ++i) {
    const DofLimits& l = d_.limits[i];
    if (l.lower > 0.0 || l.upper < 0.0) q[i] = 0.5 * (l.lower + l.upper);
  }
  return q;
}

RobotModel::RobotModel(RobotDescription description) : d_(std::move(description)) {
  std::vector<Body>& bodies = d_.bodies;
  for (Body& body : bodies) body.mass_properties = MassProperties();
  for (const Link& link : d_.links) {
    if (!link.has_inertial || link.mass_properties.mass <= 0.0) continue;
    Body& body = bodies[link.body];
    body.mass_properties =
        MassProperties::Combine(body.mass_properties, link.mass_properties.Transformed(link.body_from_link));
  }
  has_inertials_ = false;
  for (size_t i = 0; i < bodies.size(); ++i) {
    Body& body = bodies[i];
    body.inertia_origin = body.mass_properties.InertiaAboutOrigin();
    body.mass_com = body.mass_properties.mass * body.mass_properties.com;
    if (i > 0 && body.mass_properties.mass > 0.0) has_inertials_ = true;
    body.axis_index = -1;
    for (int k = 0; k < 3; ++k) {
      if (body.axis[(k + 1) % 3] == 0.0 && body.axis[(k + 2) % 3] == 0.0) {
        body.axis_index = k;
        body.axis_sign = body.axis[k] > 0.0 ? 1.0 : -1.0;
      }
    }
  }
  has_acceleration_limits_ = nq() > 0;
  has_jerk_limits_ = false;
  for (const DofLimits& l : d_.limits) {
    if (std::isfinite(l.jerk)) has_jerk_limits_ = true;
    if (!std::isfinite(l.acceleration)) has_acceleration_limits_ = false;
  }
}

RobotModel ScaleLimits(const RobotModel& model, double factor) {
  RobotDescription d = model.description();
  for (DofLimits& l : d.limits) {
    l.velocity *= factor;
    l.acceleration *= factor;
    l.jerk *= factor;
    l.effort *= factor;
  }
  return RobotModel(std::move(d));
}

RobotModel WithoutJerkLimits(const RobotModel& model) {
  RobotDescription d = model.description();
  for (DofLimits& l : d.limits) l.jerk = std::numeric_limits<double>::infinity();
  return RobotModel(std::move(d));
}

Status CheckHasJoints(const RobotModel& model) {
  if (model.nq() == 0) {
    return InvalidInput("robot '" + model.name() + "' has no movable joints: there is no motion to plan");
  }
  return Status::Ok();
}

Status CheckPlannable(const RobotModel& model) {
  SM_RETURN_IF_ERROR(CheckHasJoints(model));
  if (!model.has_acceleration_limits()) {
    for (int i = 0; i < model.nq(); ++i) {
      if (!std::isfinite(model.limits()[i].acceleration)) {
        return InvalidInput("robot '" + model.name() + "' has no acceleration limits (joint '" + model.DofName(i) +
                            "' has none): they come from the limits file NAME.limits.json beside the URDF");
      }
    }
  }
  return Status::Ok();
}

}  // namespace sketchmimic
