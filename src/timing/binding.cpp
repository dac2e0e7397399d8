#include "timing/binding.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "core/text.hpp"
#include "timing/feasibility.hpp"

namespace sketchmimic {

namespace {

// The binding kind and joint of one state's ratios (the largest ratio wins).
void Classify(const LimitRatios& r, BindingPoint& p) {
  const std::array<std::pair<double, std::pair<LimitKind, int>>, 5> candidates = {{
      {r[LimitKind::kVelocity].ratio, {LimitKind::kVelocity, r[LimitKind::kVelocity].joint}},
      {r[LimitKind::kAcceleration].ratio, {LimitKind::kAcceleration, r[LimitKind::kAcceleration].joint}},
      {r[LimitKind::kJerk].ratio, {LimitKind::kJerk, r[LimitKind::kJerk].joint}},
      {r[LimitKind::kTorque].ratio, {LimitKind::kTorque, r[LimitKind::kTorque].joint}},
      {r[LimitKind::kBalance].ratio, {LimitKind::kBalance, -1}},
  }};
  p.ratio = 0.0;
  for (const auto& [ratio, what] : candidates) {
    if (ratio > p.ratio) {
      p.ratio = ratio;
      p.kind = what.first;
      p.joint = what.second;
    }
  }
  if (p.ratio < kBindingRatio) {
    p.kind = LimitKind::kNone;
    p.joint = -1;
  }
}

BindingSummary Summarize(const std::vector<BindingPoint>& points, const RobotModel& model) {
  const int nq = model.nq();
  BindingSummary summary;
  const int n = static_cast<int>(points.size());
  if (n < 2) return summary;
  const double total = points.back().t - points.front().t;
  if (!(total > 0.0) || !std::isfinite(total)) return summary;
  std::vector<double> joint_time(nq, 0.0);
  for (int i = 0; i < n; ++i) {
    // Each node stands for half of each neighbouring interval.
    const double before = i > 0 ? 0.5 * (points[i].t - points[i - 1].t) : 0.0;
    const double after = i + 1 < n ? 0.5 * (points[i + 1].t - points[i].t) : 0.0;
    const double w = (before + after) / total;
    summary.share[static_cast<int>(points[i].kind)] += w;
    if (points[i].joint >= 0 && points[i].joint < nq) joint_time[points[i].joint] += w;
  }
  std::vector<int> order(nq);
  for (int j = 0; j < nq; ++j) order[j] = j;
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return joint_time[a] > joint_time[b]; });
  for (int k = 0; k < std::min(3, nq); ++k) {
    if (joint_time[order[k]] > 0.0) {
      summary.top_joints.push_back({order[k], model.DofName(order[k]), joint_time[order[k]]});
    }
  }
  return summary;
}

}  // namespace

BindingReport AnalyzeBinding(const RobotModel& model, const Trajectory& trajectory, bool check_torque) {
  BindingReport report;
  const TimeScaling& sc = trajectory.scaling;
  if (sc.empty()) return report;
  const int k = sc.segments();
  const bool jerk = model.has_jerk_limits() && sc.smooth();
  RobotData data(model);
  TrajectoryPoint tp;
  PathDerivatives work;
  report.points.resize(kBindingSamplesPerSegment * k + 1);
  for (int i = 0; i < static_cast<int>(report.points.size()); ++i) {
    const int segment = std::min(k, i / kBindingSamplesPerSegment + 1);
    const double lambda = static_cast<double>(i - (segment - 1) * kBindingSamplesPerSegment) /
                          kBindingSamplesPerSegment;
    const PathState state = sc.AtSegment(segment, lambda);
    BindingPoint& p = report.points[i];
    p.s = state.s;
    p.t = lambda == 0.0 ? sc.node_times()[segment - 1] : lambda == 1.0 ? sc.node_times()[segment] : sc.TimeAt(state.s);
    p.sd = state.sd;
    trajectory.EvaluateInto(state, p.t, tp, work, jerk);
    p.sd_max = std::numeric_limits<double>::infinity();
    for (int j = 0; j < model.nq(); ++j) {
      const double d = std::abs(work.dq[j]);
      if (d > 1e-12) p.sd_max = std::min(p.sd_max, model.limits()[j].velocity / d);
    }
    Classify(EvaluateLimits(model, data, tp.q, tp.qd, tp.qdd, check_torque, p.t, nullptr, jerk ? &tp.qddd : nullptr),
             p);
  }
  report.summary = Summarize(report.points, model);
  return report;
}

std::string DescribeBinding(const RobotModel& model, const BindingSummary& summary) {
  std::string out;
  for (const LimitKind kind : {LimitKind::kVelocity, LimitKind::kAcceleration, LimitKind::kJerk, LimitKind::kTorque,
                               LimitKind::kBalance, LimitKind::kNone}) {
    const double share = summary.share[static_cast<int>(kind)];
    if (kind == LimitKind::kJerk && share == 0.0 && !model.has_jerk_limits()) continue;
    if (kind == LimitKind::kBalance && share == 0.0 && !model.stance()) continue;
    out += StrFormat("%s%s %.0f%%", out.empty() ? "" : ", ", LimitKindName(kind), 100.0 * share);
  }
  if (!summary.top_joints.empty()) {
    out += "; most:";
    for (size_t i = 0; i < summary.top_joints.size(); ++i) {
      out += StrFormat("%s %s %.0f%%", i ? "," : "", summary.top_joints[i].name.c_str(),
                       100.0 * summary.top_joints[i].share);
    }
  }
  return out;
}

}  // namespace sketchmimic
