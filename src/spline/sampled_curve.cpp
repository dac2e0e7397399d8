#include "spline/sampled_curve.hpp"

#include <algorithm>

namespace sketchmimic {

size_t NodeSegment(const std::vector<double>& nodes, double value) {
  if (value <= nodes.front()) return 0;
  if (value >= nodes.back()) return nodes.size() - 2;
  return static_cast<size_t>(std::upper_bound(nodes.begin(), nodes.end(), value) - nodes.begin()) - 1;
}

Eigen::Vector3d SampledCurves::PositionAt(int k, double s) const {
  s = std::clamp(s, 0.0, 1.0);
  const size_t j = NodeSegment(nodes, s);
  const double w = (s - nodes[j]) / (nodes[j + 1] - nodes[j]);
  return (1.0 - w) * points[k][j] + w * points[k][j + 1];
}

double SampledCurves::Length(int k) const {
  double length = 0.0;
  for (size_t j = 1; j < points[k].size(); ++j) length += (points[k][j] - points[k][j - 1]).norm();
  return length;
}

}  // namespace sketchmimic
