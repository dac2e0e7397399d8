#include "geometric/path_fit.hpp"

#include <chrono>
#include <algorithm>
#include <cmath>

#include "core/guard.hpp"
#include "optim/bounded_newton.hpp"
#include "geometric/collision_term.hpp"
#include "geometric/initial_path.hpp"
#include "geometric/resolution.hpp"
#include "ik/ik.hpp"
#include "optim/nlp.hpp"

namespace sketchmimic {

namespace {

double Ms(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - since).count();
}

// The stage-1 problem, for Ipopt (NlpProblem, scaled objective) and for the
// bounded Newton method (BandedObjective). Variables z[a * nq + j] = P(a, j).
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
  /// Joints held where the initial control points put them (both bounds there).
  void Hold(std::vector<bool> held) { held_ = std::move(held); }
  void SetInitialPoint(ConstVec z) {
    ToControlPoints(z);
    initial_ = cp_;
  }
  void InitialPoint(Vec z) const override {
    for (int a = 0; a < ncp_; ++a) z.segment(a * nq_, nq_) = initial_.row(a).transpose();
  }

  /// The clearance term (null: none); not owned.
  void set_collision(CollisionTerm* collision) { collision_ = collision; }

  /// f_x at z (0 without a clearance term).
  double ClearanceValue(ConstVec z) {
    if (!collision_) return 0.0;
    ToControlPoints(z);
    return collision_->Value(cp_);
  }

  bool Objective(ConstVec z, double& f) override {
    const auto [fg, fc] = Terms(z);
    f = scale_ * (fg + alpha_ * fc + ClearanceValue(z));
    return std::isfinite(f);
  }

  /// Unscaled f_g and f_c.
  std::pair<double, double> Terms(ConstVec z) {
    ToControlPoints(z);
    double fg = 0.0;
    for (int i = 0; i < static_cast<int>(colloc_.s.size()); ++i) {
      colloc_.Evaluate(cp_, i, &q_);
      if (!ForwardKinematics(model_, data_, q_).ok()) return {NAN, NAN};
      for (size_t k = 0; k < targets_.size(); ++k) {
        fg += weights_[i] * target_weight_[k] * (PointPosition(model_, data_, targets_[k].point) - goal_[i][k]).squaredNorm();
      }
    }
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
    if (collision_ && !collision_->AddDerivatives(cp_, grad, [](int, int, const Eigen::MatrixXd&) {})) return false;
    grad *= scale_;
    return true;
  }

  bool HasHessian() const override { return true; }
  void HessianStructure(std::vector<int>& rows, std::vector<int>& cols) const override {
    rows = hess_rows_;
    cols = hess_cols_;
  }

