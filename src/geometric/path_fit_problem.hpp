// Stage 1's problem (geometric/path_fit.hpp): f_g + alpha f_c (+ the
// clearance term) over the control points, for Ipopt (NlpProblem, scaled
// objective) and for the bounded Newton method (BandedObjective, unscaled).
// Internal to path_fit.cpp. Its loops over collocation points run on the
// solver's threads (core/parallel.hpp); each point's contribution is kept and
// added in point order, so a result does not depend on the thread count.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <memory>
#include <utility>
#include <vector>

#include "core/parallel.hpp"
#include "geometric/balance_term.hpp"
#include "geometric/collision_term.hpp"
#include "geometric/initial_path.hpp"
#include "optim/bounded_newton.hpp"
#include "optim/nlp.hpp"
#include "robot/kinematics.hpp"
#include "sketch/parameterization.hpp"
#include "sketch/target.hpp"
#include "spline/bspline.hpp"

namespace sketchmimic {

// Variables z[a * nq + j] = P(a, j).
class PathFitProblem : public NlpProblem, public BandedObjective {
 public:
  PathFitProblem(const RobotModel& model, const std::vector<MimicTarget>& targets, const SketchParameterization& sketch,
                 const BSplineBasis& basis, const Eigen::MatrixXd& initial, double alpha, int collocation,
                 bool exact_hessian)
      : exact_hessian_(exact_hessian), model_(model), data_(model), targets_(targets), basis_(basis), initial_(initial), alpha_(alpha),
        nq_(model.nq()), ncp_(basis.num_control_points()) {
    const std::vector<double> s = UniformParameters(collocation);
    colloc_ = CollocationBasis::Create(basis, s);
    weights_ = TrapezoidWeights(collocation);
    goal_.resize(collocation);
    for (int i = 0; i < collocation; ++i) {
      for (size_t k = 0; k < targets.size(); ++k) goal_[i].push_back(sketch.PositionAt(static_cast<int>(k), s[i]));
    }
    for (size_t k = 0; k < targets.size(); ++k) target_weight_.push_back(sketch.weights()[k]);
    gram_ = basis.SecondDerivativeGram();
    for (int j = 0; j < nq_; ++j) free_.push_back(j);
    BuildHessianStructure();
    jacobian_.resize(3, nq_);
    double f0 = 0.0;
    Eigen::VectorXd z0(num_variables());
    InitialPoint(z0);
    Objective(z0, f0);
    scale_ = 1.0 / std::max(f0, 1e-16);
  }

  int num_variables() const override { return ncp_ * nq_; }
  /// The objective's scale: 1 / (f_g + alpha f_c) at the initial point.
  double scale() const { return scale_; }
  Eigen::VectorXd LowerBounds() const {
    Eigen::VectorXd l(num_variables()), u(num_variables()), gl, gu;
    Bounds(l, u, gl, gu);
    return l;
  }
  Eigen::VectorXd UpperBounds() const {
    Eigen::VectorXd l(num_variables()), u(num_variables()), gl, gu;
    Bounds(l, u, gl, gu);
    return u;
  }
  int num_constraints() const override { return 0; }
  void Bounds(Vec xl, Vec xu, Vec, Vec) const override {
    for (int a = 0; a < ncp_; ++a) {
      for (int j = 0; j < nq_; ++j) {
        const bool held = j < static_cast<int>(held_.size()) && held_[j];
        xl[a * nq_ + j] = held ? initial_(a, j) : model_.limits()[j].lower;
        xu[a * nq_ + j] = held ? initial_(a, j) : model_.limits()[j].upper;
      }
    }
  }
  /// Joints held where the initial control points put them (both bounds
  /// there). Their Hessian rows and columns are left out of the blocks (the
  /// Newton step fixes them; the G1 holds 12 of its 29 joints under the
  /// hands and head).
  void Hold(std::vector<bool> held) {
    held_ = std::move(held);
    free_.clear();
    for (int j = 0; j < nq_; ++j) {
      if (!(j < static_cast<int>(held_.size()) && held_[j])) free_.push_back(j);
    }
  }
  /// The joints not held, in order: the Hessian blocks' rows and columns.
  const std::vector<int>& free_joints() const { return free_; }
  void SetInitialPoint(ConstVec z) {
    ToControlPoints(z);
    initial_ = cp_;
  }
  void InitialPoint(Vec z) const override {
    for (int a = 0; a < ncp_; ++a) z.segment(a * nq_, nq_) = initial_.row(a).transpose();
  }

