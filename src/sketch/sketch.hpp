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

/// Checks the rules every sketch must meet: at least 2 samples, finite and
/// strictly increasing times, finite positions, non-zero total length.
/// The message names the source and the offending sample, or its file line
/// when `lines` (one per sample) is given.
Status ValidateSketch(const Sketch& sketch, const std::vector<int>* lines = nullptr);

}  // namespace sketchmimic
