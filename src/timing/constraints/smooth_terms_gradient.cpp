// How the jerk-limited terms move with the path (SmoothTerms::
// WeightedTermPathGradient): the partial derivative of a weighted sum of the
// terms in the control points, with the timing's parameters held. With a
// solve's multipliers as the weights it is the envelope theorem's gradient of
// the optimal time scaling's objective (solve/time_aware.hpp).
#include <algorithm>
#include <cmath>

#include "robot/dynamics.hpp"
#include "timing/constraints/smooth_terms.hpp"

namespace sketchmimic {

Status SmoothTerms::RunBuild(BuildKind kind, const Point& p) {
  Build b;
  b.kind = kind;
  b.point = p;
  b.first = static_cast<int>(terms_.size());
  Status s = Status::Ok();
  switch (kind) {
    case BuildKind::kVelocity: AddVelocityTerm(p); break;
    case BuildKind::kLimits: s = BuildTerms(p, false); break;
    case BuildKind::kJerk: s = BuildTerms(p, true); break;
  }
  b.count = static_cast<int>(terms_.size()) - b.first;
  if (b.count > 0) builds_.push_back(std::move(b));
  return s;
}

Status SmoothTerms::Rebuild(BuildKind kind, const Point& p, std::vector<Term>& out) {
  out.clear();
  sink_ = &out;
  Status s = Status::Ok();
  switch (kind) {
    case BuildKind::kVelocity: AddVelocityTerm(p); break;
    case BuildKind::kLimits: s = BuildTerms(p, false); break;
    case BuildKind::kJerk: s = BuildTerms(p, true); break;
  }
  sink_ = nullptr;
  return s;
}

double SmoothTerms::WeightedBuildValue(const Build& b, const Point& p, const Eigen::VectorXd& v,
                                       const std::vector<double>& w) {
  std::vector<Term> terms;
  if (!Rebuild(b.kind, p, terms).ok() || static_cast<int>(terms.size()) != b.count) return std::nan("");
  double sum = 0.0;
  for (int i = 0; i < b.count; ++i) {
    const double wi = w[b.first + i];
    if (wi != 0.0) sum += wi * Value(terms[i], v);
  }
  return sum;
}

namespace {

// Central-difference step for a value of this size.
double Step(double x) { return 1e-6 * std::max(1.0, std::abs(x)); }

}  // namespace

Expected<Eigen::MatrixXd> SmoothTerms::WeightedTermPathGradient(const Eigen::VectorXd& v,
                                                                const Eigen::VectorXd& w, double drop) {
  const int n = model_->nq();
  std::vector<double> weight(terms_.size(), 0.0);
  double largest = 0.0;
  for (size_t i = 0; i < active_.size() && static_cast<Eigen::Index>(i) < w.size(); ++i) {
    weight[active_[i]] = w[i];
    largest = std::max(largest, std::abs(w[i]));
  }
  for (double& x : weight) {
    if (std::abs(x) < drop * largest) x = 0.0;
  }
  Eigen::MatrixXd grad = Eigen::MatrixXd::Zero(path_.basis.num_control_points(), n);
  RobotData data(*model_);
  Eigen::VectorXd a(n), b(n), c(n);
  for (const Build& build : builds_) {
    bool any = false;
    for (int i = 0; i < build.count && !any; ++i) any = weight[build.first + i] != 0.0;
    if (!any) continue;
    // d/d(q', q'', q''', a, b, c) at this point, holding v.
    Point p = build.point;
    Eigen::VectorXd* data_of[6] = {&p.dq, &p.ddq, &p.dddq, &p.a, &p.b, &p.c};
    Eigen::MatrixXd g = Eigen::MatrixXd::Zero(n, 6);
    const bool dynamic = build.kind == BuildKind::kLimits && torque_;
    for (int d = 0; d < 6; ++d) {
      if (d >= 3 && !dynamic) break;
      for (int j = 0; j < n; ++j) {
        double& x = (*data_of[d])[j];
        const double x0 = x, h = Step(x0);
        x = x0 + h;
        const double up = WeightedBuildValue(build, p, v, weight);
        x = x0 - h;
        const double down = WeightedBuildValue(build, p, v, weight);
        x = x0;
        if (std::isfinite(up) && std::isfinite(down)) {
          g(j, d) = (up - down) / (2.0 * h);
          continue;
        }
        // A term appears or goes at this point (a joint at rest, where the
        // velocity bound has no term for it): a one-sided difference.
        const double here = WeightedBuildValue(build, p, v, weight);
        if (std::isfinite(up) && std::isfinite(here)) g(j, d) = (up - here) / h;
        else if (std::isfinite(down) && std::isfinite(here)) g(j, d) = (here - down) / h;
        else return Status(StatusCode::kNotConverged, "a limit term changed its form under a small path change");
      }
    }
    Eigen::MatrixXd dpath = g.leftCols(3);  // columns: q', q'', q''' (q added below)
    Eigen::VectorXd dq0 = Eigen::VectorXd::Zero(n);
    if (dynamic && (g.col(3).any() || g.col(4).any() || g.col(5).any())) {
      // a, b, c depend on q, q', q'': chain them through PathDynamics.
      const auto psi = [&](const Eigen::VectorXd& q, const Eigen::VectorXd& dq, const Eigen::VectorXd& ddq,
                           double& out) -> Status {
        SM_RETURN_IF_ERROR(PathDynamics(*model_, data, q, dq, ddq, a, b, c));
        out = g.col(3).dot(a) + g.col(4).dot(b) + g.col(5).dot(c);
        return Status::Ok();
      };
      Eigen::VectorXd* path_of[3] = {&p.q, &p.dq, &p.ddq};
      for (int d = 0; d < 3; ++d) {
        for (int j = 0; j < n; ++j) {
          double& x = (*path_of[d])[j];
          const double x0 = x, h = Step(x0);
          double up = 0.0, down = 0.0;
          x = x0 + h;
          SM_RETURN_IF_ERROR(psi(p.q, p.dq, p.ddq, up));
          x = x0 - h;
          SM_RETURN_IF_ERROR(psi(p.q, p.dq, p.ddq, down));
          x = x0;
          const double dpsi = (up - down) / (2.0 * h);
          if (d == 0) dq0[j] += dpsi;
          else dpath(j, d - 1) += dpsi;
        }
      }
    }
    // To the control points: q^(r)(s) = sum_i N_i^(r)(s) P_i.
    const double s = ParamOf(build.point.segment, build.point.lambda);
    const BSplineBasis::Values basis = path_.basis.Evaluate(s);
    for (int i = 0; i < BSplineBasis::kOrder; ++i) {
      grad.row(basis.first + i) += (basis.value[i] * dq0 + basis.d1[i] * dpath.col(0) + basis.d2[i] * dpath.col(1) +
                                    basis.d3[i] * dpath.col(2))
                                       .transpose();
    }
  }
  return grad;
}

}  // namespace sketchmimic
