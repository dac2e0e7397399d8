#include "solve/collision_check.hpp"

#include <cmath>
#include <cstdio>

#include "robot/kinematics.hpp"

namespace sketchmimic {

ClearanceReport CheckTrajectoryClearance(const RobotModel& model, const CollisionWorld& world,
                                         const Trajectory& trajectory, std::vector<double>* violation_s,
                                         double rate_hz) {
  const double duration = trajectory.duration();
  const int n = std::max(2, static_cast<int>(std::floor(duration * rate_hz)) + 2);
  std::vector<Eigen::VectorXd> q;
  std::vector<double> times, s;
  q.reserve(n);
  for (int k = 0; k < n; ++k) {
    const double t = std::min(duration, k / rate_hz);
    const TrajectoryPoint point = trajectory.At(t);
    q.push_back(point.q);
    times.push_back(t);
    s.push_back(point.state.s);
    if (t >= duration) break;
  }
  ClearanceReport report = CheckClearance(model, world, q, times);
  if (violation_s) {
    violation_s->clear();
    const size_t count = report.violations.size();
    const size_t stride = std::max<size_t>(1, (count + 199) / 200);
    for (size_t i = 0; i < count; i += stride) violation_s->push_back(s[report.violations[i]]);
  }
  return report;
}

std::string DescribeClearance(const ClearanceReport& r, const std::string& where) {
  char text[320];
  std::snprintf(text, sizeof(text), "%s %s: closest %s %s%.1f mm at t = %.3f s (margin %.0f mm)",
                r.clear() ? "collision-free" : "COLLIDING", where.c_str(), r.min_pair.c_str(),
                r.min_distance < 0 ? "overlap " : "", std::abs(r.min_distance) * 1e3, r.min_time, r.margin * 1e3);
  std::string out = text;
  if (!r.clear()) {
    out += "; " + std::to_string(r.violations.size()) + " of " + std::to_string(r.samples) +
           " samples closer than the margin";
  }
  return out;
}

std::string GaveWayWarning(const RobotModel& model, const CollisionWorld& world, const std::vector<MimicTarget>& targets,
                           const SketchParameterization& sketch, const JointPath& path) {
  constexpr int kSamples = 400;
  RobotData data(model);
  double first = -1.0, last = -1.0, worst = 0.0;
  std::string pair;
  for (int i = 0; i <= kSamples; ++i) {
    const double s = static_cast<double>(i) / kSamples;
    if (!ForwardKinematics(model, data, path.Position(s)).ok()) continue;
    const PairDistance closest = world.Closest(model, data);
    if (closest.distance > world.options().margin + 0.005) continue;
    double deviation = 0.0;
    for (size_t k = 0; k < targets.size(); ++k) {
      deviation = std::max(deviation, (PointPosition(model, data, targets[k].point) -
                                       sketch.PositionAt(static_cast<int>(k), s)).norm());
    }
    if (deviation <= 0.01) continue;
    if (first < 0) first = s;
    last = s;
    if (deviation > worst) {
      worst = deviation;
      pair = world.PairName(closest.pair);
    }
  }
  if (first < 0) return {};
  char text[320];
  std::snprintf(text, sizeof(text),
                "kept clear of %s: from %.0f %% to %.0f %% of the sketch (t = %.2f-%.2f s) the robot is up to %.3f m off "
                "the stroke",
                pair.c_str(), 100 * first, 100 * last, sketch.TimeAt(first), sketch.TimeAt(last), worst);
  return text;
}

}  // namespace sketchmimic
