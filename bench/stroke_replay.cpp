#include "stroke_replay.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sim/reference.hpp"
#include "sim/simulate.hpp"
#include "timing/sampling.hpp"

namespace sketchmimic {

namespace {

std::string Fmt(const char* format, double v) {
  if (std::isnan(v)) return "-";
  char b[64];
  std::snprintf(b, sizeof b, format, v);
  return b;
}

double Median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double Worst(const std::vector<double>& v) { return v.empty() ? NAN : *std::max_element(v.begin(), v.end()); }

}  // namespace

ReplayFigures ReplayInMujoco(const RobotModel& model, const CollisionWorld* world,
                             const std::vector<MimicTarget>& targets, const Trajectory& trajectory) {
  ReplayFigures f;
  auto planned = SampleTrajectory(model, trajectory, 1000.0);
  if (!planned.ok()) return f;
  std::vector<SimulatedPoint> points;
  for (size_t k = 0; k < targets.size(); ++k) points.push_back({"point " + std::to_string(k + 1), targets[k].point});
  const CollisionWorld none;
  const CollisionWorld& w = world ? *world : none;
  auto sim = SimulateTrajectory(model, w, *planned, points, SimulateOptions{});
  if (!sim.ok()) return f;
  f.simulated = true;
  f.tracked = sim->tracked;
  for (const JointTracking& j : sim->joints) {
    f.max_error = std::max(f.max_error, j.max_error);
    f.saturated = std::max(f.saturated, j.saturated_share);
  }
  for (const PointDrift& p : sim->points) f.drift = std::max(f.drift, p.max_drift);
  f.contacts = static_cast<int>(sim->contacts.size());
  auto fast = SimulateTrajectory(model, w, SpeedUp(*planned, 2.0), points, SimulateOptions{});
  f.fast_rejected = fast.ok() && !fast->tracked;
  return f;
}

std::string ReplayLine(const ReplayFigures& f) {
  char b[256];
  std::snprintf(b, sizeof b, "MuJoCo: %s, max error %.2g rad, saturated %.1f%%, drift %.2f mm, %d contacts; 2x speed %s",
                f.tracked ? "tracked" : "NOT TRACKED", f.max_error, 100.0 * f.saturated, 1000.0 * f.drift,
                f.contacts, f.fast_rejected ? "rejected" : "NOT REJECTED");
  return b;
}

std::string ReplaySummary(const std::string& robot, const std::vector<ReplayFigures>& strokes) {
  std::vector<double> errors, drifts, saturated;
  int replayed = 0, tracked = 0, contacts = 0, rejected = 0;
  for (const ReplayFigures& r : strokes) {
    if (!r.simulated) continue;
    ++replayed;
    tracked += r.tracked;
    contacts += r.contacts > 0;
    rejected += r.fast_rejected;
    errors.push_back(r.max_error);
    drifts.push_back(1000.0 * r.drift);
    saturated.push_back(100.0 * r.saturated);
  }
  return "| " + robot + " | " + std::to_string(replayed) + "/" + std::to_string(strokes.size()) + " | " +
         std::to_string(tracked) + "/" + std::to_string(replayed) + " | " + Fmt("%.2g", Median(errors)) + " / " +
         Fmt("%.2g", Worst(errors)) + " | " + Fmt("%.1f%%", Worst(saturated)) + " | " + Fmt("%.2f", Median(drifts)) +
         " / " + Fmt("%.2f", Worst(drifts)) + " | " + std::to_string(contacts) + " | " + std::to_string(rejected) +
         "/" + std::to_string(replayed) + " |\n";
}

}  // namespace sketchmimic
