// Loading a RobotModel from a URDF file (through urdfdom) and its limits
// sidecar (NAME.limits.json next to NAME.urdf, or an explicit path).
//
// Limits file format (all keys optional except that every movable joint needs
// an acceleration limit before a trajectory can be planned):
//   {"gravity": [gx, gy, gz],
//    "acceleration": {"joint_name": value, ...},
//    "velocity": {...}, "effort": {...}}      // override the URDF's values
#pragma once

#include <memory>
#include <string>

#include "core/status.hpp"
#include "robot/robot_model.hpp"

namespace sketchmimic {

struct RobotLoadOptions {
  /// Explicit limits file; when empty, NAME.limits.json next to the URDF is
  /// used if it exists.
  std::string limits_path;
  /// When false, no sidecar is looked for (an explicit limits_path still applies).
  bool use_sidecar = true;
};

/// Loads a URDF file and its limits. The error message names the file, and the
/// line, joint or link and value where it can.
Expected<std::shared_ptr<const RobotModel>> LoadRobot(const std::string& urdf_path,
                                                      const RobotLoadOptions& options = {});

/// Parses URDF text. source_name is used in messages; mesh references are
/// resolved relative to base_dir.
Expected<RobotModel> ParseUrdf(const std::string& xml, const std::string& source_name, const std::string& base_dir);

/// Applies a limits JSON document to a model (validated first; the model is
/// unchanged on error). source_name is used in messages.
Status ApplyLimitsJson(RobotModel& model, const std::string& json_text, const std::string& source_name);

/// Reads and applies a limits file.
Status ApplyLimitsFile(RobotModel& model, const std::string& path);

/// The sidecar path for a URDF: robots/foo.urdf -> robots/foo.limits.json.
std::string SidecarLimitsPath(const std::string& urdf_path);

/// Resolves a mesh URI from a URDF: relative paths against base_dir,
/// file:// URIs, and package://pkg/rest by searching base_dir and its parent
/// folders for pkg/rest (or rest inside a folder named pkg). Returns an empty
/// string if no file exists.
std::string ResolveMeshUri(const std::string& uri, const std::string& base_dir);

}  // namespace sketchmimic
