// Stage 1's clearance term: every checked pair of links (and link and
// obstacle) keeps at least a margin apart at the collision points s_i,
//
//   f_x(P) = w sum_i (1/m) sum_pairs max(0, d_target - d_pair(p(s_i)))^2,
//
// with d_target a little above the margin so the penalty's equilibrium lands
// at or above it; FitPath raises w until the margin holds. The gradient is
// analytic (witness points and point Jacobians, CollisionWorld::Gradient);
// the Hessian is Gauss-Newton (2 w grad^T grad), banded like f_g's.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "collision/collision_world.hpp"
#include "robot/robot_data.hpp"
#include "spline/bspline.hpp"

namespace sketchmimic {

/// The closest approach of a path at its collision points.
struct PathClearance {
  double distance = 0.0;   ///< Smallest signed distance (m); +inf with no pairs.
  double s = 0.0;          ///< Where.
  int pair = -1;           ///< Which pair (CollisionWorld::PairName).
};

class CollisionTerm {
 public:
  CollisionTerm(const RobotModel& model, const CollisionWorld& world, const BSplineBasis& basis,
                std::vector<double> s, double margin);

  double weight() const { return weight_; }
  void set_weight(double weight) { weight_ = weight; }
  double margin() const { return margin_; }
  double target() const { return target_; }
  const std::vector<double>& points() const { return colloc_.s; }

  /// f_x at control points cp (ncp x nq); NaN where FK fails.
  double Value(const Eigen::MatrixXd& cp);
  /// Adds df_x/dz (z[a * nq + j] = P(a, j)) to grad and calls
  /// add(a, b, block) (a >= b) with f_x's Gauss-Newton Hessian blocks.
  template <typename Add>
  bool AddDerivatives(const Eigen::MatrixXd& cp, Eigen::Ref<Eigen::VectorXd> grad, Add&& add);
  /// The closest pair over the collision points.
  PathClearance Clearance(const Eigen::MatrixXd& cp);

 private:
  // Pairs within the target at point i (FK done), with their gradients in q.
  bool Active(const Eigen::MatrixXd& cp, int i);

  const RobotModel& model_;
  const CollisionWorld& world_;
  RobotData data_;
  CollocationBasis colloc_;
  double margin_, target_;
  double weight_ = 0.0;
  Eigen::VectorXd q_;
  std::vector<PairDistance> near_;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> gradients_;  ///< One row per entry of near_.
};

template <typename Add>
bool CollisionTerm::AddDerivatives(const Eigen::MatrixXd& cp, Eigen::Ref<Eigen::VectorXd> grad, Add&& add) {
  const int nq = model_.nq();
  const double w = weight_ / static_cast<double>(colloc_.s.size());
  Eigen::VectorXd g(nq);
  Eigen::MatrixXd h(nq, nq);
  for (int i = 0; i < static_cast<int>(colloc_.s.size()); ++i) {
    if (!Active(cp, i)) return false;
    if (near_.empty()) continue;
    g.setZero();
    h.setZero();
    for (size_t p = 0; p < near_.size(); ++p) {
      const double gap = target_ - near_[p].distance;
      g.noalias() -= (2.0 * w * gap) * gradients_.row(p).transpose();
      h.noalias() += (2.0 * w) * (gradients_.row(p).transpose() * gradients_.row(p));
    }
    const BSplineBasis::Values& v = colloc_.values[i];
    for (int ca = 0; ca < BSplineBasis::kOrder; ++ca) {
      grad.segment((v.first + ca) * nq, nq) += v.value[ca] * g;
      for (int cb = 0; cb <= ca; ++cb) add(v.first + ca, v.first + cb, Eigen::MatrixXd((v.value[ca] * v.value[cb]) * h));
    }
  }
  return true;
}

}  // namespace sketchmimic
