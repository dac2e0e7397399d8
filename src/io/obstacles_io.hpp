// Obstacle files: the fixed obstacles of a scene, in the world (root) frame.
//
//   {"obstacles": [
//     {"name": "floor", "type": "plane", "normal": [0, 0, 1], "offset": 0.0},
//     {"name": "table", "type": "box", "size": [1.0, 0.6, 0.05], "xyz": [0.6, 0, 0.4], "rpy": [0, 0, 0]},
//     {"type": "sphere", "radius": 0.1, "xyz": [0, 0, 1]},
//     {"type": "cylinder", "radius": 0.1, "length": 0.5, "xyz": [...], "rpy": [...]},
//     {"type": "capsule", "radius": 0.05, "length": 0.3, "xyz": [...], "rpy": [...]},
//     {"type": "mesh", "file": "part.stl", "scale": [1, 1, 1], "xyz": [...], "rpy": [...]}]}
//
// A plane's free side is where normal . p >= offset (the normal is normalized;
// "offset" defaults to 0). Other shapes are centred on their frame (cylinder
// and capsule along its z axis, as in URDF; a capsule's "length" is that of its
// segment), placed by "xyz" (m) and "rpy" (rad, URDF's fixed-axis roll, pitch,
// yaw: R = Rz(yaw) Ry(pitch) Rx(roll)), both 0 when absent. Lengths and
// coordinates are limited to 10 km. A mesh file is found relative to the obstacles file's folder and
// becomes the convex hull of its scaled vertices. "name" defaults to
// "obstacle N" (1-based) and must be unique. Unknown keys are errors, except
// the free-text keys "_...", "comment", "source" and "notes".
#pragma once

#include <string>

#include "collision/shapes.hpp"
#include "core/status.hpp"

namespace sketchmimic {

/// Parses an obstacles document. Every error is one line naming
/// `path_for_messages` and the obstacle, e.g. "obs.json: obstacle 2 ('table'):
/// size must be three positive numbers, got [1,0,0.05]" (kInvalidInput; a mesh
/// that cannot be loaded keeps the mesh loader's code). Mesh files are
/// resolved against `base_dir`.
Expected<ObstacleSet> ParseObstacles(const std::string& text, const std::string& path_for_messages,
                                     const std::string& base_dir);

/// Reads an obstacles file (at most 16 MiB); mesh files are relative to its folder.
Expected<ObstacleSet> ReadObstaclesFile(const std::string& path);

/// The document ParseObstacles reads back. Mesh obstacles are written as
/// their file (as it was given, so relative to the file they came from),
/// scale and placement.
std::string ObstaclesToJsonText(const ObstacleSet& obstacles);

/// Writes ObstaclesToJsonText atomically.
Status WriteObstaclesFile(const ObstacleSet& obstacles, const std::string& path);

}  // namespace sketchmimic
