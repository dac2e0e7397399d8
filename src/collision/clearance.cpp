#include "collision/clearance.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include "core/parallel.hpp"
#include "robot/kinematics.hpp"

namespace sketchmimic {
namespace {

}  // namespace

// reach[o][j]: an upper bound on the distance of any point of object o from
// the origin of dof j's joint, for every configuration (0 where dof j does
// not move o; 1 for a prismatic dof, whose motion moves points by |dq|).
std::vector<Eigen::VectorXd> ObjectReaches(const RobotModel& model, const CollisionWorld& world) {
  std::vector<Eigen::VectorXd> reach;
  for (const CollisionWorld::Object& object : world.objects()) {
    Eigen::VectorXd r = Eigen::VectorXd::Zero(model.nq());
    if (object.link >= 0 && object.body > 0) {
      const Link& link = model.links()[object.link];
      double extent = 0.0;  // from the body frame to the farthest point of the shapes
      for (const CollisionShape& shape : object.shapes) {
        const Transform body_from_shape = link.body_from_link * shape.frame_from_shape;
        extent = std::max(extent, body_from_shape.translation.norm() + shape.BoundingRadius());
      }
      double chain = extent;  // grows from the body towards the root
      for (int b = object.body; b > 0; b = model.bodies()[b].parent) {
        const Body& body = model.bodies()[b];
        r[b - 1] = body.type == JointType::kPrismatic ? 1.0 : chain;
        chain += body.parent_from_joint.translation.norm();
        if (body.type == JointType::kPrismatic) {
          const DofLimits& l = model.limits()[b - 1];
          chain += std::isfinite(l.lower) && std::isfinite(l.upper) ? std::max(std::abs(l.lower), std::abs(l.upper))
                                                                   : 1e3;
        }
      }
    }
    reach.push_back(r);
  }
  return reach;
}

MotionBound::MotionBound(const RobotModel& model, const CollisionWorld& world) {
  const std::vector<Eigen::VectorXd> reach = ObjectReaches(model, world);
  reach_.resize(static_cast<Eigen::Index>(reach.size()), model.nq());
  for (size_t o = 0; o < reach.size(); ++o) reach_.row(static_cast<Eigen::Index>(o)) = reach[o].transpose();
  for (const CollisionWorld::Pair& pair : world.pairs()) pairs_.emplace_back(pair.a, pair.b);
}

std::vector<Eigen::VectorXd> PairReaches(const RobotModel& model, const CollisionWorld& world) {
  const std::vector<Eigen::VectorXd> reach = ObjectReaches(model, world);
  std::vector<Eigen::VectorXd> out;
  out.reserve(world.pairs().size());
  for (const CollisionWorld::Pair& pair : world.pairs()) out.push_back(reach[pair.a] + reach[pair.b]);
  return out;
}

namespace {

// CheckClearance over samples [begin, end): a report of its own, with the
// bounds carried from sample to sample within the range only.
ClearanceReport CheckRange(const RobotModel& model, const CollisionWorld& world,
                           const MotionBound& motion, const std::vector<Eigen::VectorXd>& q,
                           const std::vector<double>& times, double limit, int begin, int end, RobotData& data,
                           PosedShapes& poses, Eigen::VectorXd& moved) {
  ClearanceReport report;
  const int num_pairs = static_cast<int>(world.pairs().size());
  std::vector<double> lower(num_pairs, -std::numeric_limits<double>::infinity());  // distance lower bounds
  for (int k = begin; k < end; ++k) {
    if (k > begin) motion.Lower(q[k - 1], q[k], lower, moved);
    if (!ForwardKinematics(model, data, q[k]).ok()) continue;
    world.ShapePoses(model, data, &poses);
    bool violated = false;
    for (int p = 0; p < num_pairs; ++p) {
      const double needed = std::max(limit, report.min_distance);
      if (lower[p] - kDistanceBoundSlack >= needed) continue;
      const double bound = world.LowerBound(poses, p, needed + kDistanceBoundSlack);
      if (bound > needed + kDistanceBoundSlack) {
        lower[p] = bound;
        continue;
      }
      PairDistance d = world.Distance(poses, p);
      ++report.distance_queries;
      if (d.distance < 0.0) d = world.Distance(poses, p, DistanceQuery::kReport);  // the depth a report gives
      lower[p] = d.distance;
      if (d.distance < limit) violated = true;
      if (d.distance < report.min_distance) {
        report.min_distance = d.distance;
        report.min_sample = k;
        report.min_time = static_cast<size_t>(k) < times.size() ? times[k] : 0.0;
        report.min_pair = world.PairName(p);
        report.min_pair_margin = world.PairMargin(p);
      }
    }
    if (violated) report.violations.push_back(k);
  }
  return report;
}

}  // namespace

ClearanceReport CheckClearance(const RobotModel& model, const CollisionWorld& world,
                               const std::vector<Eigen::VectorXd>& q, const std::vector<double>& times,
                               double tolerance) {
  ClearanceReport report;
  report.checked = !world.empty();
  report.margin = world.options().margin;
  report.min_pair_margin = report.margin;
  report.samples = static_cast<int>(q.size());
  if (world.empty() || q.empty()) return report;
  const double limit = report.margin - tolerance;
  const MotionBound motion(model, world);
  // Ranges of samples checked independently, on the solver's threads: each
  // finds the minimum of its own samples exactly (a bound never hides a
  // pair that could be below the range's minimum so far), so the merged
  // minimum, its sample (the first of equals) and the violations are those
  // of one pass in order; only the count of distance queries differs.
  constexpr int kRange = 250;
  const int n = static_cast<int>(q.size());
  struct Slot {
    explicit Slot(const RobotModel& model) : data(model) {}
    RobotData data;
    PosedShapes poses;
    Eigen::VectorXd moved;
  };
  std::vector<ClearanceReport> parts(static_cast<size_t>(RangeCount(n, kRange)));
  const auto make = [&] { return std::make_unique<Slot>(model); };
  ForEachRange(n, kRange, make, [&](int begin, int end, int r, Slot& w) {
    parts[static_cast<size_t>(r)] =
        CheckRange(model, world, motion, q, times, limit, begin, end, w.data, w.poses, w.moved);
  });
  for (ClearanceReport& part : parts) {
    report.distance_queries += part.distance_queries;
    report.violations.insert(report.violations.end(), part.violations.begin(), part.violations.end());
    if (part.min_distance < report.min_distance) {
      report.min_distance = part.min_distance;
      report.min_sample = part.min_sample;
      report.min_time = part.min_time;
      report.min_pair = std::move(part.min_pair);
      report.min_pair_margin = part.min_pair_margin;
    }
  }
  // The minimum is the least distance to a margin (a pair held to its own
  // is measured less its extra, CollisionWorld::PairMargin); said as the
  // pair's true distance.
  if (report.min_sample >= 0) report.min_distance += report.min_pair_margin - report.margin;
  return report;
}

ClosestAlong ClosestPairAlong(const RobotModel& model, const CollisionWorld& world, const std::vector<Eigen::VectorXd>& q) {
  ClosestAlong out;
  out.distance.assign(q.size(), std::numeric_limits<double>::infinity());
  out.pair.assign(q.size(), -1);
  if (world.empty()) return out;
  const MotionBound motion(model, world);
  Eigen::VectorXd moved;
  const int num_pairs = static_cast<int>(world.pairs().size());
  std::vector<double> lower(num_pairs, -std::numeric_limits<double>::infinity());
  RobotData data(model);
  PosedShapes poses;
  std::vector<int> order(num_pairs);
  for (size_t k = 0; k < q.size(); ++k) {
    if (k > 0) motion.Lower(q[k - 1], q[k], lower, moved);
    if (!ForwardKinematics(model, data, q[k]).ok()) continue;
    world.ShapePoses(model, data, &poses);
    // Likely closest first, so that the rest can be skipped.
    for (int p = 0; p < num_pairs; ++p) order[p] = p;
    std::sort(order.begin(), order.end(), [&](int a, int b) { return lower[a] < lower[b]; });
    for (int p : order) {
      if (lower[p] - kDistanceBoundSlack >= out.distance[k]) break;  // sorted: the rest are farther too
      const double bound = world.LowerBound(poses, p, out.distance[k] + kDistanceBoundSlack);
      if (bound > out.distance[k] + kDistanceBoundSlack) {
        lower[p] = bound;
        continue;
      }
      const PairDistance d = world.Distance(poses, p);
      lower[p] = d.distance;
      if (d.distance < out.distance[k]) {
        out.distance[k] = d.distance;
        out.pair[k] = p;
      }
    }
  }
  return out;
}

}  // namespace sketchmimic
