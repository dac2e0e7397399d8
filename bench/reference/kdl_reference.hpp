// An independent reference for kinematics and dynamics: a KDL tree built
// straight from urdfdom (the way ROS's kdl_parser does it), sharing no code
// with sketchmimic's own URDF conversion.
#pragma once

#include <kdl/tree.hpp>
#include <map>
#include <string>

namespace sketchmimic::testing {

struct KdlReference {
  KDL::Tree tree;
  std::string root;
  /// KDL's q index of each movable joint, by joint name.
  std::map<std::string, int> q_index_of_joint;
};

/// Builds the KDL tree of a URDF file; aborts the test binary on failure.
/// `armature`: by joint name, the rotor inertia KDL adds (its joints' inertia).
KdlReference BuildKdlReference(const std::string& urdf_path, const std::map<std::string, double>& armature = {});

}  // namespace sketchmimic::testing