  /// The clearance term (null: none); not owned.
  void set_collision(CollisionTerm* collision) { collision_ = collision; }
  /// The balance term (null: none); not owned.
  void set_balance(BalanceTerm* balance) { balance_ = balance; }

  /// f_x + f_b at z (0 without those terms).
  double ClearanceValue(ConstVec z) {
    if (!collision_ && !balance_) return 0.0;
    ToControlPoints(z);
    return (collision_ ? collision_->Value(cp_) : 0.0) + (balance_ ? balance_->Value(cp_) : 0.0);
  }

  bool Objective(ConstVec z, double& f) override {
    const auto [fg, fc] = Terms(z);
    f = scale_ * (fg + alpha_ * fc + ClearanceValue(z));
    return std::isfinite(f);
  }

  /// Unscaled f_g and f_c.
  std::pair<double, double> Terms(ConstVec z) {
    ToControlPoints(z);
    const bool ok = ForEachPoint(terms_loop_, [&](int i, Slot& t) {
      colloc_.Evaluate(cp_, i, &t.q);
      if (!ForwardKinematics(model_, t.data, t.q).ok()) return false;
      double e = 0.0;
      for (size_t k = 0; k < targets_.size(); ++k) {
        e += weights_[i] * target_weight_[k] * (PointPosition(model_, t.data, targets_[k].point) - goal_[i][k]).squaredNorm();
      }
      point_value_[i] = e;
      return true;
    });
    if (!ok) return {NAN, NAN};
    double fg = 0.0;
    for (const double e : point_value_) fg += e;
    double fc = 0.0;
    for (int j = 0; j < nq_; ++j) fc += cp_.col(j).dot(gram_ * cp_.col(j));
    return {fg, fc};
  }

  bool Gradient(ConstVec z, Vec grad) override {
    ToControlPoints(z);
    grad.setZero();
    for (int i = 0; i < static_cast<int>(colloc_.s.size()); ++i) {
      const BSplineBasis::Values& v = colloc_.values[i];
      colloc_.Evaluate(cp_, i, &q_);
      if (!ForwardKinematics(model_, data_, q_).ok()) return false;
      g_q_.setZero(nq_);
      for (size_t k = 0; k < targets_.size(); ++k) {
        const Eigen::Vector3d r = PointPosition(model_, data_, targets_[k].point) - goal_[i][k];
        if (!PointJacobian(model_, data_, targets_[k].point, jacobian_).ok()) return false;
        g_q_.noalias() += (2.0 * weights_[i] * target_weight_[k]) * (jacobian_.transpose() * r);
      }
      for (int c = 0; c < BSplineBasis::kOrder; ++c) grad.segment((v.first + c) * nq_, nq_) += v.value[c] * g_q_;
    }
    for (int j = 0; j < nq_; ++j) {
      const Eigen::VectorXd hg = gram_ * cp_.col(j);
      for (int a = 0; a < ncp_; ++a) grad[a * nq_ + j] += 2.0 * alpha_ * hg[a];
    }
    if (collision_ && !collision_->AddDerivatives(cp_, grad, [](int, int, const Eigen::MatrixXd&) {}, free_)) return false;
    if (balance_ && !balance_->AddDerivatives(cp_, grad, [](int, int, const Eigen::MatrixXd&) {}, free_)) return false;
    grad *= scale_;
    return true;
  }

  bool HasHessian() const override { return true; }
  void HessianStructure(std::vector<int>& rows, std::vector<int>& cols) const override {
    rows = hess_rows_;
    cols = hess_cols_;
  }

