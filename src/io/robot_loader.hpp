// Loading a robot: its URDF (io/urdf_io.hpp) and its limits file
// (io/limits_io.hpp), the sidecar NAME.limits.json next to NAME.urdf unless
// another is named.
#pragma once

#include <memory>
#include <string>

#include "core/status.hpp"
#include "io/limits_io.hpp"
#include "io/urdf_io.hpp"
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

}  // namespace sketchmimic
