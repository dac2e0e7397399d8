// Sketch files: CSV with header t,x,y,z (seconds, metres, the robot's base frame).
#pragma once

#include <string>

#include "core/status.hpp"
#include "sketch/sketch.hpp"

namespace sketchmimic {

/// Parses CSV text with header `t,x,y,z` (columns in any order; extra columns
/// ignored; `#` lines and blank lines skipped). Errors name source:line.
Expected<Sketch> ParseSketchCsv(const std::string& text, const std::string& source);

/// Reads and validates a sketch CSV file.
Expected<Sketch> ReadSketchCsv(const std::string& path);

/// CSV text of a sketch (header t,x,y,z), full precision.
std::string FormatSketchCsv(const Sketch& sketch);

}  // namespace sketchmimic