  // Calls add(a, b, block) for control points a >= b with the nf x nf block of
  // the Hessian of f_g + alpha f_c over the free joints (free_joints(); the
  // held ones' rows and columns are not computed): sum_i w_i W_k N_a N_b
  // (2 J^T J + 2 sum_c r_c d2p_c) (the second term only for the exact
  // Hessian) plus 2 alpha H_ab I.
  // With `gradient`, also sets the (unscaled) gradient from the same
  // kinematics (a Newton step needs both at one point).
  template <typename Add>
  bool AccumulateHessian(ConstVec z, Add&& add, Eigen::VectorXd* gradient = nullptr) {
    ToControlPoints(z);
    if (gradient) gradient->setZero(num_variables());
    const size_t nk = targets_.size();
    linear_z_.resize(0);  // valid again only once every point is recorded
    linear_p_.resize(colloc_.s.size() * nk);
    linear_j_.resize(colloc_.s.size() * nk);
    point_hessian_.resize(colloc_.s.size());
    point_gradient_.resize(colloc_.s.size());
    const int nf = static_cast<int>(free_.size());
    const bool all_free = nf == nq_;
    const bool ok = ForEachPoint(hessian_loop_, [&](int i, Slot& t) {
      colloc_.Evaluate(cp_, i, &t.q);
      if (!ForwardKinematics(model_, t.data, t.q).ok()) return false;
      Eigen::MatrixXd& jtj = point_hessian_[i];
      Eigen::VectorXd& g = point_gradient_[i];
      jtj.setZero(nf, nf);
      g.setZero(nq_);
      for (size_t k = 0; k < nk; ++k) {
        if (!PointJacobian(model_, t.data, targets_[k].point, t.jacobian).ok()) return false;
        const Eigen::Vector3d p = PointPosition(model_, t.data, targets_[k].point);
        linear_p_[i * nk + k] = p;
        linear_j_[i * nk + k] = t.jacobian;
        const double w = 2.0 * weights_[i] * target_weight_[k];
        const Eigen::Vector3d r = p - goal_[i][k];
        g.noalias() += w * (t.jacobian.transpose() * r);
        if (all_free) {
          jtj.noalias() += w * (t.jacobian.transpose() * t.jacobian);
        } else {
          t.free_jacobian = t.jacobian(Eigen::all, free_);
          jtj.noalias() += w * (t.free_jacobian.transpose() * t.free_jacobian);
        }
        if (exact_hessian_) {
          if (!PointHessianContraction(model_, t.data, targets_[k].point, r, t.second).ok()) return false;
          if (all_free) {
            jtj += w * t.second;
          } else {
            jtj += w * t.second(free_, free_);
          }
        }
      }
      return true;
    });
    if (!ok) return false;
    // Summed per pair of control points first (dense, in point order), then
    // handed on once per block: `add` into a band matrix costs per entry.
    block_sum_.resize(static_cast<size_t>(ncp_) * BSplineBasis::kOrder);
    for (Eigen::MatrixXd& b : block_sum_) b.setZero(nf, nf);
    for (int i = 0; i < static_cast<int>(colloc_.s.size()); ++i) {
      const BSplineBasis::Values& v = colloc_.values[i];
      for (int ca = 0; ca < BSplineBasis::kOrder; ++ca) {
        for (int cb = 0; cb <= ca; ++cb) {
          block_sum_[(v.first + ca) * BSplineBasis::kOrder + (ca - cb)].noalias() +=
              (v.value[ca] * v.value[cb]) * point_hessian_[i];
        }
        if (gradient) gradient->segment((v.first + ca) * nq_, nq_) += v.value[ca] * point_gradient_[i];
      }
    }
    for (int a = 0; a < ncp_; ++a) {
      for (int d = 0; d <= std::min(a, BSplineBasis::kOrder - 1); ++d) add(a, a - d, block_sum_[a * BSplineBasis::kOrder + d]);
    }
    if (gradient) {
      for (int j = 0; j < nq_; ++j) {
        const Eigen::VectorXd hg = gram_ * cp_.col(j);
        for (int a = 0; a < ncp_; ++a) (*gradient)[a * nq_ + j] += 2.0 * alpha_ * hg[a];
      }
    }
    linear_z_ = z;
    for (int a = 0; a < ncp_; ++a) {
      for (int b = std::max(0, a - 3); b <= a; ++b) {
        if (gram_(a, b) != 0.0) add(a, b, Eigen::MatrixXd((2.0 * alpha_ * gram_(a, b)) * Eigen::MatrixXd::Identity(nf, nf)));
      }
    }
    if (collision_ || balance_) {
      Eigen::VectorXd unused;
      if (!gradient) unused.setZero(num_variables());
      if (collision_ && !collision_->AddDerivatives(cp_, gradient ? *gradient : unused, add, free_)) return false;
      if (balance_ && !balance_->AddDerivatives(cp_, gradient ? *gradient : unused, add, free_)) return false;
    }
    return true;
  }

