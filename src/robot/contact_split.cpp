#include "robot/contact_split.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>

namespace sketchmimic {

namespace {

// Lawson and Hanson's non-negative least squares, on the normal equations:
// min x'Gx/2 - c'x with x >= 0 (G = A'A, c = A'b; an active set: a column
// joins the passive set while the gradient pulls it in, and leaves it when a
// step would make it negative). `x` starts as given (feasible, >= 0).
void NonNegativeLeastSquares(const Eigen::MatrixXd& g, const Eigen::VectorXd& c, Eigen::VectorXd& x) {
  const int n = static_cast<int>(g.rows());
  thread_local std::vector<int> cols;
  thread_local Eigen::MatrixXd gp;
  thread_local Eigen::VectorXd cp, z, w;
  z.resize(n);
  const double tol = 1e-14 * std::max(1.0, c.cwiseAbs().maxCoeff());
  for (int outer = 0; outer < 3 * n; ++outer) {
    w.noalias() = c - g * x;
    int best = -1;
    for (int j = 0; j < n; ++j) {
      if (x[j] <= 0.0 && w[j] > tol && (best < 0 || w[j] > w[best])) best = j;
    }
    if (best < 0) return;
    x[best] = std::max(x[best], 0.0);
    std::vector<bool> passive(n);
    for (int j = 0; j < n; ++j) passive[j] = x[j] > 0.0 || j == best;
    for (int inner = 0; inner < 3 * n; ++inner) {
      cols.clear();
      for (int j = 0; j < n; ++j) {
        if (passive[j]) cols.push_back(j);
      }
      const int m = static_cast<int>(cols.size());
      gp.resize(m, m);
      cp.resize(m);
      for (int a = 0; a < m; ++a) {
        cp[a] = c[cols[a]];
        for (int b = 0; b < m; ++b) gp(a, b) = g(cols[a], cols[b]);
      }
      const Eigen::VectorXd zp = gp.ldlt().solve(cp);
      z.setZero();
      bool positive = true;
      for (int a = 0; a < m; ++a) {
        z[cols[a]] = zp[a];
        positive = positive && zp[a] > 0.0;
      }
      if (positive) {
        x = z;
        break;
      }
      double alpha = 1.0;
      for (const int j : cols) {
        if (z[j] <= 0.0) alpha = std::min(alpha, x[j] / (x[j] - z[j]));
      }
      x += alpha * (z - x);
      for (const int j : cols) {
        if (x[j] <= 1e-15) {
          passive[j] = false;
          x[j] = 0.0;
        }
      }
    }
  }
}

// The least-norm non-negative shares with rows * lambda = target: lambda =
// max(0, rows' y) at the KKT point; semi-smooth Newton on y from the
// unbounded solution. False when it does not converge (target outside the
// soles' hull): the caller takes the nearest shares instead.
bool LeastNormShares(const Eigen::Matrix<double, 3, Eigen::Dynamic>& rows, const Eigen::Vector3d& target,
                     Eigen::VectorXd& lambda) {
  const int nc = static_cast<int>(rows.cols());
  Eigen::Vector3d y = (rows * rows.transpose()).ldlt().solve(target);
  const auto residual = [&](const Eigen::Vector3d& at, Eigen::VectorXd& l) {
    l = (rows.transpose() * at).cwiseMax(0.0);
    return (rows * l - target).norm();
  };
  double r = residual(y, lambda);
  for (int it = 0; it < 40 && r > 1e-13; ++it) {
    Eigen::Matrix3d jac = Eigen::Matrix3d::Zero();
    for (int i = 0; i < nc; ++i) {
      if (lambda[i] > 0.0) jac.noalias() += rows.col(i) * rows.col(i).transpose();
    }
    jac.diagonal().array() += 1e-14;
    const Eigen::Vector3d step = jac.ldlt().solve(rows * lambda - target);
    // Backtracking on the residual.
    double t = 1.0;
    Eigen::VectorXd trial(nc);
    double rt = residual(y - step, trial);
    while (rt >= r && t > 1e-6) {
      t *= 0.5;
      rt = residual(y - t * step, trial);
    }
    if (rt >= r) return false;
    y -= t * step;
    lambda = trial;
    r = rt;
  }
  return r <= 1e-10;
}

// The exact question, where the rotation's split falls short: do any forces
// at the sole points, each inside its cone with friction r mu, sum to the
// wrench? Each cone is the inscribed pyramid of kEdges edges on it (inside:
// a yes is a yes), the forces non-negative sums of the edges, found by
// non-negative least squares on the normalised wrench (zero residual: yes).
constexpr int kEdges = 16;

struct ConeFit {
  Eigen::VectorXd weights;  // per point and edge
  double residual = 0.0;    // of the normalised wrench
};

Eigen::Matrix<double, 6, Eigen::Dynamic> EdgeWrenches(const Stance& st, double r) {
  const int nc = static_cast<int>(st.sole.size());
  const double mu = r * st.settings.friction, length = 0.1;  // moments in units of weight x 0.1 m
  Eigen::Matrix<double, 6, Eigen::Dynamic> g(6, nc * kEdges);
  for (int i = 0; i < nc; ++i) {
    const Eigen::Vector3d arm = FloorPoint(st, st.sole[i]) - st.origin;
    for (int k = 0; k < kEdges; ++k) {
      const double th = 2.0 * M_PI * k / kEdges;
      const Eigen::Vector3d edge = st.normal + mu * (std::cos(th) * st.t1 + std::sin(th) * st.t2);
      g.block<3, 1>(0, i * kEdges + k) = edge;
      g.block<3, 1>(3, i * kEdges + k) = arm.cross(edge) / length;
    }
  }
  return g;
}

ConeFit FitCones(const Stance& st, const ContactWrench& w, double r) {
  const Eigen::Matrix<double, 6, Eigen::Dynamic> g = EdgeWrenches(st, r);
  Eigen::Matrix<double, 6, 1> target;
  target << w.force / st.weight, w.moment / (st.weight * 0.1);
  thread_local Eigen::MatrixXd gram;
  thread_local Eigen::VectorXd rhs;
  gram.noalias() = g.transpose() * g;
  rhs.noalias() = g.transpose() * target;
  ConeFit fit;
  fit.weights.setZero(g.cols());
  NonNegativeLeastSquares(gram, rhs, fit.weights);
  fit.residual = (g * fit.weights - target).norm();
  return fit;
}

// The least friction (as a multiple r of mu) any sole forces need for `w`,
// to within 1e-4 of r_high, which is known to be enough; the forces at r = 1
// when that is enough.
double LeastFriction(const Stance& st, const ContactWrench& w, double r_high, ContactSplit& split) {
  constexpr double kFeasible = 1e-9;
  const auto feasible = [&](double r) { return FitCones(st, w, r).residual <= kFeasible; };
  // Any forces need at least the total's friction: sum |t_i| >= |f_t|.
  const double fn = w.force.dot(st.normal);
  double lo = std::min(r_high, std::hypot(w.force.dot(st.t1), w.force.dot(st.t2)) / (st.settings.friction * fn));
  double hi = r_high;
  if (!feasible(hi)) return r_high;
  while (hi - lo > 1e-4 * r_high) {
    const double mid = 0.5 * (lo + hi);
    (feasible(mid) ? hi : lo) = mid;
  }
  if (hi <= 1.0) {
    const ConeFit fit = FitCones(st, w, 1.0);
    const Eigen::Matrix<double, 6, Eigen::Dynamic> g = EdgeWrenches(st, 1.0);
    for (size_t i = 0; i < split.force.size(); ++i) {
      Eigen::Vector3d f = Eigen::Vector3d::Zero();
      for (int k = 0; k < kEdges; ++k) f += fit.weights[i * kEdges + k] * g.block<3, 1>(0, i * kEdges + k);
      split.force[i] = f * st.weight;
      split.share[i] = f.dot(st.normal) * st.weight / w.force.dot(st.normal);
    }
  }
  return hi;
}

Eigen::Vector2d Perp(const Eigen::Vector2d& v) { return {-v.y(), v.x()}; }
double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

}  // namespace

double SplitContactWrench(const Stance& stance, const ContactWrench& w, ContactSplit& split) {
  const int nc = static_cast<int>(stance.sole.size());
  split.share.assign(nc, 0.0);
  split.force.assign(nc, Eigen::Vector3d::Zero());
  split.zmp_gauge = split.friction_use = split.yaw = 0.0;
  const double inf = std::numeric_limits<double>::infinity();
  const double fn = w.force.dot(stance.normal);
  if (!(fn > 0.0) || nc == 0) return split.ratio = inf;
  const Eigen::Vector2d p = Zmp(stance, w);
  for (size_t i = 0; i < stance.edge_normal.size(); ++i) {
    split.zmp_gauge = std::max(split.zmp_gauge, stance.edge_normal[i].dot(p) / stance.edge_offset[i]);
  }
  // The shares: sum 1 and centroid p, least-norm. The unbounded least-norm
  // ones first (they hold while p is well inside), else the bounded ones
  // (LeastNormShares), else, p outside the soles, the nearest non-negative
  // ones (least squares with a small Tikhonov term, 1e-6 of the rows' scale).
  constexpr double kRegularization = 1e-6;
  thread_local Eigen::MatrixXd gram;
  thread_local Eigen::VectorXd rhs, lambda;
  thread_local Eigen::Matrix<double, 3, Eigen::Dynamic> rows;
  rows.resize(3, nc);
  rows.row(0).setOnes();
  for (int i = 0; i < nc; ++i) rows.block<2, 1>(1, i) = stance.sole[i];
  const Eigen::Vector3d target(1.0, p.x(), p.y());
  lambda.noalias() = rows.transpose() * (rows * rows.transpose()).ldlt().solve(target);
  if (!(lambda.minCoeff() >= 0.0) && !LeastNormShares(rows, target, lambda)) {
    gram.noalias() = rows.transpose() * rows;
    gram.diagonal().array() += kRegularization * kRegularization;
    rhs.noalias() = rows.transpose() * target;
    lambda.setZero(nc);
    NonNegativeLeastSquares(gram, rhs, lambda);
  }
  const double total = lambda.sum();
  if (!(total > 0.0)) return split.ratio = inf;
  lambda /= total;
  // The rotation about p that supplies the yaw the proportional shear does not.
  const Eigen::Vector2d ft(w.force.dot(stance.t1) / fn, w.force.dot(stance.t2) / fn);  // per unit normal force
  split.yaw = w.moment.dot(stance.normal) - fn * Cross(p, ft);
  double spread = 0.0;
  for (int i = 0; i < nc; ++i) spread += lambda[i] * (stance.sole[i] - p).squaredNorm();
  const double gamma = spread > 0.0 ? split.yaw / (fn * spread) : 0.0;
  const bool yaw_unheld = !(spread > 0.0) && split.yaw != 0.0;
  const double mu = stance.settings.friction;
  for (int i = 0; i < nc; ++i) {
    split.share[i] = lambda[i];
    const Eigen::Vector2d shear = ft + gamma * Perp(stance.sole[i] - p);
    if (lambda[i] > 1e-9) split.friction_use = std::max(split.friction_use, shear.norm() / mu);
    split.force[i] = lambda[i] * fn * (stance.normal + shear.x() * stance.t1 + shear.y() * stance.t2);
  }
  if (yaw_unheld) split.friction_use = inf;
  // Where the rotation's shear is what binds, and near the cone (below 0.9
  // its bound is good enough: a verdict is never in doubt there), ask the
  // exact question: the least friction any forces need (the forces then
  // those, at mu).
  constexpr double kNearTheCone = 0.9;
  // (With the ZMP well outside its margin the verdict is not in doubt either.)
  if (split.friction_use > std::max(split.zmp_gauge, kNearTheCone) && split.zmp_gauge <= 1.1) {
    const double bound = std::isfinite(split.friction_use) ? split.friction_use / std::cos(M_PI / kEdges) : 10.0;
    split.friction_use = std::max(split.zmp_gauge, LeastFriction(stance, w, bound, split));
  }
  return split.ratio = std::max(split.zmp_gauge, split.friction_use);
}

void AddSoleForces(const Stance& stance, const ContactSplit& split, Eigen::Ref<Eigen::VectorXd> tau) {
  const int nc = std::min(static_cast<int>(split.force.size()), static_cast<int>(stance.contact_dofs.size()));
  for (int c = 0; c < nc; ++c) {
    const Eigen::Vector3d& f = split.force[c];
    for (const int j : stance.contact_dofs[c]) {
      const Eigen::Vector3d& axis = stance.dof_axis[j];
      tau[j] -= stance.dof_prismatic[j] ? axis.dot(f) : axis.dot((stance.points[c] - stance.dof_point[j]).cross(f));
    }
  }
}

}  // namespace sketchmimic
