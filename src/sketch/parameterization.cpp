#include "sketch/parameterization.hpp"

#include <algorithm>
#include <cmath>

namespace sketchmimic {

Expected<SketchParameterization> SketchParameterization::Create(const std::vector<const Sketch*>& sketches,
                                                                const std::vector<double>& weights) {
  if (sketches.empty()) return InvalidInput("no sketch given");
  if (weights.size() != sketches.size()) return InvalidInput("one weight per sketch is needed");
  double start = -1e300, end = 1e300;
  for (size_t k = 0; k < sketches.size(); ++k) {
    SM_RETURN_IF_ERROR(ValidateSketch(*sketches[k]));
    if (!std::isfinite(weights[k]) || weights[k] < 0.0) {
      return InvalidInput("weight " + std::to_string(weights[k]) + " of sketch '" + sketches[k]->source +
                          "' must be >= 0");
    }
    start = std::max(start, sketches[k]->t.front());
    end = std::min(end, sketches[k]->t.back());
  }
  if (!(end > start)) return InvalidInput("the sketches do not overlap in time");
  double total_weight = 0.0;
  for (double w : weights) total_weight += w;
  if (!(total_weight > 0.0)) return InvalidInput("at least one sketch needs a weight > 0");

  SketchParameterization p;
  SampledCurves& c = p.curves_;
  c.weights = weights;
  for (const Sketch* sketch : sketches) {
    for (double t : sketch->t) {
      if (t >= start && t <= end) p.t_.push_back(t);
    }
  }
  p.t_.push_back(start);
  p.t_.push_back(end);
  std::sort(p.t_.begin(), p.t_.end());
  p.t_.erase(std::unique(p.t_.begin(), p.t_.end()), p.t_.end());
  c.points.resize(sketches.size());
  for (size_t k = 0; k < sketches.size(); ++k) {
    c.points[k].reserve(p.t_.size());
    for (double t : p.t_) c.points[k].push_back(sketches[k]->PositionAt(t));
  }
  std::vector<double> lengths(p.t_.size(), 0.0);
  for (size_t j = 1; j < p.t_.size(); ++j) {
    double d = 0.0;
    for (size_t k = 0; k < sketches.size(); ++k) d += weights[k] * (c.points[k][j] - c.points[k][j - 1]).norm();
    lengths[j] = lengths[j - 1] + d;
  }
  const double total = lengths.back();
  if (!(total > 1e-12)) return InvalidInput("the weighted sketches do not move");
  const double time_rate = 1e-3 * total / (end - start);
  c.nodes.resize(p.t_.size());
  for (size_t j = 0; j < p.t_.size(); ++j) c.nodes[j] = lengths[j] + time_rate * (p.t_[j] - start);
  const double last = c.nodes.back();
  for (double& s : c.nodes) s /= last;
  c.nodes.back() = 1.0;
  return p;
}

double SketchParameterization::TimeAt(double s) const {
  const std::vector<double>& nodes = curves_.nodes;
  s = std::clamp(s, 0.0, 1.0);
  const size_t j = NodeSegment(nodes, s);
  const double w = (s - nodes[j]) / (nodes[j + 1] - nodes[j]);
  return (1.0 - w) * t_[j] + w * t_[j + 1] - t_.front();
}

double SketchParameterization::AverageTimeDerivative(double s, double h) const {
  const double a = std::clamp(s - 0.5 * h, 0.0, 1.0), b = std::clamp(s + 0.5 * h, 0.0, 1.0);
  if (b - a < 1e-12) return duration();
  return (TimeAt(b) - TimeAt(a)) / (b - a);
}

double SketchParameterization::ParameterAtTime(double time) const {
  const double t = std::clamp(time + t_.front(), t_.front(), t_.back());
  const size_t j = NodeSegment(t_, t);
  const double w = (t - t_[j]) / (t_[j + 1] - t_[j]);
  return (1.0 - w) * curves_.nodes[j] + w * curves_.nodes[j + 1];
}

Eigen::Vector3d SketchParameterization::PositionAt(int k, double s) const { return curves_.PositionAt(k, s); }

double SketchParameterization::Length(int k) const { return curves_.Length(k); }

}  // namespace sketchmimic
