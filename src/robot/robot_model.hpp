// RobotModel: the constant description of a robot (tree, joint placements,
// limits, inertias, visual geometry). Built once by a loader (io/robot_loader)
// and shared read-only between threads as std::shared_ptr<const RobotModel>.
// Per-thread scratch space lives in RobotData (robot/robot_data.hpp).
//
// Two views of the same tree:
//  * links and joints exactly as the URDF names them (for users, files and
//    drawing), including fixed joints;
//  * bodies: the rigid bodies that move independently. Links connected by
//    fixed joints are merged into one body with their inertias combined, so
//    the algorithms in kinematics.hpp and dynamics.hpp loop over exactly one
//    body per degree of freedom. Body 0 is the fixed root (world); body i >= 1
//    is moved by degree of freedom i - 1, and parents come before children.
#pragma once

#include <Eigen/Geometry>
#include <limits>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "core/status.hpp"

namespace sketchmimic {

struct Stance;  // robot/stance.hpp

enum class JointType { kRevolute, kContinuous, kPrismatic, kFixed };

const char* JointTypeName(JointType type);

/// A rigid transform x_parent = rotation * x_child + translation.
struct Transform {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();

  static Transform Identity() { return Transform(); }
  bool operator==(const Transform& other) const {
    return rotation == other.rotation && translation == other.translation;
  }
  Transform operator*(const Transform& other) const {
    return Transform{rotation * other.rotation, rotation * other.translation + translation};
  }
  Eigen::Vector3d operator*(const Eigen::Vector3d& point) const { return rotation * point + translation; }
  Transform Inverse() const {
    const Eigen::Matrix3d rt = rotation.transpose();
    return Transform{rt, -(rt * translation)};
  }
  Eigen::Isometry3d ToIsometry() const {
    Eigen::Isometry3d iso = Eigen::Isometry3d::Identity();
    iso.linear() = rotation;
    iso.translation() = translation;
    return iso;
  }
};

/// Mass properties of a rigid body, expressed in that body's frame.
struct MassProperties {
  double mass = 0.0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();            ///< Centre of mass.
  Eigen::Matrix3d inertia_com = Eigen::Matrix3d::Zero();    ///< Rotational inertia about the centre of mass.

  /// Rotational inertia about the frame origin: I_com + m [c]x [c]x^T.
  Eigen::Matrix3d InertiaAboutOrigin() const;
  /// Combines two sets of mass properties given in the same frame.
  static MassProperties Combine(const MassProperties& a, const MassProperties& b);
  /// Re-expresses these properties in a parent frame, given parent_from_this.
  MassProperties Transformed(const Transform& parent_from_this) const;
};

/// Visual or collision geometry of a link, for drawing and picking.
struct Geometry {
  enum class Kind { kMesh, kBox, kCylinder, kSphere };
  Kind kind = Kind::kMesh;
  Transform link_from_geometry;              ///< Placement in the link frame.
  std::string mesh_uri;                      ///< As written in the URDF (kMesh only).
  std::string mesh_path;                     ///< Resolved file path; empty if it could not be found.
  Eigen::Vector3d mesh_scale = Eigen::Vector3d::Ones();
  Eigen::Vector3d box_size = Eigen::Vector3d::Zero();
  double radius = 0.0;                       ///< Cylinder or sphere.
  double length = 0.0;                       ///< Cylinder, along its local z axis.
  std::optional<Eigen::Vector4d> rgba;       ///< Material colour if the URDF gives one.
};

struct Link {
  std::string name;
  int parent_joint = -1;                     ///< Index into joints; -1 for the root link.
  int body = 0;                              ///< Body this link is rigidly attached to.
  Transform body_from_link;                  ///< Pose of the link frame in the body frame.
  bool has_inertial = false;
  MassProperties mass_properties;            ///< In the link frame (the URDF's <inertial>).
  std::vector<Geometry> visuals;
  std::vector<Geometry> collisions;
};

struct Joint {
  std::string name;
  JointType type = JointType::kFixed;
  int parent_link = -1;
  int child_link = -1;
  Transform parent_from_joint;               ///< The URDF <origin>: joint frame in the parent link frame.
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();  ///< Unit axis in the joint frame.
  int dof = -1;                              ///< Index into q; -1 for fixed joints.
  /// The URDF's <dynamics>: viscous damping (N m s/rad or N s/m) and Coulomb
  /// friction (N m or N). The planner's dynamics leave them out (a
  /// controller compensates them); the simulator (sim/) applies them.
  double damping = 0.0, friction = 0.0;
};

/// A moving rigid body (one per degree of freedom) or the fixed root.
struct Body {
  int parent = -1;                           ///< Parent body; -1 for the root body 0.
  int joint = -1;                            ///< URDF joint moving this body; -1 for the root.
  JointType type = JointType::kFixed;
  Transform parent_from_joint;               ///< Joint frame at q = 0 in the parent body frame.
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  ///< Unit axis in the body frame.
  MassProperties mass_properties;            ///< All links merged into this body, in the body frame.
  Eigen::Matrix3d inertia_origin = Eigen::Matrix3d::Zero();  ///< Cached InertiaAboutOrigin().
  Eigen::Vector3d mass_com = Eigen::Vector3d::Zero();        ///< Cached mass * com.
  int axis_index = -1;    ///< 0/1/2 if axis is +-x/y/z (fast joint transforms), else -1.
  double axis_sign = 1.0; ///< Sign of the axis when axis_index >= 0.
};

/// Limits of one degree of freedom, in SI units (rad or m, per second ...).
struct DofLimits {
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  double velocity = std::numeric_limits<double>::infinity();
  double acceleration = std::numeric_limits<double>::infinity();
  double jerk = std::numeric_limits<double>::infinity();  ///< rad/s^3 or m/s^3; infinite: not limited.
  double effort = std::numeric_limits<double>::infinity();
  /// Not a limit but the drive's: the rotor's inertia seen through the
  /// gearbox (kg m^2, or kg for a prismatic joint), added to the joint's
  /// diagonal of the mass matrix (tau += armature qdd). From the limits file.
  double armature = 0.0;

