// PNG output for screenshots (stb_image_write), written atomically.
#pragma once

#include <string>
#include <vector>

#include "core/status.hpp"

namespace sketchmimic {

/// Writes RGBA pixels (top row first) as a PNG file.
Status WritePng(const std::string& path, int width, int height, const std::vector<unsigned char>& rgba);

}  // namespace sketchmimic
