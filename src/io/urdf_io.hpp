// URDF files (through urdfdom, with a first tinyxml2 pass for line numbers and
// the checks urdfdom skips).
#pragma once

#include <string>

#include "core/status.hpp"
#include "robot/robot_model.hpp"

namespace sketchmimic {

/// Parses URDF text into a finished model (no limits file applied).
/// source_name is used in messages; mesh references resolve against base_dir.
/// Errors name the file, and the line, joint or link and value where they can.
Expected<RobotModel> ParseUrdf(const std::string& xml, const std::string& source_name, const std::string& base_dir);

/// Resolves a mesh URI from a URDF: relative paths against base_dir,
/// file:// URIs, and package://pkg/rest by searching base_dir and its parent
/// folders for pkg/rest (or rest inside a folder named pkg). Returns an empty
/// string if no file exists.
std::string ResolveMeshUri(const std::string& uri, const std::string& base_dir);

}  // namespace sketchmimic