  bool HessianValues(ConstVec z, double obj_factor, ConstVec, Vec values) override {
    values.setZero();
    if (!AccumulateHessian(z, [&](int a, int b, const Eigen::MatrixXd& block) { AddBlock(values, a, b, block); })) {
      return false;
    }
    values *= obj_factor * scale_;
    return true;
  }

  // BandedObjective (unscaled).
  int bandwidth() const override { return 4 * nq_ - 1; }
  bool Value(const Eigen::VectorXd& z, double& f) override {
    const auto [fg, fc] = Terms(z);
    f = fg + alpha_ * fc + ClearanceValue(z);
    return std::isfinite(f);
  }
  bool Derivatives(const Eigen::VectorXd& z, Eigen::VectorXd& gradient, BandMatrix& hessian) override {
    return AccumulateHessian(
        z,
        [&](int a, int b, const Eigen::MatrixXd& block) {
          const int nf = static_cast<int>(free_.size());
          for (int i = 0; i < nf; ++i) {
            for (int j = 0; j < nf; ++j) {
              if (a == b && j > i) continue;  // diagonal block: lower triangle only
              hessian.Add(a * nq_ + free_[i], b * nq_ + free_[j], block(i, j));
            }
          }
        },
        &gradient);
  }

  // Uses the positions and Jacobians the last Derivatives call recorded at z
  // (false, no correction, if it was at another point).
  bool StepCorrection(const Eigen::VectorXd& z, const Eigen::VectorXd& step, Eigen::VectorXd& c) override {
    if (linear_z_.size() != z.size() || linear_z_ != z) return false;
    c.setZero(num_variables());
    ToControlPoints(z + step);
    const size_t nk = targets_.size();
    Eigen::MatrixXd dp(ncp_, nq_);
    for (int a = 0; a < ncp_; ++a) dp.row(a) = step.segment(a * nq_, nq_).transpose();
    point_gradient_.resize(colloc_.s.size());
    const bool ok = ForEachPoint(correction_loop_, [&](int i, Slot& t) {
      colloc_.Evaluate(cp_, i, &t.q);
      colloc_.Evaluate(dp, i, &t.dq);
      if (!ForwardKinematics(model_, t.data, t.q).ok()) return false;
      Eigen::VectorXd& g = point_gradient_[i];
      g.setZero(nq_);
      for (size_t k = 0; k < nk; ++k) {
        const Eigen::Matrix3Xd& jacobian = linear_j_[i * nk + k];
        // The part of the residual's change along the step its linearization missed.
        const Eigen::Vector3d e2 =
            PointPosition(model_, t.data, targets_[k].point) - linear_p_[i * nk + k] - jacobian * t.dq;
        g.noalias() += (2.0 * weights_[i] * target_weight_[k]) * (jacobian.transpose() * e2);
      }
      return true;
    });
    if (!ok) return false;
    for (int i = 0; i < static_cast<int>(colloc_.s.size()); ++i) {
      const BSplineBasis::Values& v = colloc_.values[i];
      for (int cc = 0; cc < BSplineBasis::kOrder; ++cc) c.segment((v.first + cc) * nq_, nq_) += v.value[cc] * point_gradient_[i];
    }
    return true;
  }

  Eigen::MatrixXd ControlPoints(ConstVec z) {
    ToControlPoints(z);
    return cp_;
  }

 private:
  // One thread's workspace.
  struct Slot {
    explicit Slot(const RobotModel& model) : data(model), jacobian(3, model.nq()), second(model.nq(), model.nq()) {}
    RobotData data;
    Eigen::VectorXd q, dq;
    Eigen::Matrix3Xd jacobian, free_jacobian;
    Eigen::MatrixXd second;
  };

