// Stage 1's balance term for a standing robot (issue 29, item 2): the
// resting centre of mass c(q) stays over the feet, inside the support
// polygon shrunk by the stance's margin, at the balance points s_i:
//
//   f_b(P) = w sum_i (1/m) sum_edges max(0, e_k . c_floor(p(s_i)) - (d_k - inset))^3,
//
// c_floor the centre of mass on the floor from the polygon's origin O, e_k . x
// <= d_k the shrunk polygon's edges (robot/stance.hpp) and `inset` a few mm
// so that the penalty's equilibrium lands inside. FitPath raises w tenfold
// until every point keeps the centre of mass inside, as it raises the
// clearance term's. A path that leans the robot off its feet is then bent
// back (the swing's other joints take the weight over the feet) instead of
// being refused by stage 2 ("cannot stand ... even at rest"). The gradient
// is analytic (the centre of mass's Jacobian), the Hessian Gauss-Newton
// (6 w g a a^T per active edge), banded like f_g's. A point whose centre of
// mass was far inside and whose joints have moved little since is not
// computed again (a bound on how far the centre of mass can have moved).
#pragma once

#include <Eigen/Core>
#include <limits>
#include <vector>

#include "robot/robot_data.hpp"
#include "robot/robot_model.hpp"
#include "robot/stance.hpp"
#include "spline/bspline.hpp"

namespace sketchmimic {

/// Where the resting centre of mass comes nearest the shrunk polygon's edge.
struct PathBalance {
  double margin = std::numeric_limits<double>::infinity();  ///< Smallest ShrunkMargin (m; < 0 outside).
  double s = 0.0;                                           ///< Where.
};

class BalanceTerm {
 public:
  /// The model must stand (model.stance()).
  BalanceTerm(const RobotModel& model, const BSplineBasis& basis, std::vector<double> s);

  double weight() const { return weight_; }
  void set_weight(double weight) { weight_ = weight; }
  const std::vector<double>& points() const { return colloc_.s; }
  /// How far inside the shrunk polygon the penalty aims (m).
  static constexpr double kInset = 0.003;

  /// f_b at control points cp (ncp x nq); NaN where FK fails.
  double Value(const Eigen::MatrixXd& cp);
  /// Adds df_b/dz (z[a * nq + j] = P(a, j)) to grad and calls add(a, b,
  /// block) (a >= b) with f_b's Gauss-Newton Hessian blocks over the joints
  /// `free` (their rows and columns, in that order).
  template <typename Add>
  bool AddDerivatives(const Eigen::MatrixXd& cp, Eigen::Ref<Eigen::VectorXd> grad, Add&& add,
                      const std::vector<int>& free);
  /// The resting centre of mass's smallest margin over the points.
  PathBalance Balance(const Eigen::MatrixXd& cp);

 private:
  // The edges the centre of mass is past (less the inset) at every point,
  // with their gradients in q; kept for the same control points.
  bool Update(const Eigen::MatrixXd& cp);

  const RobotModel& model_;
  const Stance& stance_;
  CollocationBasis colloc_;
  double weight_ = 0.0;
  RobotData data_;
  Eigen::VectorXd q_;
  Eigen::Matrix3Xd com_jacobian_;
  Eigen::MatrixXd cached_cp_;
  struct Active {
    int point = 0;
    double gap = 0.0;         ///< e_k . c_floor - (d_k - inset) > 0.
    Eigen::RowVectorXd grad;  ///< Its gradient in q (1 x nq).
  };
  std::vector<Active> active_;
  std::vector<double> margin_;  ///< Per point: ShrunkMargin of the centre of mass (a lower bound where skipped).
  // Conservative advancement, as the clearance term's: per dof a bound on
  // how far the centre of mass moves per unit of it, and per point the
  // configuration and margin last computed (NaN: none yet).
  Eigen::VectorXd column_bound_;
  Eigen::MatrixXd reference_q_;
  std::vector<double> reference_margin_;
  // AddDerivatives' workspace.
  Eigen::RowVectorXd free_gradient_;
  std::vector<Eigen::MatrixXd> block_sum_;
  std::vector<char> block_touched_;
};

template <typename Add>
bool BalanceTerm::AddDerivatives(const Eigen::MatrixXd& cp, Eigen::Ref<Eigen::VectorXd> grad, Add&& add,
                                 const std::vector<int>& free) {
  const int nq = model_.nq(), nf = static_cast<int>(free.size());
  constexpr int kOrder = BSplineBasis::kOrder;
  if (!Update(cp)) return false;
  const double w = weight_ / static_cast<double>(colloc_.s.size());
  const int ncp = static_cast<int>(cp.rows());
  block_sum_.resize(static_cast<size_t>(ncp) * kOrder);
  block_touched_.assign(block_sum_.size(), 0);
  for (const Active& a : active_) {
    const BSplineBasis::Values& v = colloc_.values[a.point];
    free_gradient_ = a.grad(free);
    const Eigen::MatrixXd h = (6.0 * w * a.gap) * (free_gradient_.transpose() * free_gradient_);
    const Eigen::VectorXd g = (3.0 * w * a.gap * a.gap) * a.grad.transpose();
    for (int ca = 0; ca < kOrder; ++ca) {
      grad.segment((v.first + ca) * nq, nq) += v.value[ca] * g;
      for (int cb = 0; cb <= ca; ++cb) {
        const size_t k = static_cast<size_t>(v.first + ca) * kOrder + (ca - cb);
        if (!block_touched_[k]) block_sum_[k].setZero(nf, nf);
        block_touched_[k] = 1;
        block_sum_[k].noalias() += (v.value[ca] * v.value[cb]) * h;
      }
    }
  }
  for (int a = 0; a < ncp; ++a) {
    for (int d = 0; d < kOrder && d <= a; ++d) {
      if (block_touched_[static_cast<size_t>(a) * kOrder + d]) add(a, a - d, block_sum_[static_cast<size_t>(a) * kOrder + d]);
    }
  }
  return true;
}

}  // namespace sketchmimic