  // Calls add(a, b, block) for control points a >= b with the nq x nq block of
  // the Hessian of f_g + alpha f_c: sum_i w_i W_k N_a N_b (2 J^T J + 2 sum_c r_c
  // d2p_c) (the second term only for the exact Hessian) plus 2 alpha H_ab I.
  // With `gradient`, also sets the (unscaled) gradient from the same
  // kinematics (a Newton step needs both at one point).
  template <typename Add>
  bool AccumulateHessian(ConstVec z, Add&& add, Eigen::VectorXd* gradient = nullptr) {
    ToControlPoints(z);
    if (gradient) gradient->setZero(num_variables());
    Eigen::MatrixXd jtj(nq_, nq_), second(nq_, nq_);
    const size_t nk = targets_.size();
    linear_z_.resize(0);  // valid again only once every point is recorded
    linear_p_.resize(colloc_.s.size() * nk);
    linear_j_.resize(colloc_.s.size() * nk);
    for (int i = 0; i < static_cast<int>(colloc_.s.size()); ++i) {
      const BSplineBasis::Values& v = colloc_.values[i];
      colloc_.Evaluate(cp_, i, &q_);
      if (!ForwardKinematics(model_, data_, q_).ok()) return false;
      jtj.setZero();
      g_q_.setZero(nq_);
      for (size_t k = 0; k < targets_.size(); ++k) {
        if (!PointJacobian(model_, data_, targets_[k].point, jacobian_).ok()) return false;
        const Eigen::Vector3d p = PointPosition(model_, data_, targets_[k].point);
        linear_p_[i * nk + k] = p;
        linear_j_[i * nk + k] = jacobian_;
        const double w = 2.0 * weights_[i] * target_weight_[k];
        const Eigen::Vector3d r = p - goal_[i][k];
        jtj.noalias() += w * (jacobian_.transpose() * jacobian_);
        if (gradient) g_q_.noalias() += w * (jacobian_.transpose() * r);
        if (exact_hessian_) {
          if (!PointHessianContraction(model_, data_, targets_[k].point, r, second).ok()) return false;
          jtj += w * second;
        }
      }
      for (int ca = 0; ca < BSplineBasis::kOrder; ++ca) {
        for (int cb = 0; cb <= ca; ++cb) add(v.first + ca, v.first + cb, (v.value[ca] * v.value[cb]) * jtj);
        if (gradient) gradient->segment((v.first + ca) * nq_, nq_) += v.value[ca] * g_q_;
      }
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
        if (gram_(a, b) != 0.0) add(a, b, Eigen::MatrixXd((2.0 * alpha_ * gram_(a, b)) * Eigen::MatrixXd::Identity(nq_, nq_)));
      }
    }
    if (collision_) {
      Eigen::VectorXd unused;
      if (!gradient) unused.setZero(num_variables());
      if (!collision_->AddDerivatives(cp_, gradient ? *gradient : unused, add)) return false;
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
          for (int i = 0; i < nq_; ++i) {
            for (int j = 0; j < nq_; ++j) {
              if (a == b && j > i) continue;  // diagonal block: lower triangle only
              hessian.Add(a * nq_ + i, b * nq_ + j, block(i, j));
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
    Eigen::VectorXd dq;
    for (int i = 0; i < static_cast<int>(colloc_.s.size()); ++i) {
      const BSplineBasis::Values& v = colloc_.values[i];
      colloc_.Evaluate(cp_, i, &q_);
      colloc_.Evaluate(dp, i, &dq);
      if (!ForwardKinematics(model_, data_, q_).ok()) return false;
      g_q_.setZero(nq_);
      for (size_t k = 0; k < nk; ++k) {
        const Eigen::Matrix3Xd& jacobian = linear_j_[i * nk + k];
        // The part of the residual's change along the step its linearization missed.
        const Eigen::Vector3d e2 = PointPosition(model_, data_, targets_[k].point) - linear_p_[i * nk + k] - jacobian * dq;
        g_q_.noalias() += (2.0 * weights_[i] * target_weight_[k]) * (jacobian.transpose() * e2);
      }
      for (int cc = 0; cc < BSplineBasis::kOrder; ++cc) c.segment((v.first + cc) * nq_, nq_) += v.value[cc] * g_q_;
    }
    return true;
  }

  Eigen::MatrixXd ControlPoints(ConstVec z) {
    ToControlPoints(z);
    return cp_;
  }

 private:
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

  // Adds the symmetric block for control points a >= b (only the lower part for a == b).
  void AddBlock(Vec values, int a, int b, const Eigen::MatrixXd& block) const {
    const int base = block_start_[a][a - b];
    if (a == b) {
      int idx = base;
      for (int i = 0; i < nq_; ++i) {
        for (int j = 0; j <= i; ++j) values[idx++] += block(i, j);
      }
    } else {
      int idx = base;
      for (int i = 0; i < nq_; ++i) {
        for (int j = 0; j < nq_; ++j) values[idx++] += block(i, j);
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
  Eigen::VectorXd q_, g_q_;
  Eigen::Matrix3Xd jacobian_;
  double scale_ = 1.0;
  CollisionTerm* collision_ = nullptr;
  std::vector<bool> held_;
  // Recorded by AccumulateHessian for StepCorrection: per collocation point
  // and target, the point's position and Jacobian at linear_z_.
  Eigen::VectorXd linear_z_;
  std::vector<Eigen::Vector3d> linear_p_;
  std::vector<Eigen::Matrix3Xd> linear_j_;
};

// The targets against the robot and the parameterization (target k follows sketch k).
Status CheckFitInputs(const RobotModel& model, const std::vector<MimicTarget>& targets,
                      const SketchParameterization& sketch) {
  SM_RETURN_IF_ERROR(CheckHasJoints(model));
  SM_RETURN_IF_ERROR(ValidateTargets(model, targets));
  if (static_cast<int>(targets.size()) != sketch.num_sketches()) return InvalidInput("one sketch per target is needed");
  return Status::Ok();
}

}  // namespace

Expected<PathFitEvaluation> EvaluatePathFit(const RobotModel& model, const std::vector<MimicTarget>& targets,
                                            const SketchParameterization& sketch, const JointPath& path, double alpha,
                                            int collocation_points, HessianMode hessian) {
  SM_RETURN_IF_ERROR(CheckFitInputs(model, targets, sketch));
  if (path.nq() != model.nq()) return InvalidInput("path and robot differ in joints");
  PathFitProblem problem(model, targets, sketch, path.basis, path.control_points, alpha, collocation_points,
                         hessian == HessianMode::kExact);
  Eigen::VectorXd z(problem.num_variables());
  problem.InitialPoint(z);
  PathFitEvaluation out;
  if (!problem.Value(z, out.objective)) return InvalidInput("objective cannot be evaluated");
  BandMatrix band(problem.num_variables(), problem.bandwidth());
  if (!problem.Derivatives(z, out.gradient, band)) return InvalidInput("derivatives cannot be evaluated");
  const int n = problem.num_variables();
  out.hessian.resize(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) out.hessian(i, j) = band.Get(i, j);
  }
  return out;
}

Eigen::VectorXd FlattenControlPoints(const Eigen::MatrixXd& control_points) {
  const Eigen::MatrixXd t = control_points.transpose();  // z[a * nq + j] = P(a, j)
  return Eigen::Map<const Eigen::VectorXd>(t.data(), t.size());
}

Eigen::MatrixXd UnflattenControlPoints(const Eigen::Ref<const Eigen::VectorXd>& z, int num_control_points, int nq) {
  Eigen::MatrixXd cp(num_control_points, nq);
  for (int a = 0; a < num_control_points; ++a) cp.row(a) = z.segment(a * nq, nq).transpose();
  return cp;
}

const char* PathFitStatusName(PathFitStatus status) {
  switch (status) {
    case PathFitStatus::kConverged: return "converged";
    case PathFitStatus::kIterationLimit: return "iteration_limit";
  }
  return "unknown";
}

Status ValidateGeometricOptions(const GeometricOptions& options) {
  if (options.control_points != kAutomaticControlPoints && options.control_points < BSplineBasis::kOrder) {
    return InvalidInput("at least 4 control points are needed (0: automatic), got " +
                        std::to_string(options.control_points));
  }
  if (options.control_points > kMaxControlPoints) {
    return InvalidInput("at most " + std::to_string(kMaxControlPoints) + " control points are supported, got " +
                        std::to_string(options.control_points));
  }
  if (options.max_iterations < 1) {
    return InvalidInput("max_iterations must be >= 1, got " + std::to_string(options.max_iterations));
  }
  if (options.collocation_points < 0 || options.collocation_points > 100000) {
    return InvalidInput("collocation points must be 0 (automatic) or at most 100000, got " +
                        std::to_string(options.collocation_points));
  }
  if (!std::isfinite(options.alpha) || options.alpha < 0.0) {
    return InvalidInput("alpha must be a finite number >= 0, got " + std::to_string(options.alpha));
  }
  return Status::Ok();
}

namespace {

// The minimizer z of the problem by the banded bounded Newton method.
Expected<Eigen::VectorXd> SolveByNewton(PathFitProblem& problem, const GeometricOptions& options,
                                        GeometricResult& result, const ProgressCallback& progress,
                                        const StopToken& stop) {
  const auto ts = std::chrono::steady_clock::now();
  Eigen::VectorXd z0(problem.num_variables());
  problem.InitialPoint(z0);
  BoundedNewtonOptions bn;
  bn.max_iterations = options.max_iterations;
  bn.gradient_tolerance = options.tolerance;
  bn.reference_gradient = options.reference_gradient * problem.scale();
  const BoundedNewtonResult solved = SolveBoundedNewton(problem, z0, problem.LowerBounds(), problem.UpperBounds(), bn,
                                                        SolveStage::kGeometric, progress, stop);
  result.solve_ms = Ms(ts);
  result.iterations = solved.iterations;
  result.reference_gradient =
      options.reference_gradient > 0.0 ? options.reference_gradient : solved.first_gradient / problem.scale();
  result.status = solved.status == BoundedNewtonStatus::kConverged ? PathFitStatus::kConverged
                                                                    : PathFitStatus::kIterationLimit;
  if (solved.status == BoundedNewtonStatus::kCancelled) return Status(StatusCode::kCancelled, "solve cancelled");
  if (solved.status == BoundedNewtonStatus::kEvaluationError || !solved.z.allFinite()) {
    return Status(StatusCode::kNotConverged, "path fitting failed (evaluation error)");
  }
  return solved.z;
}

// The same through Ipopt (the cross-check, or L-BFGS).
Expected<Eigen::VectorXd> SolveByIpopt(PathFitProblem& problem, const GeometricOptions& options,
                                       GeometricResult& result, const ProgressCallback& progress,
                                       const StopToken& stop) {
  NlpOptions nlp;
  nlp.max_iterations = options.max_iterations;
  nlp.tolerance = options.tolerance;
  nlp.acceptable_tolerance = 1e-6;
  nlp.use_exact_hessian = options.hessian != HessianMode::kLimitedMemory;
  const NlpResult solved = SolveNlp(problem, nlp, nullptr, SolveStage::kGeometric, progress, stop);
  result.solve_ms = solved.solve_ms;
  result.iterations = solved.iterations;
  result.status = solved.status == NlpStatus::kIterationLimit ? PathFitStatus::kIterationLimit
                                                               : PathFitStatus::kConverged;
  if (solved.status == NlpStatus::kCancelled) return Status(StatusCode::kCancelled, "solve cancelled");
  if (solved.status == NlpStatus::kNumericalFailure || solved.status == NlpStatus::kInfeasible ||
      !solved.point.x.allFinite()) {
    return Status(StatusCode::kNotConverged, "path fitting failed (" + std::string(NlpStatusName(solved.status)) +
                                                 (solved.message.empty() ? "" : ": " + solved.message) + ")");
  }
  return solved.point.x;
}

// One solve by the configured method (bounded Newton, or Ipopt for its
// cross-check and L-BFGS).
Expected<Eigen::VectorXd> SolveOnce(PathFitProblem& problem, const GeometricOptions& options, GeometricResult& result,
                                    const ProgressCallback& progress, const StopToken& stop) {
  const bool newton = options.solver == GeometricSolver::kBoundedNewton && options.hessian != HessianMode::kLimitedMemory;
  return newton ? SolveByNewton(problem, options, result, progress, stop)
                : SolveByIpopt(problem, options, result, progress, stop);
}

// The clearance term at stage 1's collision points: the collocation points
// and the dense check's extra points.
std::unique_ptr<CollisionTerm> MakeCollisionTerm(const RobotModel& model, const GeometricOptions& options,
                                                 const BSplineBasis& basis, int collocation,
                                                 const std::vector<bool>& held) {
  std::vector<double> s = UniformParameters(collocation);
  for (double extra : options.collision_points) s.push_back(std::clamp(extra, 0.0, 1.0));
  std::sort(s.begin(), s.end());
  auto term =
      std::make_unique<CollisionTerm>(model, *options.collision, basis, s, options.collision->options().margin, held);
  term->set_weight(options.collision_weight);
  return term;
}

// After a solve with the clearance term: raises its weight tenfold and
// re-solves (warm) until every checked pair keeps the margin at the collision
// points, or the weight reaches its cap (the result then says how close it came).
Expected<Eigen::VectorXd> KeepClear(PathFitProblem& problem, CollisionTerm& term, const GeometricOptions& options,
                                    Eigen::VectorXd z, GeometricResult& result, const ProgressCallback& progress,
                                    const StopToken& stop) {
  constexpr double kTolerance = 1e-4;  // metres below the margin still counted as keeping it
  constexpr double kMaxWeight = 1e10;
  PathClearance clearance = term.Clearance(problem.ControlPoints(z));
  // Each round starts warm: it converges as far as the first solve did.
  GeometricOptions round = options;
  round.reference_gradient = result.reference_gradient;
  while (clearance.distance < term.margin() - kTolerance && term.weight() * 10.0 <= kMaxWeight) {
    term.set_weight(term.weight() * 10.0);
    GeometricResult inner;
    problem.SetInitialPoint(z);
    auto solved = SolveOnce(problem, round, inner, progress, stop);
    if (!solved.ok()) return solved.status();
    z = *solved;
    result.iterations += inner.iterations;
    result.solve_ms += inner.solve_ms;
    result.status = inner.status;  // how the last round ended
    ++result.collision_rounds;
    clearance = term.Clearance(problem.ControlPoints(z));
  }
  result.collision_checked = true;
  result.collision_points = static_cast<int>(term.points().size());
  result.collision_weight = term.weight();
  result.clearance = clearance.distance;
  result.clearance_s = clearance.s;
  result.clearance_pair = options.collision->PairName(clearance.pair);
  return z;
}

}  // namespace

std::vector<bool> UnusedJoints(const RobotModel& model, const std::vector<MimicTarget>& targets) {
  std::vector<bool> unused(model.nq(), true);
  for (const MimicTarget& t : targets) {
    if (t.point.link < 0 || t.point.link >= static_cast<int>(model.links().size())) continue;
    for (int b = model.links()[t.point.link].body; b > 0; b = model.bodies()[b].parent) unused[b - 1] = false;
  }
  return unused;
}

BSplineBasis PathBasis(const std::vector<MimicTarget>& targets, const SketchParameterization& sketch,
                       const GeometricOptions& options) {
  const int count =
      options.control_points == kAutomaticControlPoints ? AutomaticControlPoints(targets) : options.control_points;
  return options.curvature_knots ? CurvatureBasedBasis(sketch.curves(), count, options.knots)
                                 : BSplineBasis::Uniform(count);
}

Expected<GeometricResult> FitPath(const RobotModel& model, const std::vector<MimicTarget>& targets,
                                  const SketchParameterization& sketch, const GeometricOptions& options,
                                  const JointPath* warm_start, const ProgressCallback& progress, const StopToken& stop) {
  return GuardApi("fitting the path", [&]() -> Expected<GeometricResult> {
    SM_RETURN_IF_ERROR(CheckFitInputs(model, targets, sketch));
    SM_RETURN_IF_ERROR(ValidateGeometricOptions(options));
    const auto t0 = std::chrono::steady_clock::now();
    GeometricResult result;
    Eigen::MatrixXd initial;
    const std::vector<bool> unused = UnusedJoints(model, targets);
    if (warm_start && warm_start->nq() == model.nq() && warm_start->basis.num_control_points() > 0) {
      result.path.basis = warm_start->basis;
      initial = ClampRowsToLimits(model, warm_start->control_points);
    } else {
      result.path.basis = PathBasis(targets, sketch, options);
      auto cp = InitialControlPoints(model, targets, sketch, result.path.basis, options.ik_seeds, options.seed,
                                     options.collision.get());
      if (!cp.ok()) return cp.status();
      initial = *cp;
      const Eigen::VectorXd neutral = model.NeutralConfiguration();
      for (int j = 0; j < model.nq(); ++j) {
        if (unused[j]) initial.col(j).setConstant(neutral[j]);
      }
    }
    const int collocation = options.collocation_points > 0 ? options.collocation_points
                                                           : std::max(100, 8 * result.path.basis.num_control_points());
    PathFitProblem problem(model, targets, sketch, result.path.basis, initial, options.alpha, collocation,
                           options.hessian == HessianMode::kExact);
    problem.Hold(unused);
    {
      Eigen::VectorXd z0(problem.num_variables());
      problem.InitialPoint(z0);
      result.initial_geometric_error = problem.Terms(z0).first;
    }
    result.init_ms = Ms(t0);
    if (stop.stop_requested()) return Status(StatusCode::kCancelled, "solve cancelled");
    std::unique_ptr<CollisionTerm> term;
    if (options.collision && !options.collision->empty()) {
      // Held joints that are also constant along the initial path (a warm
      // start may hold a joint that varies): their pairs keep one distance.
      std::vector<bool> rigid = unused;
      for (int j = 0; j < model.nq(); ++j) {
        rigid[j] = rigid[j] && initial.col(j).maxCoeff() == initial.col(j).minCoeff();
      }
      term = MakeCollisionTerm(model, options, result.path.basis, collocation, rigid);
      problem.set_collision(term.get());
    }
    auto solved = SolveOnce(problem, options, result, progress, stop);
    if (!solved.ok()) return solved.status();
    if (term) {
      auto cleared = KeepClear(problem, *term, options, *solved, result, progress, stop);
      if (!cleared.ok()) return cleared.status();
      solved = std::move(cleared);
      problem.set_collision(nullptr);  // the errors below are f_g and f_c alone
    }
    // Ipopt keeps iterates strictly inside the bounds up to its bound relaxation; clamp exactly.
    result.path.control_points = ClampRowsToLimits(model, problem.ControlPoints(*solved));
    const Eigen::VectorXd z =
        Eigen::Map<const Eigen::VectorXd>(Eigen::MatrixXd(result.path.control_points.transpose()).data(), solved->size());
    const auto [fg, fc] = problem.Terms(z);
    result.geometric_error = fg;
    result.smoothness = fc;
    result.objective = fg + options.alpha * fc;
    return result;
  });
}

}  // namespace sketchmimic