  // point(i, slot) for every collocation point, on the solver's threads;
  // false if any call was (the others may have run or not).
  template <typename Point>
  bool ForEachPoint(ParallelLoop& loop, Point&& point) {
    const int m = static_cast<int>(colloc_.s.size());
    point_value_.resize(m);
    return ForEachItem(loop, m, slots_, [&] { return std::make_unique<Slot>(model_); }, point);
  }

  ParallelLoop terms_loop_, hessian_loop_, correction_loop_;  // each decides its own split

  void ToControlPoints(ConstVec z) {
    cp_.resize(ncp_, nq_);
    for (int a = 0; a < ncp_; ++a) cp_.row(a) = z.segment(a * nq_, nq_).transpose();
  }

  // Lower triangle: blocks (a, b) with a - 3 <= b <= a; diagonal blocks keep
  // their lower triangle (row-major), off-diagonal blocks are full (row-major).
  void BuildHessianStructure() {
    block_start_.assign(ncp_, std::vector<int>(4, -1));
    for (int a = 0; a < ncp_; ++a) {
      for (int d = std::min(3, a); d >= 0; --d) {
        const int b = a - d;
        block_start_[a][d] = static_cast<int>(hess_rows_.size());
        for (int i = 0; i < nq_; ++i) {
          for (int j = 0; j < (d == 0 ? i + 1 : nq_); ++j) {
            hess_rows_.push_back(a * nq_ + i);
            hess_cols_.push_back(b * nq_ + j);
          }
        }
      }
    }
  }

  // Adds the symmetric block (over the free joints) for control points a >= b
  // (only the lower part for a == b) into the nq x nq structure.
  void AddBlock(Vec values, int a, int b, const Eigen::MatrixXd& block) const {
    const int base = block_start_[a][a - b];
    const int nf = static_cast<int>(free_.size());
    for (int fi = 0; fi < nf; ++fi) {
      const int i = free_[fi];
      for (int fj = 0; fj < (a == b ? fi + 1 : nf); ++fj) {
        const int j = free_[fj];
        values[base + (a == b ? i * (i + 1) / 2 + j : i * nq_ + j)] += block(fi, fj);
      }
    }
  }

  bool exact_hessian_;
  const RobotModel& model_;
  RobotData data_;
  const std::vector<MimicTarget>& targets_;
  const BSplineBasis& basis_;
  Eigen::MatrixXd initial_;
  double alpha_;
  int nq_, ncp_;
  CollocationBasis colloc_;
  std::vector<double> weights_;
  std::vector<std::vector<Eigen::Vector3d>> goal_;
  std::vector<double> target_weight_;
  Eigen::MatrixXd gram_;
  std::vector<int> hess_rows_, hess_cols_;
  std::vector<std::vector<int>> block_start_;
  Eigen::MatrixXd cp_;
  Eigen::VectorXd q_, g_q_;  // the serial Gradient (Ipopt's)
  Eigen::Matrix3Xd jacobian_;
  std::vector<std::unique_ptr<Slot>> slots_;
  // Per collocation point: its share of f_g, of the gradient and of the
  // Hessian in q (added in point order after the parallel loop).
  std::vector<double> point_value_;
  std::vector<Eigen::VectorXd> point_gradient_;
  std::vector<Eigen::MatrixXd> point_hessian_;
  std::vector<Eigen::MatrixXd> block_sum_;  ///< Per block (a, a - d), d < 4: at a * 4 + d.
  double scale_ = 1.0;
  CollisionTerm* collision_ = nullptr;
  BalanceTerm* balance_ = nullptr;
  std::vector<bool> held_;
  std::vector<int> free_;  ///< Joints not held, in order.
  // Recorded by AccumulateHessian for StepCorrection: per collocation point
  // and target, the point's position and Jacobian at linear_z_.
  Eigen::VectorXd linear_z_;
  std::vector<Eigen::Vector3d> linear_p_;
  std::vector<Eigen::Matrix3Xd> linear_j_;
};

}  // namespace sketchmimic
