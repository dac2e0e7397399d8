#include "sketch/mocap.hpp"

#include <cmath>

#include "core/guard.hpp"

namespace sketchmimic {

namespace {

Eigen::Matrix3d AxisRotation(int axis, double degrees) {
  return Eigen::AngleAxisd(degrees * M_PI / 180.0, Eigen::Vector3d::Unit(axis)).toRotationMatrix();
}

}  // namespace

int BvhMotion::FindJoint(const std::string& name) const {
  for (int i = 0; i < static_cast<int>(joints.size()); ++i) {
    if (joints[i].name == name) return i;
  }
  return -1;
}

std::vector<Eigen::Vector3d> BvhMotion::Positions(int frame) const {
  std::vector<Eigen::Vector3d> position(joints.size());
  std::vector<Eigen::Matrix3d> rotation(joints.size());
  for (size_t i = 0; i < joints.size(); ++i) {
    const BvhJoint& j = joints[i];
    Eigen::Vector3d translation = j.offset;
    Eigen::Matrix3d local = Eigen::Matrix3d::Identity();
    for (size_t c = 0; c < j.channels.size(); ++c) {
      const double v = frames(frame, j.first_channel + static_cast<int>(c));
      const int kind = j.channels[c];
      if (kind < 3) {
        translation[kind] += v;
      } else {
        local = local * AxisRotation(kind - 3, v);  // rotations compose in the listed order
      }
    }
    if (j.parent < 0) {
      position[i] = translation;
      rotation[i] = local;
    } else {
      position[i] = position[j.parent] + rotation[j.parent] * translation;
      rotation[i] = rotation[j.parent] * local;
    }
  }
  return position;
}

Expected<Sketch> BvhJointSketch(const BvhMotion& motion, const std::string& joint, const BvhPlacement& placement,
                                int first_frame, int last_frame) {
  return GuardApi("mapping motion capture", [&]() -> Expected<Sketch> {
    const int index = motion.FindJoint(joint);
    if (index < 0) return NotFound("BVH has no joint '" + joint + "'");
    if (last_frame < 0) last_frame = motion.num_frames() - 1;
    if (first_frame < 0 || first_frame > last_frame || last_frame >= motion.num_frames()) {
      return InvalidInput("frames " + std::to_string(first_frame) + ".." + std::to_string(last_frame) + " are outside 0.." +
                          std::to_string(motion.num_frames() - 1));
    }
    Sketch s;
    s.source = "BVH joint " + joint;
    for (int f = first_frame; f <= last_frame; ++f) {
      s.t.push_back((f - first_frame) * motion.frame_time);
      s.x.push_back(placement.translation + placement.scale * (placement.rotation * motion.Positions(f)[index]));
    }
    SM_RETURN_IF_ERROR(ValidateSketch(s));
    return s;
  });
}

}  // namespace sketchmimic
