// A mimicked point and its stroke: the one "point + stroke" type of the core,
// the CLI, the scene files and the editor. Link names are resolved to link
// indices where a target is made (a CLI argument, a scene file, a pick in the
// editor), so everything below works with indices only.
#pragma once

#include <vector>

#include "core/status.hpp"
#include "robot/kinematics.hpp"
#include "sketch/parameterization.hpp"
#include "sketch/sketch.hpp"

namespace sketchmimic {

struct MimicTarget {
  RobotPoint point;      ///< Link index and offset in the link frame.
  Sketch stroke;         ///< The stroke the point follows; empty until drawn (editor).
  double weight = 1.0;   ///< W_k of the geometric error (paper eq. 5).

  /// At least two samples: something to follow.
  bool drawn() const { return stroke.size() >= 2; }
  bool operator==(const MimicTarget& other) const = default;
};

/// Checks that there is a target, every point names a link of the robot (with
/// a finite offset) that some joint moves, and every weight is finite and >= 0.
Status ValidateTargets(const RobotModel& model, const std::vector<MimicTarget>& targets);

/// The common parameterization s of the targets' strokes with their weights
/// (sketch k of the result is targets[k].stroke).
Expected<SketchParameterization> ParameterizeTargets(const std::vector<MimicTarget>& targets);

}  // namespace sketchmimic
