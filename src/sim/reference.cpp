#include "sim/reference.hpp"

#include <algorithm>
#include <cmath>

namespace sketchmimic {

namespace {

// Central differences of the columns of x at times t (one-sided at the ends).
Eigen::MatrixXd Differentiate(const std::vector<double>& t, const Eigen::MatrixXd& x) {
  const int n = static_cast<int>(t.size());
  Eigen::MatrixXd d(n, x.cols());
  for (int k = 0; k < n; ++k) {
    const int a = std::max(0, k - 1), b = std::min(n - 1, k + 1);
    d.row(k) = (x.row(b) - x.row(a)) / (t[b] - t[a]);
  }
  return d;
}

}  // namespace

SampledTrajectory SpeedUp(const SampledTrajectory& samples, double factor) {
  SampledTrajectory out = samples;
  for (double& t : out.t) t /= factor;
  if (out.qd.size()) out.qd *= factor;
  if (out.qdd.size()) out.qdd *= factor * factor;
  if (out.qddd.size()) out.qddd *= factor * factor * factor;
  out.tau.resize(0, 0);
  return out;
}

Expected<TrackingReference> TrackingReference::Create(const RobotModel& model, const SampledTrajectory& s) {
  const int n = s.samples();
  if (n < 2) return InvalidInput("the trajectory needs at least two samples to be replayed");
  for (int k = 1; k < n; ++k) {
    if (!(s.t[k] > s.t[k - 1])) return InvalidInput("the trajectory's times must increase");
  }
  TrackingReference r;
  r.t_.resize(n);
  for (int k = 0; k < n; ++k) r.t_[k] = s.t[k] - s.t[0];
  const Eigen::MatrixXd qd_file = s.has_velocities ? s.qd : Differentiate(s.t, s.q);
  const Eigen::MatrixXd qdd_file = s.has_accelerations && s.has_velocities ? s.qdd : Differentiate(s.t, qd_file);
  const int nq = model.nq();
  r.q_.resize(n, nq);
  r.qd_.resize(n, nq);
  r.qdd_.resize(n, nq);
  const std::vector<std::string> names = model.DofNames();
  for (int j = 0; j < nq; ++j) {
    const auto it = std::find(s.joint_names.begin(), s.joint_names.end(), names[j]);
    if (it == s.joint_names.end()) return InvalidInput("the trajectory has no joint " + names[j]);
    const int c = static_cast<int>(it - s.joint_names.begin());
    r.q_.col(j) = s.q.col(c);
    r.qd_.col(j) = qd_file.col(c);
    r.qdd_.col(j) = qdd_file.col(c);
  }
  if (!r.q_.allFinite() || !r.qd_.allFinite() || !r.qdd_.allFinite()) {
    return InvalidInput("the trajectory has a value that is not a finite number");
  }
  return r;
}

void TrackingReference::Evaluate(double time, Eigen::VectorXd& q, Eigen::VectorXd& qd, Eigen::VectorXd& qdd) const {
  const int n = static_cast<int>(t_.size());
  if (time >= t_.back()) {
    q = q_.row(n - 1).transpose();
    qd.setZero(q.size());
    qdd.setZero(q.size());
    return;
  }
  time = std::max(time, 0.0);
  int k = std::clamp(segment_, 0, n - 2);
  if (!(t_[k] <= time && time < t_[k + 1])) {
    k = static_cast<int>(std::upper_bound(t_.begin(), t_.end(), time) - t_.begin()) - 1;
    k = std::clamp(k, 0, n - 2);
  }
  segment_ = k;
  const double h = t_[k + 1] - t_[k], s = (time - t_[k]) / h;
  q.resize(q_.cols());
  qd.resize(q_.cols());
  qdd.resize(q_.cols());
  for (int j = 0; j < q_.cols(); ++j) {
    const double p0 = q_(k, j), p1 = q_(k + 1, j), dp = p1 - p0;
    const double v0 = qd_(k, j) * h, v1 = qd_(k + 1, j) * h;
    const double a0 = qdd_(k, j) * h * h, a1 = qdd_(k + 1, j) * h * h;
    const double c0 = p0, c1 = v0, c2 = 0.5 * a0;
    const double c3 = 10 * dp - 6 * v0 - 4 * v1 - 1.5 * a0 + 0.5 * a1;
    const double c4 = -15 * dp + 8 * v0 + 7 * v1 + 1.5 * a0 - a1;
    const double c5 = 6 * dp - 3 * v0 - 3 * v1 - 0.5 * a0 + 0.5 * a1;
    q[j] = c0 + s * (c1 + s * (c2 + s * (c3 + s * (c4 + s * c5))));
    qd[j] = (c1 + s * (2 * c2 + s * (3 * c3 + s * (4 * c4 + s * 5 * c5)))) / h;
    qdd[j] = (2 * c2 + s * (6 * c3 + s * (12 * c4 + s * 20 * c5))) / (h * h);
  }
}

}  // namespace sketchmimic
