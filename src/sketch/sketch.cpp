#include "sketch/sketch.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>


namespace sketchmimic {

double Sketch::Length() const {
  double length = 0.0;
  for (size_t i = 1; i < x.size(); ++i) length += (x[i] - x[i - 1]).norm();
  return length;
}

Eigen::Vector3d Sketch::PositionAt(double time) const {
  if (t.empty()) return Eigen::Vector3d::Zero();
  if (time <= t.front()) return x.front();
  if (time >= t.back()) return x.back();
  const size_t hi = static_cast<size_t>(std::upper_bound(t.begin(), t.end(), time) - t.begin());
  const size_t lo = hi - 1;
  const double w = (time - t[lo]) / (t[hi] - t[lo]);
  return (1.0 - w) * x[lo] + w * x[hi];
}

Sketch SketchUntil(const Sketch& sketch, double seconds) {
  Sketch out = sketch;
  size_t n = 0;
  while (n < out.t.size() && out.t[n] <= out.t.front() + seconds) ++n;
  out.t.resize(n);
  out.x.resize(n);
  return out;
}

double StrokeTurns(const Sketch& sketch) {
  if (sketch.x.size() < 3) return 0.0;
  Eigen::Vector3d lo = sketch.x.front(), hi = lo;
  for (const Eigen::Vector3d& x : sketch.x) {
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  const double spacing = (hi - lo).norm() / 40.0;
  if (!(spacing > 0.0)) return 0.0;
  std::vector<Eigen::Vector3d> p{sketch.x.front()};
  for (const Eigen::Vector3d& x : sketch.x) {
    if ((x - p.back()).norm() >= spacing) p.push_back(x);
  }
  for (int pass = 0; pass < 2 && p.size() >= 3; ++pass) {
    std::vector<Eigen::Vector3d> smooth = p;
    for (size_t i = 1; i + 1 < p.size(); ++i) smooth[i] = 0.25 * p[i - 1] + 0.5 * p[i] + 0.25 * p[i + 1];
    p.swap(smooth);
  }
  double turning = 0.0;
  for (size_t i = 1; i + 1 < p.size(); ++i) {
    const Eigen::Vector3d a = p[i] - p[i - 1], b = p[i + 1] - p[i];
    const double na = a.norm(), nb = b.norm();
    if (na < 1e-12 || nb < 1e-12) continue;
    turning += std::acos(std::clamp(a.dot(b) / (na * nb), -1.0, 1.0));
  }
  return turning / (2.0 * M_PI);
}

Status ValidateSketch(const Sketch& sketch, const std::vector<int>* lines) {
  const std::string src = sketch.source.empty() ? std::string("sketch") : sketch.source;
  const auto where = [&](size_t i) {
    if (lines && i < lines->size()) return src + ":" + std::to_string((*lines)[i]) + ":";
    return src + ": sample " + std::to_string(i + 1) + ":";
  };
  if (sketch.t.size() != sketch.x.size()) return InvalidInput(src + ": times and positions differ in number");
  if (sketch.t.size() < 2) {
    return InvalidInput(src + ": a sketch needs at least 2 samples, got " + std::to_string(sketch.t.size()));
  }
  for (size_t i = 0; i < sketch.t.size(); ++i) {
    if (!std::isfinite(sketch.t[i])) return InvalidInput(where(i) + " time is not finite");
    if (!sketch.x[i].allFinite()) return InvalidInput(where(i) + " position is not finite");
    // Far beyond any robot's reach: almost always a unit mistake (mm for m).
    constexpr double kMaxCoordinate = 1e4, kMaxTime = 1e7;
    if (sketch.x[i].cwiseAbs().maxCoeff() > kMaxCoordinate) {
      char buffer[160];
      std::snprintf(buffer, sizeof(buffer), " position (%.6g, %.6g, %.6g) is more than 10 km from the robot's origin; "
                    "sketches are in metres", sketch.x[i].x(), sketch.x[i].y(), sketch.x[i].z());
      return InvalidInput(where(i) + buffer);
    }
    if (std::abs(sketch.t[i]) > kMaxTime) {
      char buffer[120];
      std::snprintf(buffer, sizeof(buffer), " time %.6g s is out of range (|t| <= 1e7 s); sketches are in seconds",
                    sketch.t[i]);
      return InvalidInput(where(i) + buffer);
    }
    if (i > 0 && !(sketch.t[i] > sketch.t[i - 1])) {
      char buffer[160];
      std::snprintf(buffer, sizeof(buffer), " time must increase, but t = %.9g follows t = %.9g", sketch.t[i],
                    sketch.t[i - 1]);
      return InvalidInput(where(i) + buffer);
    }
  }
  if (!(sketch.Length() > 1e-12)) return InvalidInput(src + ": the stroke has zero length (all samples at one point)");
  return Status::Ok();
}

}  // namespace sketchmimic
