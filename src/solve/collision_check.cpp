#include "solve/collision_check.hpp"

#include <cmath>
#include <cstdio>

#include "core/text.hpp"

#include "robot/kinematics.hpp"
#include "solve/certificate.hpp"

namespace sketchmimic {

ClearanceReport CheckTrajectoryClearance(const RobotModel& model, const CollisionWorld& world,
                                         const Trajectory& trajectory, std::vector<double>* violation_s,
                                         double trial_rate_hz) {
  // The certificate's own samples (solve/certificate.hpp), so that the
  // solver's last refinement round is the certificate's collision check.
  std::vector<double> times;
  if (trial_rate_hz > 0.0) {
    const double duration = trajectory.duration();
    for (long k = 0; k / trial_rate_hz < duration; ++k) times.push_back(k / trial_rate_hz);
    times.push_back(duration);
  } else {
    times = CertificateTimes(trajectory);
  }
  std::vector<Eigen::VectorXd> q;
  std::vector<double> s;
  q.reserve(times.size());
  s.reserve(times.size());
  for (const double t : times) {
    const TrajectoryPoint point = trajectory.At(t);
    q.push_back(point.q);
    s.push_back(point.state.s);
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
  if (r.clear()) {
    return StrFormat("collision-free %s: closest %s %s%.1f mm at t = %.3f s (margin %.0f mm)", where.c_str(),
                     r.min_pair.c_str(), r.min_distance < 0 ? "overlap " : "", std::abs(r.min_distance) * 1e3,
                     r.min_time, r.margin * 1e3);
  }
  const size_t bad = r.violations.size();
  const std::string share = bad == static_cast<size_t>(r.samples)
                                ? "all " + std::to_string(r.samples) + " samples"
                                : std::to_string(bad) + " of " + std::to_string(r.samples) + " samples";
  return StrFormat("COLLIDING (checked %s): %s closer than the margin (%.0f mm); closest %s %s%.1f mm at t = %.3f s",
                   where.c_str(), share.c_str(), r.margin * 1e3, r.min_pair.c_str(),
                   r.min_distance < 0 ? "overlap " : "", std::abs(r.min_distance) * 1e3, r.min_time);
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
