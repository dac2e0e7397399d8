// Motion capture as sketches: a skeleton's joints and frames (as a BVH file
// holds them; io/bvh_io.hpp reads them), forward kinematics of the skeleton,
// and one joint's motion as a sketch in the robot's frame.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "core/status.hpp"
#include "sketch/sketch.hpp"

namespace sketchmimic {

struct BvhJoint {
  std::string name;
  int parent = -1;
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  /// Channel kinds in file order: 0..2 = X/Y/Z position, 3..5 = X/Y/Z rotation.
  std::vector<int> channels;
  int first_channel = 0;   ///< Index of its first channel in a frame's values.
  bool end_site = false;   ///< "End Site" (no channels; named PARENT_end).
};

struct BvhMotion {
  std::vector<BvhJoint> joints;
  double frame_time = 0.0;
  Eigen::MatrixXd frames;  ///< frames x channels (angles in degrees, as in the file).

  int num_frames() const { return static_cast<int>(frames.rows()); }
  int FindJoint(const std::string& name) const;
  /// World positions of every joint at a frame (file units, file axes).
  std::vector<Eigen::Vector3d> Positions(int frame) const;
};

/// How motion capture is placed in the robot's frame:
///   robot = translation + scale * rotation * file_position.
struct BvhPlacement {
  double scale = 0.0564;  ///< CMU units to metres (the CMU data's ~0.0564 m per unit).
  Eigen::Matrix3d rotation = (Eigen::Matrix3d() << 1, 0, 0, 0, 0, -1, 0, 1, 0).finished();  ///< Y-up to Z-up.
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
};

/// One joint's trajectory as a sketch from first_frame to last_frame
/// (inclusive; -1 for the last frame), timed at the file's frame rate from 0.
Expected<Sketch> BvhJointSketch(const BvhMotion& motion, const std::string& joint, const BvhPlacement& placement,
                                int first_frame = 0, int last_frame = -1);

}  // namespace sketchmimic
