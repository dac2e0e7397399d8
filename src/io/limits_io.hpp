// Limits files (NAME.limits.json next to NAME.urdf, or an explicit path):
// what a URDF does not say about a robot's limits.
//
//   {"gravity": [gx, gy, gz],
//    "acceleration": {"joint_name": value, ...},
//    "jerk": {"joint_name": value, ...},      // optional per joint (rad/s^3 or m/s^3)
//    "velocity": {...}, "effort": {...}}      // override the URDF's values
//
// All keys are optional except that every movable joint needs an
// acceleration limit; "_..." keys, "comment", "source" and "notes" are free text.
#pragma once

#include <string>

#include "core/status.hpp"
#include "robot/robot_model.hpp"

namespace sketchmimic {

/// The model with a limits document applied (validated first; the message
/// names the source and the key, joint or value).
Expected<RobotModel> ApplyLimitsJson(const RobotModel& model, const std::string& json_text,
                                     const std::string& source_name);

/// Reads and applies a limits file.
Expected<RobotModel> ApplyLimitsFile(const RobotModel& model, const std::string& path);

/// The sidecar path for a URDF: robots/foo.urdf -> robots/foo.limits.json.
std::string SidecarLimitsPath(const std::string& urdf_path);

}  // namespace sketchmimic
