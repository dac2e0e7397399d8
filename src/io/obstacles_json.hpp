// The JSON "obstacles" array, for io/ only: an obstacles file holds one
// (io/obstacles_io.hpp), and a scene file may embed one. The format of an
// entry is documented in io/obstacles_io.hpp.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "collision/shapes.hpp"
#include "core/status.hpp"

namespace sketchmimic {

/// Deepest nesting an obstacles or collision-pairs document needs is 4
/// (object, "obstacles" array, entry, "xyz"); readers refuse more than this.
inline constexpr int kObstaclesJsonMaxDepth = 16;

/// Parses an "obstacles" array. Every message is one line,
/// "SOURCE: obstacle N ('name'): problem"; mesh files are found relative to
/// `base_dir`, loaded, scaled and replaced by their convex hull.
Expected<std::vector<Obstacle>> ObstaclesFromJson(const nlohmann::json& obstacles, const std::string& source,
                                                  const std::string& base_dir);

/// The array ObstaclesFromJson reads back (mesh obstacles as their file,
/// scale and placement; a convex obstacle needs its mesh_file).
nlohmann::json ObstaclesToJson(const std::vector<Obstacle>& obstacles);

}  // namespace sketchmimic
