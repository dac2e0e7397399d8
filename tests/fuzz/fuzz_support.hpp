// Shared pieces of the fuzz targets: the robot the readers check against.
#pragma once

#include <memory>
#include <string>

#include "robot/robot_model.hpp"

namespace sketchmimic::fuzz {

/// planar4 from the source tree, loaded once.
const RobotModel& Planar4();

inline std::string AsText(const uint8_t* data, size_t size) { return std::string(reinterpret_cast<const char*>(data), size); }

}  // namespace sketchmimic::fuzz
