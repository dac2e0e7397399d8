#include "reference/kdl_reference.hpp"

#include <cstdio>
#include <cstdlib>
#include <kdl/frames.hpp>
#include <kdl/rigidbodyinertia.hpp>
#include <kdl/rotationalinertia.hpp>
#include <urdf_parser/urdf_parser.h>

namespace sketchmimic::testing {

namespace {

KDL::Vector ToKdl(const urdf::Vector3& v) { return KDL::Vector(v.x, v.y, v.z); }

KDL::Frame ToKdl(const urdf::Pose& p) {
  return KDL::Frame(KDL::Rotation::Quaternion(p.rotation.x, p.rotation.y, p.rotation.z, p.rotation.w),
                    ToKdl(p.position));
}

// KDL's joint inertia is the armature (its RNE adds inertia * qdd).
KDL::Joint ToKdl(const urdf::JointSharedPtr& joint, const std::map<std::string, double>& armature) {
  const KDL::Frame origin = ToKdl(joint->parent_to_joint_origin_transform);
  const KDL::Vector axis = origin.M * ToKdl(joint->axis);
  const auto it = armature.find(joint->name);
  const double inertia = it == armature.end() ? 0.0 : it->second;
  switch (joint->type) {
    case urdf::Joint::REVOLUTE:
    case urdf::Joint::CONTINUOUS: return KDL::Joint(joint->name, origin.p, axis, KDL::Joint::RotAxis, 1, 0, inertia);
    case urdf::Joint::PRISMATIC: return KDL::Joint(joint->name, origin.p, axis, KDL::Joint::TransAxis, 1, 0, inertia);
    default: return KDL::Joint(joint->name, KDL::Joint::Fixed);
  }
}

KDL::RigidBodyInertia ToKdl(const urdf::InertialSharedPtr& inertial) {
  if (!inertial) return KDL::RigidBodyInertia::Zero();
  const KDL::Frame origin = ToKdl(inertial->origin);
  const KDL::RotationalInertia urdf_inertia(inertial->ixx, inertial->iyy, inertial->izz, inertial->ixy,
                                            inertial->ixz, inertial->iyz);
  // Rotate the inertia about the centre of mass into the link frame.
  const KDL::RigidBodyInertia rotated = origin.M * KDL::RigidBodyInertia(0.0, KDL::Vector::Zero(), urdf_inertia);
  return KDL::RigidBodyInertia(inertial->mass, origin.p, rotated.getRotationalInertia());
}

void AddChildren(const urdf::LinkConstSharedPtr& link, KDL::Tree& tree, const std::map<std::string, double>& armature) {
  for (const auto& child : link->child_links) {
    const KDL::Segment segment(child->name, ToKdl(child->parent_joint, armature),
                               ToKdl(child->parent_joint->parent_to_joint_origin_transform),
                               ToKdl(child->inertial));
    if (!tree.addSegment(segment, link->name)) {
      std::fprintf(stderr, "KDL: cannot add segment %s\n", child->name.c_str());
      std::abort();
    }
    AddChildren(child, tree, armature);
  }
}

}  // namespace

KdlReference BuildKdlReference(const std::string& urdf_path, const std::map<std::string, double>& armature) {
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDFFile(urdf_path);
  if (!model) {
    std::fprintf(stderr, "KDL reference: urdfdom cannot parse %s\n", urdf_path.c_str());
    std::abort();
  }
  KdlReference ref;
  ref.root = model->getRoot()->name;
  ref.tree = KDL::Tree(ref.root);
  AddChildren(model->getRoot(), ref.tree, armature);
  for (const auto& [name, element] : ref.tree.getSegments()) {
    const KDL::Segment& segment = GetTreeElementSegment(element);
    if (segment.getJoint().getType() != KDL::Joint::None) {
      ref.q_index_of_joint[segment.getJoint().getName()] = GetTreeElementQNr(element);
    }
  }
  return ref;
}

}  // namespace sketchmimic::testing
