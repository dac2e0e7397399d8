// Stage 1's clearance term: every checked pair of links (and link and
// obstacle) keeps at least a margin apart at the collision points s_i,
//
//   f_x(P) = w sum_i (1/m) sum_pairs max(0, d_target - d_pair(p(s_i)))^3,
//
// with d_target a little above the margin so the penalty's equilibrium lands
// at or above it; FitPath raises w until the margin holds. Between the points
// a link can still sweep through an obstacle (a whip between two points):
// the dense check after timing finds that and stage 1 re-runs with points there. The gradient is
// analytic (witness points and point Jacobians, CollisionWorld::Gradient);
// the Hessian is Gauss-Newton (6 w gap grad^T grad), banded like f_g's.
// Between evaluations most pairs are far and stay far: at each point a
// reference configuration keeps a lower bound on every pair's distance, and
// a pair is measured again only when the bound minus how far its links can
// have moved since (conservative advancement, ObjectReaches) falls to the
// target (the G1's 400 pairs: GJK was 83 % of stage 1's time). The
// cube makes the term twice continuously differentiable where a pair crosses
// d_target (a square's Hessian jumps there): on the TX90L, whose wrist links
// hover near the target all along a word, Newton needs 118 iterations instead
// of 180, and planar4 over a floor keeps the loops' shape (MSE 9.5e-5 m^2
// against 2.1e-2 with the square, which settled in another arm posture).
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "collision/clearance.hpp"
#include "collision/collision_world.hpp"
#include "core/parallel.hpp"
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
  /// `held` (optional, one per dof): joints stage 1 holds still. A pair
  /// whose links move relative to each other only by held joints (a
  /// humanoid's pelvis and thigh under a hand's stroke, a held foot and the
  /// floor) keeps one distance along every path: it is left out of the term
  /// (a constant) and of its queries.
  CollisionTerm(const RobotModel& model, const CollisionWorld& world, const BSplineBasis& basis,
                std::vector<double> s, double margin, const std::vector<bool>& held = {});

  double weight() const { return weight_; }
  void set_weight(double weight) { weight_ = weight; }
  double margin() const { return margin_; }
  double target() const { return target_; }
  const std::vector<double>& points() const { return colloc_.s; }

  /// f_x at control points cp (ncp x nq); NaN where FK fails.
  double Value(const Eigen::MatrixXd& cp);
  /// Adds df_x/dz (z[a * nq + j] = P(a, j)) to grad and calls
  /// add(a, b, block) (a >= b) with f_x's Gauss-Newton Hessian blocks over
  /// the joints `free` (their rows and columns, in that order).
  template <typename Add>
  bool AddDerivatives(const Eigen::MatrixXd& cp, Eigen::Ref<Eigen::VectorXd> grad, Add&& add,
                      const std::vector<int>& free);
  /// The same over every joint.
  template <typename Add>
  bool AddDerivatives(const Eigen::MatrixXd& cp, Eigen::Ref<Eigen::VectorXd> grad, Add&& add) {
    std::vector<int> all(model_.nq());
    for (int j = 0; j < model_.nq(); ++j) all[j] = j;
    return AddDerivatives(cp, grad, add, all);
  }
  /// The closest pair over the collision points.
  PathClearance Clearance(const Eigen::MatrixXd& cp);


 private:
  using Gradients = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  // Pairs within the target at every point, with their gradients in q; kept
  // for the same control points (a Newton step asks for the gradient and the
  // Hessian at one point: the distances are computed once).
  bool Update(const Eigen::MatrixXd& cp);
  // One thread's workspace.
  struct Slot {
    explicit Slot(const RobotModel& model) : data(model) {}
    RobotData data;
    Eigen::VectorXd q;
    PosedShapes poses;
    std::vector<double> drift;  ///< Per pair: how far it may have moved since the reference.
    Eigen::VectorXd moved;      ///< Per object: the same (MotionBound::Objects).
  };
  // point(i, slot) at every collision point of *points_cp_, after its
  // kinematics in slot.data, on the solver's threads (each point's state is
  // its own); false if FK or a call failed.
  template <typename Point>
  bool ForEachPoint(ParallelLoop& loop, Point&& point);
  ParallelLoop value_loop_, update_loop_, gradient_loop_;  // each decides its own split
  // Pairs within the target at point i, configuration t.q (after FK in t.data).
  void Near(int i, Slot& t, std::vector<PairDistance>* out);

  const RobotModel& model_;
  const CollisionWorld& world_;
  CollocationBasis colloc_;
  double margin_, target_;
  double weight_ = 0.0;
  std::vector<std::unique_ptr<Slot>> slots_;
  const Eigen::MatrixXd* points_cp_ = nullptr;  ///< The control points ForEachPoint evaluates.
  Eigen::MatrixXd cached_cp_;  ///< near_ and gradients_ are at these control points.
  Eigen::MatrixXd valued_cp_;  ///< near_ alone is (Value was last asked here).
  std::vector<std::vector<PairDistance>> near_;  ///< Per point.
  std::vector<Gradients> gradients_;             ///< Per point: one row per entry of near_.
  // Conservative advancement: per pair, how far its links move per |dq_j|;
  // per point, the reference configuration and each pair's distance lower
  // bound there (NaN: no reference yet).
  std::unique_ptr<MotionBound> motion_;  ///< How far pairs can have moved (a pointer: the term is movable).
  std::vector<int> moving_;      ///< Pairs whose distance can change (not held rigid).
  Eigen::MatrixXd reference_q_;  ///< nq x points
  Eigen::MatrixXd lower_;        ///< pairs x points
  // AddDerivatives' workspace, kept between calls.
  Eigen::VectorXd point_gradient_;
  Eigen::RowVectorXd free_gradient_;
  Eigen::MatrixXd point_hessian_;
  std::vector<Eigen::MatrixXd> block_sum_;  ///< Per block (a, a - d), d < 4: at a * 4 + d.
  std::vector<char> block_touched_;
};

