// A sketch: a timed stroke x(t) in R^3 for one point on the robot, in the
// robot's base frame (seconds, metres).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/status.hpp"

namespace sketchmimic {

struct Sketch {
  std::vector<double> t;              ///< Sample times, strictly increasing.
  std::vector<Eigen::Vector3d> x;     ///< Positions, one per time.
  std::string source;                 ///< File name or description, for messages.

  size_t size() const { return t.size(); }
  double duration() const { return t.empty() ? 0.0 : t.back() - t.front(); }
  /// Length of the polyline through the samples.
  double Length() const;
  /// Linear interpolation in time (clamped to the sketch's time span).
  Eigen::Vector3d PositionAt(double time) const;
  bool operator==(const Sketch& other) const = default;
};

/// Full turns of the stroke's direction (total turning angle / 2 pi) along
/// its polyline resampled every 1/40 of its extent and smoothed twice with
/// [1 2 1]/4, so that mouse jitter and dense sampling do not count: a circle
/// drawn 6 times round gives about 6, a cursive word 7-11, a straight line 0.
double StrokeTurns(const Sketch& sketch);

/// The samples of the first `seconds` after the first one: the stroke as it
/// had been drawn by then (solve while drawing, its tests and benchmark).
Sketch SketchUntil(const Sketch& sketch, double seconds);

/// Checks the rules every sketch must meet: at least 2 samples, finite and
/// strictly increasing times, finite positions, non-zero total length.
/// The message names the source and the offending sample, or its file line
/// when `lines` (one per sample) is given.
Status ValidateSketch(const Sketch& sketch, const std::vector<int>* lines = nullptr);

}  // namespace sketchmimic
