#include "timing/scaling/time_scaling.hpp"

#include <algorithm>
#include <cmath>

namespace sketchmimic {

TimeScaling::TimeScaling(std::vector<double> x) : x_(std::move(x)) {
  for (double& v : x_) v = std::max(v, 0.0);
  t_.assign(x_.size(), 0.0);
  const double ds = x_.size() > 1 ? 1.0 / (x_.size() - 1) : 1.0;
  for (size_t i = 1; i < x_.size(); ++i) {
    const double speed_sum = std::sqrt(x_[i - 1]) + std::sqrt(x_[i]);
    t_[i] = t_[i - 1] + (speed_sum > 0.0 ? 2.0 * ds / speed_sum : INFINITY);
  }
}

TimeScaling::TimeScaling(SmoothProfile profile) : kind_(Kind::kSmooth), profile_(std::move(profile)) {
  const int k = profile_.segments();
  if (profile_.empty()) {
    kind_ = Kind::kPiecewiseLinear;
    profile_ = SmoothProfile();
    return;
  }
  profile_.BuildTimeTables();
  x_.assign(k + 1, 0.0);
  t_.assign(k + 1, 0.0);
  for (int i = 1; i <= k; ++i) {
    x_[i] = i < k ? profile_.At(i, 1.0).x : 0.0;
    t_[i] = t_[i - 1] + profile_.SegmentTime(i);
  }
}

TimeScaling TimeScaling::Scaled(double f) const {
  if (smooth()) return TimeScaling(profile_.Scaled(f));
  std::vector<double> x = x_;
  for (double& v : x) v *= f;
  return TimeScaling(std::move(x));
}

PathState TimeScaling::AtSegment(int i, double lambda) const {
  PathState state;
  if (empty()) return state;
  const int k = segments();
  i = std::clamp(i, 1, k);
  lambda = std::clamp(lambda, 0.0, 1.0);
  const double h = ds();
  state.segment = i;
  state.s = std::min(1.0, (i - 1 + lambda) * h);
  if (smooth()) {
    const ProfileValue v = profile_.At(i, lambda);
    state.sd = v.sd;
    state.sdd = v.sdd;
    state.sddd = v.sddd;
    return state;
  }
  const double x = (1.0 - lambda) * x_[i - 1] + lambda * x_[i];
  state.sd = std::sqrt(std::max(0.0, x));
  state.sdd = (x_[i] - x_[i - 1]) / (2.0 * h);
  return state;
}

TimeScaling ScalingFromScaledSpeeds(const Eigen::VectorXd& y, double t_ref) {
  const int k = static_cast<int>(y.size()) + 1;
  std::vector<double> x(k + 1, 0.0);
  for (int i = 1; i < k; ++i) x[i] = std::max(0.0, y[i - 1]) / (t_ref * t_ref);
  return TimeScaling(std::move(x));
}

PathState TimeScaling::AtTime(double t) const {
  PathState state;
  if (empty()) return state;
  const int k = segments();
  t = std::clamp(t, 0.0, duration());
  int i = static_cast<int>(std::upper_bound(t_.begin(), t_.end(), t) - t_.begin());
  i = std::clamp(i, 1, k);
  const double h = ds();
  const double x0 = x_[i - 1], x1 = x_[i];
  const double u = (x1 - x0) / (2.0 * h);
  const double sd0 = std::sqrt(x0);
  const double tau = std::clamp(t - t_[i - 1], 0.0, t_[i] - t_[i - 1]);
  if (smooth()) return AtSegment(i, profile_.LambdaAfter(i, tau));
  const double s0 = (i - 1) * h;
  state.segment = i;
  state.sdd = u;
  state.sd = std::max(0.0, sd0 + u * tau);
  state.s = std::clamp(s0 + sd0 * tau + 0.5 * u * tau * tau, s0, i * h);
  return state;
}

PathState TimeScaling::AtParameter(double s) const {
  PathState state;
  if (empty()) return state;
  const int k = segments();
  const double h = ds();
  s = std::clamp(s, 0.0, 1.0);
  const int i = std::clamp(static_cast<int>(std::floor(s / h)) + 1, 1, k);
  const double lambda = std::clamp((s - (i - 1) * h) / h, 0.0, 1.0);
  if (smooth()) return AtSegment(i, lambda);
  const double x = (1.0 - lambda) * x_[i - 1] + lambda * x_[i];
  state.s = s;
  state.segment = i;
  state.sd = std::sqrt(std::max(0.0, x));
  state.sdd = (x_[i] - x_[i - 1]) / (2.0 * h);
  return state;
}

double TimeScaling::TimeAt(double s) const {
  if (empty()) return 0.0;
  const PathState st = AtParameter(s);
  const double h = ds();
  if (smooth()) {
    const double lambda = std::clamp((std::clamp(s, 0.0, 1.0) - (st.segment - 1) * h) / h, 0.0, 1.0);
    return t_[st.segment - 1] + profile_.TimeInSegment(st.segment, lambda);
  }
  const double s0 = (st.segment - 1) * h;
  const double sum = std::sqrt(x_[st.segment - 1]) + st.sd;
  const double d = s - s0;
  return t_[st.segment - 1] + (d > 0.0 ? 2.0 * d / sum : 0.0);
}

void Trajectory::EvaluateInto(const PathState& state, double t, TrajectoryPoint& out, PathDerivatives& w,
                              bool jerk) const {
  out.t = t;
  out.state = state;
  path.Evaluate(state.s, &out.q, &w.dq, &w.ddq, jerk ? &w.dddq : nullptr);
  const double sd = state.sd;
  out.qd.resize(w.dq.size());
  out.qdd.resize(w.dq.size());
  out.qd.noalias() = w.dq * sd;
  out.qdd.noalias() = w.ddq * (sd * sd) + w.dq * state.sdd;
  if (jerk) {
    out.qddd.resize(w.dq.size());
    out.qddd.noalias() = w.dq * state.sddd + w.ddq * (3.0 * sd * state.sdd) + w.dddq * (sd * sd * sd);
  }
}

TrajectoryPoint Trajectory::AtState(const PathState& state, double t) const {
  TrajectoryPoint point;
  PathDerivatives work;
  EvaluateInto(state, t, point, work, true);
  return point;
}

TrajectoryPoint Trajectory::At(double t) const { return AtState(scaling.AtTime(t), t); }

}  // namespace sketchmimic
