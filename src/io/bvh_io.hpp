// BVH motion capture files (HIERARCHY and MOTION sections).
#pragma once

#include <string>

#include "core/status.hpp"
#include "sketch/mocap.hpp"

namespace sketchmimic {

/// Parses BVH text; errors name source:line.
Expected<BvhMotion> ParseBvh(const std::string& text, const std::string& source);
Expected<BvhMotion> ReadBvh(const std::string& path);

}  // namespace sketchmimic
