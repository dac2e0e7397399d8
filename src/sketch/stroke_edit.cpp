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

Sketch SmoothStrokeTiming(const Sketch& sketch, double strength) {
  const double duration = sketch.duration(), length = sketch.Length();
  if (!(strength > 0.0) || sketch.size() < 3 || !(duration > 0.0) || !(length > 0.0)) return sketch;
  const std::vector<double> arc = ArcLengths(sketch);
  // Arc length against time on a uniform grid, and the speed between nodes.
  const int n = std::clamp(static_cast<int>(std::ceil(duration * 240.0)), 16, 240 * 600);
  const double dt = duration / n;
  std::vector<double> v(static_cast<size_t>(n));
  double before = 0.0;
  size_t k = 0;
  for (int i = 1; i <= n; ++i) {
    const double t = sketch.t.front() + i * dt;
    while (k + 1 < sketch.size() && sketch.t[k + 1] < t) ++k;
    const size_t k1 = std::min(k + 1, sketch.size() - 1);
    const double span = sketch.t[k1] - sketch.t[k];
    const double w = span > 0.0 ? std::clamp((t - sketch.t[k]) / span, 0.0, 1.0) : 1.0;
    const double at = arc[k] + w * (arc[k1] - arc[k]);
    v[static_cast<size_t>(i - 1)] = (at - before) / dt;
    before = at;
  }
  // The Gaussian filter (the ends padded with their own speed), then the
  // length restored and a floor so that the new arc length strictly rises.
  const double sigma = std::max(dt, 0.5 * std::min(strength, 1.0) * duration) / dt;
  const int half = static_cast<int>(std::ceil(3.0 * sigma));
  std::vector<double> kernel(static_cast<size_t>(2 * half + 1));
  for (int j = -half; j <= half; ++j) kernel[static_cast<size_t>(j + half)] = std::exp(-0.5 * (j / sigma) * (j / sigma));
  std::vector<double> smooth(v.size(), 0.0);
  for (int i = 0; i < n; ++i) {
    double sum = 0.0, weight = 0.0;
    for (int j = -half; j <= half; ++j) {
      const double kw = kernel[static_cast<size_t>(j + half)];
      sum += kw * v[static_cast<size_t>(std::clamp(i + j, 0, n - 1))];
      weight += kw;
    }
    smooth[static_cast<size_t>(i)] = sum / weight;
  }
  double total = 0.0;
  for (double& s : smooth) {
    s = std::max(s, 1e-3 * length / duration);
    total += s * dt;
  }
  // The new time of each point: where the new arc length reaches it.
  std::vector<double> new_arc(static_cast<size_t>(n) + 1, 0.0);
  for (int i = 0; i < n; ++i) new_arc[static_cast<size_t>(i) + 1] = new_arc[static_cast<size_t>(i)] + smooth[static_cast<size_t>(i)] * dt * length / total;
  Sketch out;
  out.source = sketch.source;
  size_t node = 0;
  for (size_t p = 0; p < sketch.size(); ++p) {
    const bool last = p + 1 == sketch.size();
    if (p > 0 && !last && !(arc[p] > arc[p - 1])) continue;  // a pause's repeated point
    double t = sketch.t.front();
    if (last) {
      t = sketch.t.back();
    } else if (p > 0) {
      while (node + 1 < new_arc.size() && new_arc[node + 1] < arc[p]) ++node;
      const size_t n1 = std::min(node + 1, new_arc.size() - 1);
      const double rise = new_arc[n1] - new_arc[node];
      const double w = rise > 0.0 ? std::clamp((arc[p] - new_arc[node]) / rise, 0.0, 1.0) : 0.0;
      t = sketch.t.front() + (static_cast<double>(node) + w) * dt;
    }
    if (!out.t.empty() && !(t > out.t.back())) {
      if (!last) continue;
      out.t.pop_back();  // the end keeps its time and its point
      out.x.pop_back();
    }
    out.t.push_back(t);
    out.x.push_back(sketch.x[p]);
  }
  return out;
}

}  // namespace sketchmimic
