#include "solve/collision_check.hpp"

#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include "core/text.hpp"

#include "robot/kinematics.hpp"
#include "timing/sampling.hpp"

namespace sketchmimic {

ClearanceReport CheckTrajectoryClearance(const RobotModel& model, const CollisionWorld& world,
                                         const Trajectory& trajectory, std::vector<double>* violation_s,
                                         double trial_rate_hz) {
  // The certificate's own samples (timing/sampling.hpp), so that the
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

ClearanceReport CheckSampledClearance(const RobotModel& model, const CollisionWorld& world,
                                      const SampledTrajectory& samples, const TimeScaling& scaling,
                                      std::vector<double>* violation_s) {
  std::vector<Eigen::VectorXd> q(static_cast<size_t>(samples.samples()));
  for (int k = 0; k < samples.samples(); ++k) q[static_cast<size_t>(k)] = samples.q.row(k).transpose();
  ClearanceReport report = CheckClearance(model, world, q, samples.t);
  if (violation_s) {
    violation_s->clear();
    const size_t count = report.violations.size();
    const size_t stride = std::max<size_t>(1, (count + 199) / 200);
    for (size_t i = 0; i < count; i += stride) {
      violation_s->push_back(scaling.AtTime(samples.t[static_cast<size_t>(report.violations[i])]).s);
    }
  }
  return report;
}

std::string DescribeClearance(const ClearanceReport& r, const std::string& where) {
  // The closest pair is the one nearest its margin: an obstacle's own when it has one.
  const std::string own = r.min_pair_margin != r.margin ? StrFormat("; its own %.0f mm", r.min_pair_margin * 1e3) : "";
  if (r.clear()) {
    return StrFormat("collision-free %s: closest %s %s%.1f mm at t = %.3f s (margin %.0f mm%s)", where.c_str(),
                     r.min_pair.c_str(), r.min_distance < 0 ? "overlap " : "", std::abs(r.min_distance) * 1e3,
                     r.min_time, r.margin * 1e3, own.c_str());
  }
  const size_t bad = r.violations.size();
  const std::string share = bad == static_cast<size_t>(r.samples)
                                ? "all " + std::to_string(r.samples) + " samples"
                                : std::to_string(bad) + " of " + std::to_string(r.samples) + " samples";
  return StrFormat("COLLIDING (checked %s): %s closer than the margin (%.0f mm); closest %s %s%.1f mm at t = %.3f s%s",
                   where.c_str(), share.c_str(), r.margin * 1e3, r.min_pair.c_str(),
                   r.min_distance < 0 ? "overlap " : "", std::abs(r.min_distance) * 1e3, r.min_time,
                   own.empty() ? "" : (" (" + own.substr(2) + ")").c_str());
}

std::string GaveWayWarning(const RobotModel& model, const CollisionWorld& world, const std::vector<MimicTarget>& targets,
                           const SketchParameterization& sketch, const JointPath& path) {
  constexpr int kSamples = 400;
  RobotData data(model);
  // Which pair made the path give way: of the pairs near the margin where a
  // point is off its stroke, one with an obstacle and the point's own link
  // first, then one with an obstacle, then one with the point's link, then
  // any (two links a robot is built close together stay near the margin
  // everywhere and explain nothing).
  struct Stretch {
    double first = -1.0, last = -1.0, worst = 0.0;
  };
  std::map<int, Stretch> stretches;
  int best_pair = -1, best_rank = 4;
  std::vector<PairDistance> near;
  // Links near the margin of each other in the neutral pose are built that close: never the reason.
  std::set<int> built_close;
  if (ForwardKinematics(model, data, model.NeutralConfiguration()).ok()) {
    world.Distances(model, data, world.options().margin + 0.005, &near);
    for (const PairDistance& d : near) {
      if (world.objects()[world.pairs()[d.pair].b].link >= 0) built_close.insert(d.pair);
    }
  }
  for (int i = 0; i <= kSamples; ++i) {
    const double s = static_cast<double>(i) / kSamples;
    if (!ForwardKinematics(model, data, path.Position(s)).ok()) continue;
    double deviation = 0.0;
    int off_link = -1;
    for (size_t k = 0; k < targets.size(); ++k) {
      const double d = (PointPosition(model, data, targets[k].point) - sketch.PositionAt(static_cast<int>(k), s)).norm();
      if (d > deviation) {
        deviation = d;
        off_link = targets[k].point.link;
      }
    }
    if (deviation <= 0.01) continue;
    world.Distances(model, data, world.options().margin + 0.005, &near);
    for (const PairDistance& d : near) {
      if (built_close.count(d.pair)) continue;
      const CollisionWorld::Object& a = world.objects()[world.pairs()[d.pair].a];
      const CollisionWorld::Object& b = world.objects()[world.pairs()[d.pair].b];
      const bool obstacle = b.link < 0, own = a.link == off_link || b.link == off_link;
      const int rank = obstacle && own ? 0 : obstacle ? 1 : own ? 2 : 3;
      Stretch& st = stretches[d.pair];
      if (st.first < 0) st.first = s;
      st.last = s;
      st.worst = std::max(st.worst, deviation);
      if (rank < best_rank || (rank == best_rank && st.worst > stretches[best_pair].worst)) {
        best_rank = rank;
        best_pair = d.pair;
      }
    }
  }
  if (best_pair < 0) return {};
  const Stretch& st = stretches[best_pair];
  if (std::lround(100 * st.first) == std::lround(100 * st.last)) {  // not "from 20 % to 20 %"
    return StrFormat("kept clear of %s: at %.0f %% of the sketch (t = %.2f s) the robot is up to %.3f m off the stroke",
                     world.PairName(best_pair).c_str(), 100 * st.first, sketch.TimeAt(st.first), st.worst);
  }
  return StrFormat("kept clear of %s: from %.0f %% to %.0f %% of the sketch (t = %.2f-%.2f s) the robot is up to %.3f m "
                   "off the stroke",
                   world.PairName(best_pair).c_str(), 100 * st.first, 100 * st.last, sketch.TimeAt(st.first),
                   sketch.TimeAt(st.last), st.worst);
}

}  // namespace sketchmimic
