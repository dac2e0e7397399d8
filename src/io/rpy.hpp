// Roll-pitch-yaw angles as URDF and the obstacle files write them: fixed-axis
// rotations about x, then y, then z, so R = Rz(yaw) Ry(pitch) Rx(roll).
// (urdf_io gets its rotations from urdfdom as quaternions and needs neither.)
#pragma once

#include <Eigen/Core>

namespace sketchmimic {

/// R = Rz(rpy.z()) Ry(rpy.y()) Rx(rpy.x()), angles in radians.
Eigen::Matrix3d RotationFromRpy(const Eigen::Vector3d& rpy);

/// Angles (roll, pitch, yaw) with RotationFromRpy(angles) == rotation, pitch in
/// [-pi/2, pi/2] and roll, yaw in [-pi, pi]; at pitch = +-pi/2 the yaw is 0.
Eigen::Vector3d RpyFromRotation(const Eigen::Matrix3d& rotation);

}  // namespace sketchmimic
