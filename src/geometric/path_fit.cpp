#include "geometric/path_fit.hpp"

#include <chrono>
#include <cmath>
#include <random>

#include "core/guard.hpp"
#include "geometric/bounded_newton.hpp"
#include "ik/ik.hpp"
#include "solve/nlp.hpp"

namespace sketchmimic {

namespace {

double Ms(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - since).count();
}

std::vector<double> TrapezoidWeights(int m) {
  std::vector<double> w(m, 1.0 / (m - 1));
  w.front() *= 0.5;
  w.back() *= 0.5;
  return w;
}

// The stage-1 problem, for Ipopt (NlpProblem, scaled objective) and for the
// bounded Newton method (BandedObjective). Variables z[a * nq + j] = P(a, j).
class PathFitProblem : public NlpProblem, public BandedObjective {
 public:
  PathFitProblem(const RobotModel& model, const std::vector<PathTarget>& targets, const SketchParameterization& sketch,
                 const BSplineBasis& basis, const Eigen::MatrixXd& initial, double alpha, int collocation,
                 bool exact_hessian)
      : exact_hessian_(exact_hessian), model_(model), data_(model), targets_(targets), basis_(basis), initial_(initial), alpha_(alpha),
        nq_(model.nq()), ncp_(basis.num_control_points()) {
    const std::vector<double> s = UniformParameters(collocation);
    colloc_ = CollocationBasis::Create(basis, s);
    weights_ = TrapezoidWeights(collocation);
    goal_.resize(collocation);
    for (int i = 0; i < collocation; ++i) {
      for (const PathTarget& t : targets) goal_[i].push_back(sketch.PositionAt(t.sketch, s[i]));
    }
    for (const PathTarget& t : targets) target_weight_.push_back(sketch.weights()[t.sketch]);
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
        xl[a * nq_ + j] = model_.limits[j].lower;
        xu[a * nq_ + j] = model_.limits[j].upper;
      }
    }
  }
  void InitialPoint(Vec z) const override {
    for (int a = 0; a < ncp_; ++a) z.segment(a * nq_, nq_) = initial_.row(a).transpose();
  }

  bool Objective(ConstVec z, double& f) override {
    const auto [fg, fc] = Terms(z);
    f = scale_ * (fg + alpha_ * fc);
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
  template <typename Add>
  bool AccumulateHessian(ConstVec z, Add&& add) {
    ToControlPoints(z);
    Eigen::MatrixXd jtj(nq_, nq_), second(nq_, nq_);
    for (int i = 0; i < static_cast<int>(colloc_.s.size()); ++i) {
      const BSplineBasis::Values& v = colloc_.values[i];
      colloc_.Evaluate(cp_, i, &q_);
      if (!ForwardKinematics(model_, data_, q_).ok()) return false;
      jtj.setZero();
      for (size_t k = 0; k < targets_.size(); ++k) {
        if (!PointJacobian(model_, data_, targets_[k].point, jacobian_).ok()) return false;
        const double w = 2.0 * weights_[i] * target_weight_[k];
        jtj.noalias() += w * (jacobian_.transpose() * jacobian_);
        if (exact_hessian_) {
          const Eigen::Vector3d r = PointPosition(model_, data_, targets_[k].point) - goal_[i][k];
          if (!PointHessianContraction(model_, data_, targets_[k].point, r, second).ok()) return false;
          jtj += w * second;
        }
      }
      for (int ca = 0; ca < BSplineBasis::kOrder; ++ca) {
        for (int cb = 0; cb <= ca; ++cb) add(v.first + ca, v.first + cb, (v.value[ca] * v.value[cb]) * jtj);
      }
    }
    for (int a = 0; a < ncp_; ++a) {
      for (int b = std::max(0, a - 3); b <= a; ++b) {
        if (gram_(a, b) != 0.0) add(a, b, Eigen::MatrixXd((2.0 * alpha_ * gram_(a, b)) * Eigen::MatrixXd::Identity(nq_, nq_)));
      }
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
    f = fg + alpha_ * fc;
    return std::isfinite(f);
  }
  bool Derivatives(const Eigen::VectorXd& z, Eigen::VectorXd& gradient, BandMatrix& hessian) override {
    gradient.resize(num_variables());
    if (!Gradient(z, gradient)) return false;
    gradient /= scale_;
    return AccumulateHessian(z, [&](int a, int b, const Eigen::MatrixXd& block) {
      for (int i = 0; i < nq_; ++i) {
        for (int j = 0; j < nq_; ++j) {
          if (a == b && j > i) continue;  // diagonal block: lower triangle only
          hessian.Add(a * nq_ + i, b * nq_ + j, block(i, j));
        }
      }
    });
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
  const std::vector<PathTarget>& targets_;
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
};

Status ValidateTargets(const RobotModel& model, const std::vector<PathTarget>& targets,
                       const SketchParameterization& sketch) {
  if (model.nq() == 0) return InvalidInput("robot '" + model.name + "' has no movable joints");
  if (targets.empty()) return InvalidInput("no robot point to mimic the sketch with");
  for (const PathTarget& t : targets) {
    SM_RETURN_IF_ERROR(ValidatePoint(model, t.point));
    if (t.sketch < 0 || t.sketch >= sketch.num_sketches()) return InvalidInput("target refers to a missing sketch");
    if (model.links[t.point.link].body == 0) {
      return InvalidInput("point on link '" + model.links[t.point.link].name +
                          "' is fixed to the robot's base: no joint moves it");
    }
  }
  return Status::Ok();
}

}  // namespace

Expected<PathFitEvaluation> EvaluatePathFit(const RobotModel& model, const std::vector<PathTarget>& targets,
                                            const SketchParameterization& sketch, const JointPath& path, double alpha,
                                            int collocation_points, HessianMode hessian) {
  SM_RETURN_IF_ERROR(ValidateTargets(model, targets, sketch));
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

double GeometricError(const RobotModel& model, RobotData& data, const std::vector<PathTarget>& targets,
                      const SketchParameterization& sketch, const JointPath& path, int samples) {
  const std::vector<double> s = UniformParameters(samples);
  const std::vector<double> w = TrapezoidWeights(samples);
  double error = 0.0;
  Eigen::VectorXd q;
  for (int i = 0; i < samples; ++i) {
    path.Evaluate(s[i], &q);
    if (!ForwardKinematics(model, data, q).ok()) return NAN;
    for (const PathTarget& t : targets) {
      error += w[i] * sketch.weights()[t.sketch] *
               (PointPosition(model, data, t.point) - sketch.PositionAt(t.sketch, s[i])).squaredNorm();
    }
  }
  return error;
}

namespace {

Expected<Eigen::MatrixXd> FitControlPointsToIk(const RobotModel& model, RobotData& data,
                                               const std::vector<PathTarget>& targets,
                                               const SketchParameterization& sketch, const JointPath& guide) {
  const int ncp = guide.basis.num_control_points();
  const int m = 4 * ncp;
  const std::vector<double> s = UniformParameters(m);
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(m, ncp);
  Eigen::MatrixXd q_samples(m, model.nq());
  std::vector<IkTarget> ik_targets(targets.size());
  Eigen::VectorXd q = guide.Position(0.0);
  for (int i = 0; i < m; ++i) {
    for (size_t k = 0; k < targets.size(); ++k) {
      ik_targets[k] = IkTarget{targets[k].point, sketch.PositionAt(targets[k].sketch, s[i]),
                               sketch.weights()[targets[k].sketch]};
    }
    // Seed from the guide, pulled towards the previous solution for continuity.
    const Eigen::VectorXd seed = i == 0 ? q : Eigen::VectorXd(0.5 * (guide.Position(s[i]) + q));
    IkOptions options;
    options.max_iterations = 30;
    auto ik = SolveIk(model, data, ik_targets, seed, options);
    if (!ik.ok()) return ik.status();
    q = ik->q;
    q_samples.row(i) = q.transpose();
    const BSplineBasis::Values v = guide.basis.Evaluate(s[i]);
    for (int c = 0; c < BSplineBasis::kOrder; ++c) a(i, v.first + c) = v.value[c];
  }
  const Eigen::MatrixXd normal = a.transpose() * a;
  const Eigen::MatrixXd rhs = a.transpose() * q_samples;
  return ClampRowsToLimits(model, normal.ldlt().solve(rhs));
}

}  // namespace

Expected<Eigen::MatrixXd> InitialControlPoints(const RobotModel& model, const std::vector<PathTarget>& targets,
                                               const SketchParameterization& sketch, const BSplineBasis& basis,
                                               int num_seeds, unsigned seed) {
  SM_RETURN_IF_ERROR(ValidateTargets(model, targets, sketch));
  RobotData data(model);
  const int ncp = basis.num_control_points();
  std::vector<double> s_max(ncp);
  for (int i = 0; i < ncp; ++i) s_max[i] = basis.ArgMaxOfBasis(i);
  s_max.front() = 0.0;
  s_max.back() = 1.0;
  std::mt19937_64 rng(seed);
  Eigen::MatrixXd best;
  double best_error = INFINITY;
  std::vector<IkTarget> ik_targets(targets.size());
  for (int trial = 0; trial < std::max(1, num_seeds); ++trial) {
    Eigen::VectorXd q = model.NeutralConfiguration();
    if (trial > 0) {
      for (int j = 0; j < model.nq(); ++j) {
        const DofLimits& l = model.limits[j];
        const double lo = std::isfinite(l.lower) ? l.lower : -M_PI, hi = std::isfinite(l.upper) ? l.upper : M_PI;
        q[j] = std::uniform_real_distribution<double>(lo, hi)(rng);
      }
    }
    Eigen::MatrixXd cp(ncp, model.nq());
    for (int i = 0; i < ncp; ++i) {
      for (size_t k = 0; k < targets.size(); ++k) {
        ik_targets[k] = IkTarget{targets[k].point, sketch.PositionAt(targets[k].sketch, s_max[i]),
                                 sketch.weights()[targets[k].sketch]};
      }
      IkOptions ik_options;
      ik_options.max_iterations = i == 0 ? 200 : 50;
      auto ik = SolveIk(model, data, ik_targets, q, ik_options);
      if (!ik.ok()) return ik.status();
      q = ik->q;
      cp.row(i) = q.transpose();
    }
    const double error = GeometricError(model, data, targets, sketch, JointPath{basis, cp}, 200);
    if (error < best_error) {
      best_error = error;
      best = cp;
    }
    // Beyond the paper: the IV-B control points are not on the curve, so the
    // spline through them cuts corners. A second candidate solves IK densely
    // along s (seeded from that spline, so it stays on the same IK branch) and
    // fits control points to those configurations by least squares.
    auto fitted = FitControlPointsToIk(model, data, targets, sketch, JointPath{basis, cp});
    if (!fitted.ok()) return fitted.status();
    const double fitted_error = GeometricError(model, data, targets, sketch, JointPath{basis, *fitted}, 200);
    if (fitted_error < best_error) {
      best_error = fitted_error;
      best = *fitted;
    }
  }
  return best;
}

Expected<GeometricResult> FitPath(const RobotModel& model, const std::vector<PathTarget>& targets,
                                  const SketchParameterization& sketch, const GeometricOptions& options,
                                  const JointPath* warm_start, const ProgressCallback& progress, const StopToken& stop) {
  return GuardApi("fitting the path", [&]() -> Expected<GeometricResult> {
    SM_RETURN_IF_ERROR(ValidateTargets(model, targets, sketch));
    if (options.control_points < BSplineBasis::kOrder) {
      return InvalidInput("at least 4 control points are needed, got " + std::to_string(options.control_points));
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
    const auto t0 = std::chrono::steady_clock::now();
    GeometricResult result;
    Eigen::MatrixXd initial;
    if (warm_start && warm_start->nq() == model.nq() && warm_start->basis.num_control_points() > 0) {
      result.path.basis = warm_start->basis;
      initial = ClampRowsToLimits(model, warm_start->control_points);
    } else {
      result.path.basis = options.curvature_knots ? CurvatureBasedBasis(sketch, options.control_points, options.knots)
                                                  : BSplineBasis::Uniform(options.control_points);
      auto cp = InitialControlPoints(model, targets, sketch, result.path.basis, options.ik_seeds, options.seed);
      if (!cp.ok()) return cp.status();
      initial = *cp;
    }
    const int collocation = options.collocation_points > 0 ? options.collocation_points
                                                           : std::max(100, 8 * result.path.basis.num_control_points());
    PathFitProblem problem(model, targets, sketch, result.path.basis, initial, options.alpha, collocation,
                           options.hessian == HessianMode::kExact);
    {
      Eigen::VectorXd z0(problem.num_variables());
      problem.InitialPoint(z0);
      result.initial_geometric_error = problem.Terms(z0).first;
    }
    result.init_ms = Ms(t0);
    if (stop.stop_requested()) return Status(StatusCode::kCancelled, "solve cancelled");

    Eigen::VectorXd z;
    if (options.solver == GeometricSolver::kBoundedNewton && options.hessian != HessianMode::kLimitedMemory) {
      const auto ts = std::chrono::steady_clock::now();
      Eigen::VectorXd z0(problem.num_variables());
      problem.InitialPoint(z0);
      BoundedNewtonOptions bn;
      bn.max_iterations = options.max_iterations;
      bn.gradient_tolerance = options.tolerance;
      const BoundedNewtonResult solved = SolveBoundedNewton(problem, z0, problem.LowerBounds(), problem.UpperBounds(), bn,
                                                            SolveStage::kGeometric, progress, stop);
      result.solve_ms = Ms(ts);
      result.iterations = solved.iterations;
      result.solver_status = solved.converged ? "newton" : "newton_iteration_limit";
      if (solved.cancelled) return Status(StatusCode::kCancelled, "solve cancelled");
      if (solved.failed || !solved.z.allFinite()) return Status(StatusCode::kNotConverged, "path fitting failed (evaluation error)");
      z = solved.z;
    } else {
      NlpOptions nlp;
      nlp.max_iterations = options.max_iterations;
      nlp.tolerance = options.tolerance;
      nlp.acceptable_tolerance = 1e-6;
      nlp.use_exact_hessian = options.hessian != HessianMode::kLimitedMemory;
      const NlpResult solved = SolveNlp(problem, nlp, nullptr, SolveStage::kGeometric, progress, stop);
      result.solve_ms = solved.solve_ms;
      result.iterations = solved.iterations;
      result.solver_status = NlpStatusName(solved.status);
      if (solved.status == NlpStatus::kCancelled) return Status(StatusCode::kCancelled, "solve cancelled");
      z = solved.point.x;
      if (solved.status == NlpStatus::kNumericalFailure || solved.status == NlpStatus::kInfeasible || !z.allFinite()) {
        return Status(StatusCode::kNotConverged, "path fitting failed (" + std::string(NlpStatusName(solved.status)) +
                                                     (solved.message.empty() ? "" : ": " + solved.message) + ")");
      }
    }
    // Ipopt keeps iterates strictly inside the bounds up to its bound relaxation; clamp exactly.
    result.path.control_points = ClampRowsToLimits(model, problem.ControlPoints(z));
    z = Eigen::Map<const Eigen::VectorXd>(Eigen::MatrixXd(result.path.control_points.transpose()).data(), z.size());
    const auto [fg, fc] = problem.Terms(z);
    result.geometric_error = fg;
    result.smoothness = fc;
    result.objective = fg + options.alpha * fc;
    return result;
  });
}

}  // namespace sketchmimic
