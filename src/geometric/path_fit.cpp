#include "geometric/path_fit.hpp"
#include "robot/stance.hpp"

#include <chrono>
#include <algorithm>
#include <cmath>

#include "core/guard.hpp"
#include "optim/bounded_newton.hpp"
#include "geometric/balance_term.hpp"
#include "geometric/collision_term.hpp"
#include "geometric/initial_path.hpp"
#include "geometric/path_fit_problem.hpp"
#include "geometric/resolution.hpp"
#include "ik/ik.hpp"
#include "optim/nlp.hpp"

namespace sketchmimic {

namespace {

double Ms(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - since).count();
}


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
                                            int collocation_points, HessianMode hessian,
                                            const std::vector<bool>& held) {
  SM_RETURN_IF_ERROR(CheckFitInputs(model, targets, sketch));
  if (path.nq() != model.nq()) return InvalidInput("path and robot differ in joints");
  PathFitProblem problem(model, targets, sketch, path.basis, path.control_points, alpha, collocation_points,
                         hessian == HessianMode::kExact);
  problem.Hold(held);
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
  std::vector<int> rows, cols;
  problem.HessianStructure(rows, cols);
  Eigen::VectorXd values(rows.size());
  if (!problem.HessianValues(z, 1.0, Eigen::VectorXd(), values)) return InvalidInput("Hessian cannot be evaluated");
  out.ipopt_hessian = Eigen::MatrixXd::Zero(n, n);
  for (size_t k = 0; k < rows.size(); ++k) {
    out.ipopt_hessian(rows[k], cols[k]) = out.ipopt_hessian(cols[k], rows[k]) = values[k] / problem.scale();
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
                                        double reference_gradient, GeometricResult& result,
                                        const ProgressCallback& progress, const StopToken& stop) {
  const auto ts = std::chrono::steady_clock::now();
  Eigen::VectorXd z0(problem.num_variables());
  problem.InitialPoint(z0);
  BoundedNewtonOptions bn;
  bn.max_iterations = options.max_iterations;
  bn.gradient_tolerance = options.tolerance;
  bn.reference_gradient = reference_gradient * problem.scale();
  bn.settle_tolerance = options.settle_tolerance;
  const BoundedNewtonResult solved = SolveBoundedNewton(problem, z0, problem.LowerBounds(), problem.UpperBounds(), bn,
                                                        SolveStage::kGeometric, progress, stop);
  result.solve_ms = Ms(ts);
  result.iterations = solved.iterations;
  result.reference_gradient =
      reference_gradient > 0.0 ? reference_gradient : solved.first_gradient / problem.scale();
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
Expected<Eigen::VectorXd> SolveOnce(PathFitProblem& problem, const GeometricOptions& options,
                                    double reference_gradient, GeometricResult& result,
                                    const ProgressCallback& progress, const StopToken& stop) {
  const bool newton = options.solver == GeometricSolver::kBoundedNewton && options.hessian != HessianMode::kLimitedMemory;
  return newton ? SolveByNewton(problem, options, reference_gradient, result, progress, stop)
                : SolveByIpopt(problem, options, result, progress, stop);
}

// The clearance term at stage 1's collision points: the collocation points
// and the dense check's extra points.
std::unique_ptr<CollisionTerm> MakeCollisionTerm(const RobotModel& model, const GeometricOptions& options,
                                                 const std::vector<double>& extra_points, const BSplineBasis& basis,
                                                 int collocation, const std::vector<bool>& held) {
  std::vector<double> s = UniformParameters(collocation);
  for (double extra : extra_points) s.push_back(std::clamp(extra, 0.0, 1.0));
  std::sort(s.begin(), s.end());
  auto term =
      std::make_unique<CollisionTerm>(model, *options.collision, basis, s, options.collision->options().margin, held);
  term->set_weight(options.collision_weight);
  return term;
}

// After a solve with the clearance or balance term: raises the weight of
// each term whose bound does not hold yet tenfold and re-solves (warm) until
// every checked pair keeps the margin and the resting centre of mass stays
// inside the shrunk polygon at their points, or the weights reach their cap
// (the result then says how close it came).
Expected<Eigen::VectorXd> KeepClear(PathFitProblem& problem, CollisionTerm* term, BalanceTerm* balance,
                                    const GeometricOptions& options, Eigen::VectorXd z, GeometricResult& result,
                                    const ProgressCallback& progress, const StopToken& stop) {
  constexpr double kTolerance = 1e-4;  // metres below the margin (outside the polygon) still counted as keeping it
  constexpr double kMaxWeight = 1e10;
  PathClearance clearance;
  PathBalance standing;
  const auto measure = [&] {
    const Eigen::MatrixXd cp = problem.ControlPoints(z);
    if (term) clearance = term->Clearance(cp);
    if (balance) standing = balance->Balance(cp);
  };
  const auto short_of_clear = [&] {
    return term && clearance.distance < term->margin() - kTolerance && term->weight() * 10.0 <= kMaxWeight;
  };
  const auto off_balance = [&] {
    return balance && standing.margin < -kTolerance && balance->weight() * 10.0 <= kMaxWeight;
  };
  measure();
  // Each round starts warm: it converges as far as the first solve did
  // (result.reference_gradient). Each round moves the path by the weight's
  // tenfold step, to a looser settle rule than the first solve's; the bounds
  // are checked after each.
  GeometricOptions round = options;
  round.settle_tolerance = std::max(options.settle_tolerance, kContinuationSettle);
  while (short_of_clear() || off_balance()) {
    if (short_of_clear()) {
      term->set_weight(term->weight() * 10.0);
      ++result.collision_rounds;
    }
    if (off_balance()) {
      balance->set_weight(balance->weight() * 10.0);
      ++result.balance_rounds;
    }
    GeometricResult inner;
    problem.SetInitialPoint(z);
    auto solved = SolveOnce(problem, round, result.reference_gradient, inner, progress, stop);
    if (!solved.ok()) return solved.status();
    z = *solved;
    result.iterations += inner.iterations;
    result.solve_ms += inner.solve_ms;
    result.status = inner.status;  // how the last round ended
    measure();
  }
  if (term) {
    result.collision_checked = true;
    result.collision_points = static_cast<int>(term->points().size());
    result.collision_weight = term->weight();
    result.clearance = clearance.distance;
    result.clearance_s = clearance.s;
    result.clearance_pair = options.collision->PairName(clearance.pair);
  }
  if (balance) {
    result.balance_checked = true;
    result.balance_weight = balance->weight();
    result.com_margin = standing.margin;
    result.com_margin_s = standing.s;
  }
  return z;
}

}  // namespace

std::vector<bool> UnusedJoints(const RobotModel& model, const std::vector<MimicTarget>& targets) {
  std::vector<bool> unused(model.nq(), true);
  for (const MimicTarget& t : targets) {
    if (t.point.link < 0 || t.point.link >= static_cast<int>(model.links().size())) continue;
    for (int b = model.links()[t.point.link].body; b > 0; b = model.bodies()[b].parent) unused[b - 1] = false;
  }
  // A standing robot's feet stay planted: the joints between the root and a
  // stance link are held where it stands (its neutral pose).
  const std::vector<bool> chain = StanceChainJoints(model);
  for (int j = 0; j < model.nq(); ++j) unused[j] = unused[j] || chain[j];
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
  FitStart start;
  start.path = warm_start;
  return FitPath(model, targets, sketch, options, start, progress, stop);
}

Expected<GeometricResult> FitPath(const RobotModel& model, const std::vector<MimicTarget>& targets,
                                  const SketchParameterization& sketch, const GeometricOptions& options,
                                  const FitStart& start, const ProgressCallback& progress, const StopToken& stop) {
  return GuardApi("fitting the path", [&]() -> Expected<GeometricResult> {
    const JointPath* warm_start = start.path;
    SM_RETURN_IF_ERROR(CheckFitInputs(model, targets, sketch));
    SM_RETURN_IF_ERROR(ValidateGeometricOptions(options));
    const auto t0 = std::chrono::steady_clock::now();
    GeometricResult result;
    Eigen::MatrixXd initial;
    const std::vector<bool> unused = UnusedJoints(model, targets);
    if (warm_start && warm_start->nq() == model.nq() && warm_start->basis.num_control_points() > 0) {
      result.path.basis = warm_start->basis;
      initial = ClampRowsToLimits(model, warm_start->control_points);
      if (model.stance()) {  // planted feet: their chains at the standing pose whatever the warm start had
        const Eigen::VectorXd neutral = model.NeutralConfiguration();
        const std::vector<bool> chain = StanceChainJoints(model);
        for (int j = 0; j < model.nq(); ++j) {
          if (chain[j]) initial.col(j).setConstant(neutral[j]);
        }
      }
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
      term = MakeCollisionTerm(model, options, start.collision_points, result.path.basis, collocation, rigid);
      problem.set_collision(term.get());
    }
    // A standing robot keeps its resting centre of mass over its feet.
    std::unique_ptr<BalanceTerm> balance;
    if (model.stance()) {
      balance = std::make_unique<BalanceTerm>(model, result.path.basis, UniformParameters(collocation));
      balance->set_weight(options.collision_weight);
      problem.set_balance(balance.get());
    }
    auto solved = SolveOnce(problem, options, start.reference_gradient, result, progress, stop);
    if (!solved.ok()) return solved.status();
    if (term || balance) {
      auto cleared = KeepClear(problem, term.get(), balance.get(), options, *solved, result, progress, stop);
      if (!cleared.ok()) return cleared.status();
      solved = std::move(cleared);
      problem.set_collision(nullptr);  // the errors below are f_g and f_c alone
      problem.set_balance(nullptr);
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
