#include "sketch/parameterization.hpp"

#include <algorithm>
#include <cmath>

namespace sketchmimic {

namespace {

// Index j with s[j] <= value < s[j+1] (clamped to a valid segment).
size_t Segment(const std::vector<double>& s, double value) {
  if (value <= s.front()) return 0;
  if (value >= s.back()) return s.size() - 2;
  return static_cast<size_t>(std::upper_bound(s.begin(), s.end(), value) - s.begin()) - 1;
}

}  // namespace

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
  p.weights_ = weights;
  for (const Sketch* sketch : sketches) {
    for (double t : sketch->t) {
      if (t >= start && t <= end) p.t_.push_back(t);
    }
  }
  p.t_.push_back(start);
  p.t_.push_back(end);
  std::sort(p.t_.begin(), p.t_.end());
  p.t_.erase(std::unique(p.t_.begin(), p.t_.end()), p.t_.end());
  p.x_.resize(sketches.size());
  for (size_t k = 0; k < sketches.size(); ++k) {
    p.x_[k].reserve(p.t_.size());
    for (double t : p.t_) p.x_[k].push_back(sketches[k]->PositionAt(t));
  }
  std::vector<double> lengths(p.t_.size(), 0.0);
  for (size_t j = 1; j < p.t_.size(); ++j) {
    double d = 0.0;
    for (size_t k = 0; k < sketches.size(); ++k) d += weights[k] * (p.x_[k][j] - p.x_[k][j - 1]).norm();
    lengths[j] = lengths[j - 1] + d;
  }
  const double total = lengths.back();
  if (!(total > 1e-12)) return InvalidInput("the weighted sketches do not move");
  const double time_rate = 1e-3 * total / (end - start);
  p.s_.resize(p.t_.size());
  for (size_t j = 0; j < p.t_.size(); ++j) p.s_[j] = lengths[j] + time_rate * (p.t_[j] - start);
  const double last = p.s_.back();
  for (double& s : p.s_) s /= last;
  p.s_.back() = 1.0;
  return p;
}

double SketchParameterization::TimeAt(double s) const {
  s = std::clamp(s, 0.0, 1.0);
  const size_t j = Segment(s_, s);
  const double w = (s - s_[j]) / (s_[j + 1] - s_[j]);
  return (1.0 - w) * t_[j] + w * t_[j + 1] - t_.front();
}

double SketchParameterization::AverageTimeDerivative(double s, double h) const {
  const double a = std::clamp(s - 0.5 * h, 0.0, 1.0), b = std::clamp(s + 0.5 * h, 0.0, 1.0);
  if (b - a < 1e-12) return duration();
  return (TimeAt(b) - TimeAt(a)) / (b - a);
}

double SketchParameterization::ParameterAtTime(double time) const {
  const double t = std::clamp(time + t_.front(), t_.front(), t_.back());
  const size_t j = Segment(t_, t);
  const double w = (t - t_[j]) / (t_[j + 1] - t_[j]);
  return (1.0 - w) * s_[j] + w * s_[j + 1];
}

Eigen::Vector3d SketchParameterization::PositionAt(int k, double s) const {
  s = std::clamp(s, 0.0, 1.0);
  const size_t j = Segment(s_, s);
  const double w = (s - s_[j]) / (s_[j + 1] - s_[j]);
  return (1.0 - w) * x_[k][j] + w * x_[k][j + 1];
}

double SketchParameterization::Length(int k) const {
  double length = 0.0;
  for (size_t j = 1; j < x_[k].size(); ++j) length += (x_[k][j] - x_[k][j - 1]).norm();
  return length;
}

}  // namespace sketchmimic