  bool operator==(const DofLimits& other) const = default;
};

/// What a loader fills in: the tree, limits and gravity as read from files.
/// Body mass properties and caches are left to RobotModel's constructor.
struct RobotDescription {
  std::string name;
  std::string source_path;                   ///< URDF file the model came from (may be empty).
  std::string limits_path;                   ///< Limits sidecar used (empty if none).
  std::vector<Link> links;
  std::vector<Joint> joints;
  std::vector<Body> bodies;                  ///< bodies[0] is the root; bodies[i + 1] is moved by dof i.
  std::vector<DofLimits> limits;             ///< One per degree of freedom.
  Eigen::Vector3d gravity{0.0, 0.0, -9.81};  ///< In the root frame.
  std::vector<std::string> warnings;         ///< Non-fatal remarks from loading (shown to the user).
  /// Standing on the floor (robot/stance.hpp; WithStance): null for a robot fixed to the world.
  std::shared_ptr<const Stance> stance;
};

/// A finished, immutable robot: constructing it from a description merges the
/// links' inertias into their bodies and computes every cache and flag, so no
/// loader can forget a step. Shared read-only as shared_ptr<const RobotModel>;
/// a variant (other limits, a warning more) is built from description().
class RobotModel {
 public:
  RobotModel() = default;  ///< No links and no degrees of freedom.
  explicit RobotModel(RobotDescription description);

  const RobotDescription& description() const { return d_; }
  const std::string& name() const { return d_.name; }
  const std::string& source_path() const { return d_.source_path; }
  const std::string& limits_path() const { return d_.limits_path; }
  const std::vector<Link>& links() const { return d_.links; }
  const std::vector<Joint>& joints() const { return d_.joints; }
  const std::vector<Body>& bodies() const { return d_.bodies; }
  const std::vector<DofLimits>& limits() const { return d_.limits; }
  const Eigen::Vector3d& gravity() const { return d_.gravity; }
  const std::vector<std::string>& warnings() const { return d_.warnings; }
  /// The stance (robot/stance.hpp), null when the robot does not stand on the floor.
  const Stance* stance() const { return d_.stance.get(); }
  const std::shared_ptr<const Stance>& shared_stance() const { return d_.stance; }
  /// All dofs have finite acceleration limits (a trajectory can be planned).
  bool has_acceleration_limits() const { return has_acceleration_limits_; }
  /// Some moving body has mass: torque limits apply.
  bool has_inertials() const { return has_inertials_; }
  /// Some joint has a finite jerk limit.
  bool has_jerk_limits() const { return has_jerk_limits_; }

  int nq() const { return static_cast<int>(d_.limits.size()); }
  int root_link() const { return 0; }
  /// Name of degree of freedom i (the name of its joint).
  const std::string& DofName(int dof) const { return d_.joints[d_.bodies[dof + 1].joint].name; }
  std::vector<std::string> DofNames() const;
  std::optional<int> FindLink(const std::string& link_name) const;
  std::optional<int> FindJoint(const std::string& joint_name) const;
  /// Degree of freedom for a joint name; nullopt for unknown or fixed joints.
  std::optional<int> FindDof(const std::string& joint_name) const;
  double TotalMass() const;
  /// Vectors of the position limits (for clamping).
  Eigen::VectorXd LowerLimits() const;
  Eigen::VectorXd UpperLimits() const;
  /// A configuration inside the limits: 0 where allowed, else the middle of the range.
  Eigen::VectorXd NeutralConfiguration() const;

 private:
  RobotDescription d_;
  bool has_acceleration_limits_ = false;
  bool has_inertials_ = false;
  bool has_jerk_limits_ = false;
};

/// The model with every velocity, acceleration, jerk and effort limit scaled
/// by `factor` (0 < factor <= 1: a safety margin); position limits unchanged.
RobotModel ScaleLimits(const RobotModel& model, double factor);

/// The model without jerk limits (a planner told to ignore them).
RobotModel WithoutJerkLimits(const RobotModel& model);

/// A configuration drawn uniformly within the position limits (a missing
/// bound is -pi or pi), for seeds and joint-space sampling.
template <typename Rng>
Eigen::VectorXd SampleConfiguration(const RobotModel& model, Rng& rng) {
  Eigen::VectorXd q(model.nq());
  for (int j = 0; j < model.nq(); ++j) {
    const DofLimits& l = model.limits()[j];
    const double lo = std::isfinite(l.lower) ? l.lower : -M_PI, hi = std::isfinite(l.upper) ? l.upper : M_PI;
    q[j] = std::uniform_real_distribution<double>(lo, hi)(rng);
  }
  return q;
}

/// The robot has movable joints (kInvalidInput otherwise).
Status CheckHasJoints(const RobotModel& model);

/// A robot a trajectory can be planned for: it has movable joints and every
/// one of them an acceleration limit (kInvalidInput naming what is missing).
Status CheckPlannable(const RobotModel& model);

}  // namespace sketchmimic
