// NAME.collision.json next to NAME.urdf: the robot's link pairs that are never
// checked for collision, and why.
//
//   {"robot": "planar4", "samples": 20000, "seed": 1,
//    "disabled": [{"a": "link1", "b": "link2", "reason": "adjacent"}, ...]}
//
// "reason" is "adjacent", "always", "never" or "user" (the default). A pair is
// unordered: (a, b) and (b, a) are the same pair, and a pair listed again is
// merged into the first (whose reason stays). "robot", "samples" (random
// configurations the list was made from) and "seed" are optional. Unknown keys
// are errors, except the free-text keys "_...", "comment", "source" and "notes".
#pragma once

#include <string>

#include "collision/collision_world.hpp"
#include "collision/shapes.hpp"
#include "core/status.hpp"
#include "robot/robot_model.hpp"

namespace sketchmimic {

/// Parses a collision-pairs document; every error is one line naming
/// `source` (kInvalidInput). Link names are checked by CheckCollisionPairs.
Expected<CollisionPairs> ParseCollisionPairs(const std::string& text, const std::string& source);

/// Reads a collision-pairs file (at most 16 MiB).
Expected<CollisionPairs> ReadCollisionPairsFile(const std::string& path);

/// The document ParseCollisionPairs reads back, one pair per line.
std::string CollisionPairsToJsonText(const CollisionPairs& pairs);

/// Writes CollisionPairsToJsonText atomically.
Status WriteCollisionPairsFile(const CollisionPairs& pairs, const std::string& path);

/// The sidecar path for a URDF: robots/foo.urdf -> robots/foo.collision.json.
std::string CollisionPairsPathFor(const std::string& urdf_path);

/// CheckCollisionPairs (the pairs against a robot) is in collision/collision_world.hpp.

}  // namespace sketchmimic
