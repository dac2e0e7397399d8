#include "sketch/stroke_edit.hpp"

#include <algorithm>
#include <cmath>

namespace sketchmimic {

std::vector<double> ArcLengths(const Sketch& sketch) {
  std::vector<double> arc(sketch.size(), 0.0);
  for (size_t k = 1; k < sketch.size(); ++k) arc[k] = arc[k - 1] + (sketch.x[k] - sketch.x[k - 1]).norm();
  return arc;
}

Sketch MoveStrokeSamples(const Sketch& sketch, int index, const Eigen::Vector3d& delta, double falloff) {
  Sketch out = sketch;
  if (index < 0 || index >= static_cast<int>(sketch.size())) return out;
  const std::vector<double> arc = ArcLengths(sketch);
  for (size_t k = 0; k < sketch.size(); ++k) {
    const double d = std::abs(arc[k] - arc[index]);
    const double w = static_cast<int>(k) == index ? 1.0 : falloff > 0.0 ? std::exp(-(d / falloff) * (d / falloff)) : 0.0;
    if (w > 1e-6) out.x[k] += w * delta;
  }
  return out;
}

std::vector<double> TimingHandles(const Sketch& sketch, int count) {
  std::vector<double> handles;
  if (sketch.size() < 2 || count < 1) return handles;
  const std::vector<double> arc = ArcLengths(sketch);
  const double total = arc.back();
  for (int k = 0; k <= count; ++k) {
    if (k == 0 || total <= 0.0) {
      handles.push_back(k == 0 ? sketch.t.front() : sketch.t.back());
      continue;
    }
    if (k == count) {
      handles.push_back(sketch.t.back());
      continue;
    }
    const double target = total * k / count;
    const size_t i = static_cast<size_t>(std::lower_bound(arc.begin(), arc.end(), target) - arc.begin());
    const double a = arc[i - 1], b = arc[i], w = b > a ? (target - a) / (b - a) : 0.0;
    handles.push_back(sketch.t[i - 1] + w * (sketch.t[i] - sketch.t[i - 1]));
  }
  // Pauses (no arc length gained) could give equal handle times: keep them apart.
  for (size_t k = 1; k < handles.size(); ++k) handles[k] = std::max(handles[k], handles[k - 1] + 1e-6);
  return handles;
}

Sketch RetimeStroke(const Sketch& sketch, const std::vector<double>& from, const std::vector<double>& to) {
  Sketch out = sketch;
  if (from.size() != to.size() || from.size() < 2 || sketch.size() < 2) return out;
  if (from == to) return out;
  // A sample at each interior handle (unless one is there already), so that
  // the handle's point is passed exactly at its new time.
  for (size_t k = 1; k + 1 < from.size(); ++k) {
    const auto it = std::lower_bound(out.t.begin(), out.t.end(), from[k]);
    if (it == out.t.begin() || it == out.t.end() || std::abs(*it - from[k]) < 1e-6 || std::abs(*(it - 1) - from[k]) < 1e-6) {
      continue;
    }
    const size_t i = static_cast<size_t>(it - out.t.begin());
    const Eigen::Vector3d p = out.PositionAt(from[k]);
    out.t.insert(out.t.begin() + i, from[k]);
    out.x.insert(out.x.begin() + i, p);
  }
  for (double& t : out.t) {
    size_t k = static_cast<size_t>(std::upper_bound(from.begin(), from.end(), t) - from.begin());
    k = std::clamp<size_t>(k, 1, from.size() - 1);
    const double w = (t - from[k - 1]) / std::max(1e-12, from[k] - from[k - 1]);
    t = to[k - 1] + w * (to[k] - to[k - 1]);
  }
  // Strictly increasing, as every sketch must be.
  for (size_t k = 1; k < out.t.size(); ++k) out.t[k] = std::max(out.t[k], out.t[k - 1] + 1e-9);
  return out;
}

}  // namespace sketchmimic