template <typename Add>
bool CollisionTerm::AddDerivatives(const Eigen::MatrixXd& cp, Eigen::Ref<Eigen::VectorXd> grad, Add&& add,
                                   const std::vector<int>& free) {
  const int nq = model_.nq(), nf = static_cast<int>(free.size());
  constexpr int kOrder = BSplineBasis::kOrder;
  const double w = weight_ / static_cast<double>(colloc_.s.size());
  Eigen::VectorXd& g = point_gradient_;
  Eigen::MatrixXd& h = point_hessian_;
  g.resize(nq);
  h.resize(nf, nf);
  if (!Update(cp)) return false;
  // Summed per block (a, a - d) first, handed to `add` once each (per entry it costs).
  const int ncp = static_cast<int>(cp.rows());
  std::vector<Eigen::MatrixXd>& blocks = block_sum_;
  std::vector<char>& touched = block_touched_;
  blocks.resize(static_cast<size_t>(ncp) * kOrder);
  touched.assign(blocks.size(), 0);
  for (int i = 0; i < static_cast<int>(colloc_.s.size()); ++i) {
    const std::vector<PairDistance>& near = near_[i];
    if (near.empty()) continue;
    const Gradients& gradients = gradients_[i];
    g.setZero();
    h.setZero();
    for (size_t p = 0; p < near.size(); ++p) {
      const double gap = target_ - near[p].distance;
      g.noalias() -= (3.0 * w * gap * gap) * gradients.row(p).transpose();
      if (nf == nq) {
        h.noalias() += (6.0 * w * gap) * (gradients.row(p).transpose() * gradients.row(p));
      } else {
        free_gradient_ = gradients.row(p)(free);
        h.noalias() += (6.0 * w * gap) * (free_gradient_.transpose() * free_gradient_);
      }
    }
    const BSplineBasis::Values& v = colloc_.values[i];
    for (int ca = 0; ca < kOrder; ++ca) {
      grad.segment((v.first + ca) * nq, nq) += v.value[ca] * g;
      for (int cb = 0; cb <= ca; ++cb) {
        const size_t k = static_cast<size_t>(v.first + ca) * kOrder + (ca - cb);
        if (!touched[k]) blocks[k].setZero(nf, nf);
        touched[k] = 1;
        blocks[k].noalias() += (v.value[ca] * v.value[cb]) * h;
      }
    }
  }
  for (int a = 0; a < ncp; ++a) {
    for (int d = 0; d < kOrder && d <= a; ++d) {
      if (touched[static_cast<size_t>(a) * kOrder + d]) add(a, a - d, blocks[static_cast<size_t>(a) * kOrder + d]);
    }
  }
  return true;
}

}  // namespace sketchmimic
