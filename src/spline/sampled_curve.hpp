// Weighted polylines in R^3 over one shared parameter s in [0, 1]: curve k
// passes through points[k][j] at s = nodes[j] and is linear in between. What
// knot placement (spline/knots.hpp) needs of a sketch, without knowing what a
// sketch is.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace sketchmimic {

struct SampledCurves {
  std::vector<double> nodes;                        ///< s_j, strictly increasing from 0 to 1 (at least 2).
  std::vector<std::vector<Eigen::Vector3d>> points;  ///< [curve][node].
  std::vector<double> weights;                      ///< One per curve, >= 0.

  int num_curves() const { return static_cast<int>(points.size()); }
  /// Position of curve k at s (clamped to [0, 1]), linear between nodes.
  Eigen::Vector3d PositionAt(int k, double s) const;
  /// Length of the polyline of curve k.
  double Length(int k) const;
};

/// Index j with nodes[j] <= value < nodes[j + 1], clamped to a valid segment.
size_t NodeSegment(const std::vector<double>& nodes, double value);

}  // namespace sketchmimic
