#include "timing/feasibility.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>

#include "core/parallel.hpp"
#include "core/text.hpp"
#include "robot/contact_split.hpp"
#include "robot/dynamics.hpp"
#include "robot/stance.hpp"

namespace sketchmimic {

const char* LimitKindName(LimitKind kind) {
  switch (kind) {
    case LimitKind::kNone: return "none";
    case LimitKind::kVelocity: return "velocity";
    case LimitKind::kAcceleration: return "acceleration";
    case LimitKind::kJerk: return "jerk";
    case LimitKind::kTorque: return "torque";
    case LimitKind::kBalance: return "balance";
  }
  return "unknown";
}

double LimitRatios::Max() const {
  double worst = (*this)[kDynamicLimits[0]].ratio;
  for (size_t k = 1; k < kDynamicLimits.size(); ++k) worst = std::max(worst, (*this)[kDynamicLimits[k]].ratio);
  return worst;
}

void LimitRatios::Merge(const LimitRatios& o) {
  for (const LimitKind kind : kDynamicLimits) {
    if (o[kind].ratio > (*this)[kind].ratio) (*this)[kind] = o[kind];
  }
  refinable = std::max(refinable, o.refinable);
  if (o.position_excess > position_excess) {
    position_excess = o.position_excess;
    position_joint = o.position_joint;
    position_time = o.position_time;
  }
}

LimitRatios EvaluateLimits(const RobotModel& model, RobotData& data, const Eigen::VectorXd& q,
                           const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd, bool check_torque, double t,
                           Eigen::VectorXd* tau_out, const Eigen::VectorXd* qddd) {
  LimitRatios r;
  const int n = model.nq();
  for (int j = 0; j < n; ++j) {
    const DofLimits& l = model.limits()[j];
    if (qddd && std::isfinite(l.jerk)) {
      const double k = std::abs((*qddd)[j]) / l.jerk;
      if (k > r[LimitKind::kJerk].ratio) {
        r[LimitKind::kJerk].ratio = k;
        r[LimitKind::kJerk].joint = j;
        r[LimitKind::kJerk].time = t;
      }
    }
    const double excess = std::max(q[j] - l.upper, l.lower - q[j]);
    if (excess > r.position_excess) {
      r.position_excess = excess;
      r.position_joint = j;
      r.position_time = t;
    }
    const double v = std::abs(qd[j]) / l.velocity;
    if (v > r[LimitKind::kVelocity].ratio) {
      r[LimitKind::kVelocity].ratio = v;
      r[LimitKind::kVelocity].joint = j;
      r[LimitKind::kVelocity].time = t;
    }
    const double a = std::abs(qdd[j]) / l.acceleration;
    if (a > r[LimitKind::kAcceleration].ratio) {
      r[LimitKind::kAcceleration].ratio = a;
      r[LimitKind::kAcceleration].joint = j;
      r[LimitKind::kAcceleration].time = t;
    }
  }
  // What stage 2's rows see of the torques and the balance (LimitRatios::refinable).
  double rows_torque = 0.0, rows_balance = 0.0;
  if (check_torque && model.has_inertials()) {
    thread_local Eigen::VectorXd tau;
    tau.resize(n);
    const Stance* stance = model.stance();
    BaseWrench base;
    const bool ok = stance ? FloatingInverseDynamics(model, data, BaseMotion{}, q, qd, qdd, base, tau).ok()
                           : InverseDynamics(model, data, q, qd, qdd, tau).ok();
    if (ok && stance) {
      // The soles carry the wrench: its split gives the balance (the yaw
      // included) and the legs' torques (the root-held ones hang in the air).
      thread_local ContactSplit split;
      const ContactWrench wrench = AboutOrigin(*stance, base, Eigen::Vector3d::Zero());
      double b = SplitContactWrench(*stance, wrench, split);
      rows_balance = ZmpFrictionRatio(*stance, wrench);
      for (int j = 0; j < n && j < static_cast<int>(stance->chain.size()); ++j) {
        if (stance->chain[j]) rows_torque = std::max(rows_torque, std::abs(tau[j]) / model.limits()[j].effort);
      }
      AddSoleForces(*stance, split, tau);
      int moved = -1;  // a leg's joint off the standing pose: the feet are not where the rows assume
      for (int j = 0; j < n && j < static_cast<int>(stance->chain.size()); ++j) {
        if (stance->chain[j] && std::abs(q[j] - stance->standing_pose[j]) > Stance::kPlantedTolerance) moved = j;
      }
      if (moved >= 0) b = rows_balance = std::numeric_limits<double>::infinity();
      if (b > r[LimitKind::kBalance].ratio) {
        r[LimitKind::kBalance].ratio = b;
        r[LimitKind::kBalance].joint = moved;
        r[LimitKind::kBalance].time = t;
      }
    }
    if (ok) {
      for (int j = 0; j < n; ++j) {
        const double e = std::abs(tau[j]) / model.limits()[j].effort;
        if (!(stance && j < static_cast<int>(stance->chain.size()) && stance->chain[j])) {
          rows_torque = std::max(rows_torque, e);
        }
        if (e > r[LimitKind::kTorque].ratio) {
          r[LimitKind::kTorque].ratio = e;
          r[LimitKind::kTorque].joint = j;
          r[LimitKind::kTorque].time = t;
        }
      }
      if (tau_out) *tau_out = tau;
    }
    r.refinable = std::max({r[LimitKind::kVelocity].ratio, r[LimitKind::kAcceleration].ratio,
                            r[LimitKind::kJerk].ratio, rows_torque, rows_balance});
    return r;
  } else if (tau_out && model.has_inertials()) {
    tau_out->resize(n);
    ContactWrench wrench;
    (void)(model.stance() ? StanceWrench(model, data, q, qd, qdd, wrench, tau_out)
                          : InverseDynamics(model, data, q, qd, qdd, *tau_out));
  }
  r.refinable = r.Max();
  return r;
}

FeasibilityReport CheckTrajectory(const RobotModel& model, const Trajectory& trajectory, double rate_hz,
                                  bool check_torque, double record_threshold) {
  FeasibilityReport report;
  const double duration = trajectory.duration();
  const TimeScaling& sc = trajectory.scaling;
  const bool jerk = model.has_jerk_limits() && sc.smooth();
  if (model.has_jerk_limits() && !sc.smooth() && !sc.empty()) {
    // The acceleration jumps at the nodes.
    report.ratios[LimitKind::kJerk].ratio = std::numeric_limits<double>::infinity();
    report.ratios[LimitKind::kJerk].time = sc.segments() > 1 ? sc.node_times()[1] : 0.0;
  }
  if (!(duration > 0.0) || !std::isfinite(duration)) return report;
  // The samples in order: every 1/rate_hz s and the end, then each segment
  // boundary from both sides (sdd, or a smooth scaling's sddd, jumps there).
  const int steps = static_cast<int>(std::ceil(duration * rate_hz));
  const std::vector<double>& tn = sc.node_times();
  const int count = steps + 1 + 2 * std::max(0, sc.segments() - 1);
  const auto sample = [&](int i, double& t) {
    if (i <= steps) {
      t = std::min(duration, i / rate_hz);
      return sc.AtTime(t);
    }
    const int j = i - steps - 1, node = j / 2 + 1;
    t = tn[node];
    return j % 2 == 0 ? sc.AtSegment(node, 1.0) : sc.AtSegment(node + 1, 0.0);
  };
  // Ranges of samples on the solver's threads, merged in order: the worst of
  // each kind is the first of equals, as in one pass.
  struct Slot {
    explicit Slot(const RobotModel& model) : data(model) {}
    RobotData data;
    TrajectoryPoint p;
    PathDerivatives work;
  };
  constexpr int kRange = 250;
  std::vector<FeasibilityReport> parts(static_cast<size_t>(RangeCount(count, kRange)));
  const auto make = [&] { return std::make_unique<Slot>(model); };
  ForEachRange(count, kRange, make, [&](int begin, int end, int r, Slot& w) {
    FeasibilityReport& part = parts[static_cast<size_t>(r)];
    for (int i = begin; i < end; ++i) {
      double t = 0.0;
      const PathState state = sample(i, t);
      trajectory.EvaluateInto(state, t, w.p, w.work, jerk);
      const LimitRatios ratio = EvaluateLimits(model, w.data, w.p.q, w.p.qd, w.p.qdd, check_torque, t, nullptr,
                                               jerk ? &w.p.qddd : nullptr);
      part.ratios.Merge(ratio);
      ++part.samples;
      // Only where a constraint point can help (LimitRatios::refinable).
      if (ratio.refinable > 1.0 + record_threshold) {
        part.violations.push_back(state);
        part.violation_ratios.push_back(ratio.refinable);
      }
    }
  });
  for (const FeasibilityReport& part : parts) {
    report.ratios.Merge(part.ratios);
    report.samples += part.samples;
    report.violations.insert(report.violations.end(), part.violations.begin(), part.violations.end());
    report.violation_ratios.insert(report.violation_ratios.end(), part.violation_ratios.begin(),
                                   part.violation_ratios.end());
  }
  return report;
}

std::string DescribeRatios(const RobotModel& model, const LimitRatios& r, bool torque_checked) {
  const auto name = [&model](int j) { return j >= 0 ? model.DofName(j) : std::string("-"); };
  // "velocity 0.9812 (joint2 at 1.234 s)", or "... (joint2 at 1.234 s, from the positions)".
  const auto one = [&](LimitKind kind, const char* from) {
    const LimitExtreme& e = r[kind];
    return StrFormat("%s %.4f (%s at %.3f s%s%s)", LimitKindName(kind), e.ratio, name(e.joint).c_str(), e.time,
                     e.implied ? ", " : "", e.implied ? from : "");
  };
  std::string out = one(LimitKind::kVelocity, "from the positions") + ", " +
                    one(LimitKind::kAcceleration, "from the velocities or positions");
  out += torque_checked ? ", " + one(LimitKind::kTorque, "at the mean acceleration between samples")
                        : std::string(", torque not checked");
  if (model.has_jerk_limits()) out += ", " + one(LimitKind::kJerk, "from the accelerations or positions");
  if (torque_checked && model.stance()) {
    const LimitExtreme& e = r[LimitKind::kBalance];
    if (e.joint >= 0) {
      out += StrFormat(", balance: the feet move (%s leaves the standing pose at %.3f s)", name(e.joint).c_str(),
                       e.time);
    } else {
      out += StrFormat(", balance %.4f (ZMP, friction and yaw at %.3f s%s)", e.ratio, e.time,
                       e.implied ? ", at the mean acceleration between samples" : "");
    }
  }
  if (r.position_excess > 1e-9) {
    out += StrFormat(", position limit exceeded by %.3g %s (%s at %.3f s)", r.position_excess,
                     r.position_joint >= 0 && model.bodies()[r.position_joint + 1].type == JointType::kPrismatic ? "m" : "rad",
                     name(r.position_joint).c_str(), r.position_time);
  }
  return out;
}

}  // namespace sketchmimic
