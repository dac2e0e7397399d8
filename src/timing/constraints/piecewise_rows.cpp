#include "timing/constraints/piecewise_rows.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sketchmimic {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

Expected<PiecewiseRows> PiecewiseRows::Create(std::shared_ptr<const RobotModel> model, const JointPath& path,
                                              int segments, double t_ref, bool torque,
                                              std::vector<double> speed_cap) {
  PiecewiseRows rows;
  SM_RETURN_IF_ERROR(rows.Init(std::move(model), path, segments, t_ref, torque, std::move(speed_cap)));
  RobotData data(*rows.model_);
  SM_RETURN_IF_ERROR(rows.Setup(data));
  return rows;
}

Status PiecewiseRows::Setup(RobotData& data) {
  node_upper_.assign(k_ + 1, kInf);
  std::vector<Eigen::VectorXd> dq_nodes(k_ + 1);
  for (int i = 0; i <= k_; ++i) {
    Eigen::VectorXd q;
    path_.Evaluate(i * h_, &q, &dq_nodes[i]);
  }
  // Time scale: the sketch's duration, else the time at the velocity limits.
  if (!(t_ref_ > 0.0)) {
    double t = 0.0;
    for (int i = 1; i <= k_; ++i) {
      const double ub = std::min(VelocityBoundX(dq_nodes[i - 1]), VelocityBoundX(dq_nodes[i]));
      if (std::isfinite(ub)) t += h_ / std::sqrt(ub);
    }
    t_ref_ = std::max(t, 1e-3);
  }
  for (int i = 1; i < k_; ++i) node_upper_[i] = SpeedBoundX(dq_nodes[i], i * h_) * t_ref_ * t_ref_;
  // Every limit at both ends and the middle of each segment, and the
  // velocity limit (cheap: no dynamics) at the quarter points too, so that
  // the dense check rarely has to add points and re-solve.
  for (int i = 1; i <= k_; ++i) {
    for (double lambda : {0.0, 0.5, 1.0}) SM_RETURN_IF_ERROR(AddPoint(i, lambda, data));
    for (double lambda : {0.25, 0.75}) AddVelocityRow(i, lambda);
  }
  return Status::Ok();
}

double PiecewiseRows::VelocityBoundX(const Eigen::VectorXd& dq) const {
  double bound = kInf;
  for (int j = 0; j < model_->nq(); ++j) {
    const double d = std::abs(dq[j]);
    if (d > 1e-12) bound = std::min(bound, std::pow(model_->limits()[j].velocity / d, 2));
  }
  return bound;
}

double PiecewiseRows::SpeedBoundX(const Eigen::VectorXd& dq, double s) const {
  return std::min(VelocityBoundX(dq), SpeedCapAt(speed_cap_, s / h_));
}

Status PiecewiseRows::AddPoint(int segment, double lambda, RobotData& data) {
  if (!point_keys_.emplace(PointKey(segment, lambda), true).second) return Status::Ok();
  PathPoint p;
  p.segment = segment;
  p.lambda = lambda;
  SM_RETURN_IF_ERROR(EvaluatePoint(p, false, &data));
  return BuildRows(p);
}

void PiecewiseRows::AddVelocityRow(int segment, double lambda) {
  Eigen::VectorXd q, dq;
  path_.Evaluate((segment - 1 + lambda) * h_, &q, &dq);
  const double bound = SpeedBoundX(dq, (segment - 1 + lambda) * h_);
  if (!std::isfinite(bound)) return;
  const int prev = VarOfNode(segment - 1), next = VarOfNode(segment);
  const double yb = bound * t_ref_ * t_ref_;
  const BarrierRow row{prev, next, prev >= 0 ? (1.0 - lambda) / yb : 0.0, next >= 0 ? lambda / yb : 0.0, -kInf, 1.0};
  const double up_prev = prev >= 0 ? node_upper_[segment - 1] : 0.0, up_next = next >= 0 ? node_upper_[segment] : 0.0;
  if (row.c_prev * up_prev + row.c_next * up_next <= 1.0) return;  // implied by the node bounds
  rows_.push_back(row);
}

Status PiecewiseRows::BuildRows(const PathPoint& p) {
  const int n = model_->nq();
  const int i = p.segment;
  const double lam = p.lambda;
  const double inv_t2 = 1.0 / (t_ref_ * t_ref_);
  const int prev = VarOfNode(i - 1), next = VarOfNode(i);
  const double up_prev = prev >= 0 ? node_upper_[i - 1] : 0.0;
  const double up_next = next >= 0 ? node_upper_[i] : 0.0;
  const double s = (i - 1 + lam) * h_;
  const auto add = [&](double cp, double cn, double lower, double upper, const char* what, int joint) -> Status {
    if (prev < 0) cp = 0.0;
    if (next < 0) cn = 0.0;
    if (lower > 0.0 || upper < 0.0) {
      return CannotHoldAtRest(joint, s, what);  // violated even at rest
    }
    // Redundant on the box [0, up_prev] x [0, up_next]?
    const double hi = std::max(0.0, cp) * up_prev + std::max(0.0, cn) * up_next;
    const double lo = std::min(0.0, cp) * up_prev + std::min(0.0, cn) * up_next;
    const bool finite_box = std::isfinite(hi) && std::isfinite(lo);
    if (cp == 0.0 && cn == 0.0) return Status::Ok();
    if (finite_box && hi <= upper && lo >= lower) return Status::Ok();
    rows_.push_back(BarrierRow{prev, next, cp, cn, lower, upper});
    return Status::Ok();
  };
  for (int j = 0; j < n; ++j) {
    const DofLimits& l = model_->limits()[j];
    const double a_prev = (p.ddq[j] * (1.0 - lam) - p.dq[j] / (2.0 * h_)) * inv_t2 / l.acceleration;
    const double a_next = (p.ddq[j] * lam + p.dq[j] / (2.0 * h_)) * inv_t2 / l.acceleration;
    SM_RETURN_IF_ERROR(add(a_prev, a_next, -1.0, 1.0, "acceleration", j));
    if (torque_) {
      const double e = l.effort;
      const double t_prev = (p.b[j] * (1.0 - lam) - p.a[j] / (2.0 * h_)) * inv_t2 / e;
      const double t_next = (p.b[j] * lam + p.a[j] / (2.0 * h_)) * inv_t2 / e;
      SM_RETURN_IF_ERROR(add(t_prev, t_next, (-e - p.c[j]) / e, (e - p.c[j]) / e, "torque", j));
    }
  }
  for (int r = 0; r < p.bc.size(); ++r) {  // balance: bb x + ba sdd + bc <= 0
    if (p.bc[r] > 0.0) return CannotStandAtRest(r, s);
    const double b_prev = (p.bb[r] * (1.0 - lam) - p.ba[r] / (2.0 * h_)) * inv_t2;
    const double b_next = (p.bb[r] * lam + p.ba[r] / (2.0 * h_)) * inv_t2;
    SM_RETURN_IF_ERROR(add(b_prev, b_next, -kInf, -p.bc[r], "balance", 0));
  }
  if (lam > 0.0 && lam < 1.0) {
    const double bound = SpeedBoundX(p.dq, (p.segment - 1 + lam) * h_);
    if (std::isfinite(bound)) {
      const double yb = bound * t_ref_ * t_ref_;
      add((1.0 - lam) / yb, lam / yb, -kInf, 1.0, "velocity", 0).ok();
    }
  }
  return Status::Ok();
}

}  // namespace sketchmimic
