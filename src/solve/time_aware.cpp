// The time-aware path stage (`solve --method decoupled+`): stage 1's path
// moved so that the whole objective
//
//   E(P) = f_g(P) + alpha f_c(P) + V(P),   V(P) = min over the timing of beta f_t + gamma t_f,
//
// falls, starting from the decoupled method's result. V's gradient comes from
// the envelope theorem: at stage 2's optimum the timing is held and only the
// limit terms move with the path, so dV/dP is minus their multiplier-weighted
// derivative (TimingSolver::ObjectiveGradient). Each outer step is a
// Levenberg-Marquardt step on f_g + alpha f_c (its Gauss-Newton Hessian) plus
// V's gradient and a BFGS estimate of V's curvature, inside the joint limits
// and a max-norm radius; it is kept only if E falls when stage 2 is solved
// again on the moved path, so E never rises.
//
// V is the smooth (jerk-limited) scaling's optimum, whose interior-point
// method has the multipliers: with the robot's jerk limits where it has them,
// else the same limits without jerk terms (the certified timing of such a
// robot is the paper's piecewise-linear one, which at beta = 0 has none). It is
// solved on at most kOuterSegments segments and on its constraint points
// alone, so each step costs a fraction of a full stage 2. The final path is
// then timed exactly as the decoupled method times its own.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "core/guard.hpp"
#include "core/text.hpp"
#include "solve/collision_check.hpp"
#include "solve/sketch_solver.hpp"

namespace sketchmimic {

namespace {

double Ms(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - since).count();
}

// The inner solves' settings: the decoupled method's stage 2 on its
// constraint points alone (no dense-check refinement, which would make the
// optimum jump as points are added; the final timing is checked and refined
// as the decoupled method's is), converged tightly enough that E and its
// gradient are those of the optimum.
TimingOptions InnerTiming(const TimingOptions& timing, double tolerance) {
  TimingOptions t = timing;
  t.objective_tolerance = std::min(t.objective_tolerance, tolerance);
  t.max_refinements = 0;
  t.uniform_slowdown = false;
  t.check_rate_hz = 1.0;
  return t;
}

// The bound-constrained Levenberg-Marquardt step: minimizes g.d + d.A.d / 2
// with z + d inside [lower, upper] and held variables fixed, by fixing at its
// bound every variable whose step would leave the box and solving again.
Eigen::VectorXd BoxStep(const Eigen::MatrixXd& a, const Eigen::VectorXd& g, const Eigen::VectorXd& z,
                        const Eigen::VectorXd& lower, const Eigen::VectorXd& upper, const std::vector<bool>& held) {
  const int n = static_cast<int>(z.size());
  Eigen::VectorXd d = Eigen::VectorXd::Zero(n);
  std::vector<char> fixed(n, 0);
  for (int i = 0; i < n; ++i) {
    const bool at_lower = z[i] <= lower[i] && g[i] > 0.0, at_upper = z[i] >= upper[i] && g[i] < 0.0;
    fixed[i] = held[i] || at_lower || at_upper;
  }
  for (int pass = 0; pass < n; ++pass) {
    std::vector<int> free;
    for (int i = 0; i < n; ++i) {
      if (!fixed[i]) free.push_back(i);
    }
    if (free.empty()) break;
    const int m = static_cast<int>(free.size());
    Eigen::MatrixXd af(m, m);
    Eigen::VectorXd rhs(m);
    for (int r = 0; r < m; ++r) {
      rhs[r] = -g[free[r]];
      for (int i = 0; i < n; ++i) {
        if (fixed[i] && d[i] != 0.0) rhs[r] -= a(free[r], i) * d[i];
      }
      for (int c = 0; c < m; ++c) af(r, c) = a(free[r], free[c]);
    }
    const Eigen::VectorXd df = af.ldlt().solve(rhs);
    bool clipped = false;
    for (int r = 0; r < m; ++r) {
      const int i = free[r];
      d[i] = df[r];
      if (z[i] + d[i] < lower[i] || z[i] + d[i] > upper[i]) {
        d[i] = std::clamp(z[i] + d[i], lower[i], upper[i]) - z[i];
        fixed[i] = 1;
        clipped = true;
      }
    }
    if (!clipped) break;
  }
  return d;
}

// The smoother starts: alpha raised tenfold at least this many times, and on
// (up to the second bound) while E keeps falling.
constexpr int kSmootherStarts = 3;
constexpr int kMaxSmootherStarts = 7;

constexpr double kInnerTolerance = 1e-6;
constexpr int kOuterSegments = 60;
constexpr double kTrialCheckHz = 200.0;

}  // namespace

struct SketchSolver::OuterPoint {
  JointPath path;
  double fit = 0.0;               // f_g + alpha f_c: stage 1's objective
  Eigen::VectorXd fit_gradient;
  Eigen::MatrixXd fit_hessian;    // Gauss-Newton
  double timing = 0.0;            // beta f_t + gamma t_f at stage 2's optimum
  Eigen::VectorXd timing_gradient;
  bool clear = true;              // collision-free at kTrialCheckHz (with a collision world)
  double total() const { return fit + timing; }
};

Expected<SketchSolver::OuterPoint> SketchSolver::EvaluateOuter(const SolveOptions& options, const JointPath& path,
                                                                bool gradient, const StopToken& stop) const {
  OuterPoint out;
  out.path = path;
  const int ncp = path.basis.num_control_points();
  const int collocation =
      options.geometric.collocation_points > 0 ? options.geometric.collocation_points : std::max(100, 8 * ncp);
  auto fit = EvaluatePathFit(*model_, targets_, param_, path, options.geometric.alpha, collocation,
                             HessianMode::kGaussNewton);
  if (!fit.ok()) return fit.status();
  out.fit = fit->objective;
  out.fit_gradient = std::move(fit->gradient);
  out.fit_hessian = std::move(fit->hessian);
  const double beta = options.timing.beta, gamma = options.timing.gamma;
  // The outer steps time the path on a grid of at most kOuterSegments (the
  // final timing uses the full one): the shape's trade against time shows
  // on the coarse grid already, and each step costs a fraction of a full stage 2.
  const int segments = std::min(kOuterSegments, options.timing.segments > 0
                                                    ? options.timing.segments
                                                    : DefaultTimingSegments(param_.duration(), ncp));
  const SketchTiming sketch = MakeSketchTiming(param_, segments);
  // The inner problem is always the smooth scaling (see the top of this
  // file): the certified one where the robot has jerk limits, otherwise the
  // same limits without jerk terms.
  TimingOptions t = InnerTiming(options.timing, kInnerTolerance);
  t.smooth_profile = true;
  t.segments = segments;
  auto solver = TimingSolver::Create(model_, path, sketch, t);
  if (!solver.ok()) return solver.status();
  auto timed = (*solver)->Solve(beta, gamma, {}, stop);
  if (!timed.ok()) return timed.status();
  out.timing = beta * timed->temporal_error + gamma * timed->scaling.duration();
  if (options.geometric.collision && !options.geometric.collision->empty()) {
    // At kTrialCheckHz (the result is checked at 1 kHz at the end).
    out.clear = CheckTrajectoryClearance(*model_, *options.geometric.collision, Trajectory{path, timed->scaling},
                                         nullptr, kTrialCheckHz)
                    .clear();
  }
  if (!gradient) return out;
  auto g = (*solver)->ObjectiveGradient(beta, gamma);
  if (!g.ok()) return g.status();
  out.timing_gradient = FlattenControlPoints(*g);
  return out;
}

Expected<SketchSolver::OuterPoint> SketchSolver::StartOuter(const SolveOptions& options,
                                                             const ProgressCallback& progress,
                                                             const StopToken& stop) const {
  // Stage 1 keeps the shape at any cost in time, and its smoother fits (a
  // larger alpha) are faster to time: the outer steps start from whichever
  // of the decoupled path and fits with alpha raised 10x, 100x, ... has the
  // lowest E (each fit warm-started from the one before).
  auto best = EvaluateOuter(options, geometric_->path, false, stop);
  if (!best.ok()) return best.status();
  JointPath path = geometric_->path;
  GeometricOptions smoother = options.geometric;
  smoother.alpha = options.geometric.alpha > 0.0 ? options.geometric.alpha : 1e-9;
  double previous = best->total();
  for (int k = 0; k < kMaxSmootherStarts; ++k) {
    smoother.alpha *= 10.0;
    auto fitted = FitPath(*model_, targets_, param_, smoother, &path, {}, stop);
    if (!fitted.ok()) return fitted.status();
    path = fitted->path;
    auto candidate = EvaluateOuter(options, path, false, stop);
    if (!candidate.ok()) return candidate.status();
    if (progress) {
      progress(ProgressReport{SolveStage::kTimeAware, 0, std::min(best->total(), candidate->total()), 0.0,
                              StrFormat("start: E %.6g with alpha %.3g, %.6g at the decoupled path", candidate->total(),
                                        smoother.alpha, best->total())});
    }
    const double e = candidate->total();
    if (e < best->total() && (candidate->clear || !best->clear)) best = std::move(candidate);
    // Smoother still while E keeps falling (it rises again once the shape goes).
    if (k + 1 >= kSmootherStarts && !(e <= previous)) break;
    previous = e;
  }
  return EvaluateOuter(options, best->path, true, stop);
}

void SketchSolver::RestoreDecoupledPath() {
  if (!decoupled_geometric_) return;
  geometric_ = std::move(decoupled_geometric_);
  geometric_mse_ = GeometricMse(*model_, targets_, param_, geometric_->path);
  ++path_revision_;  // reach_warning_ is still this path's (AdoptPath keeps it)
  timing_solver_.reset();
}

Status SketchSolver::AdoptPath(const SolveOptions& options, const OuterPoint& point) {
  if (!decoupled_geometric_) decoupled_geometric_ = std::make_unique<GeometricResult>(*geometric_);
  const JointPath& path = point.path;
  const Eigen::MatrixXd gram = path.basis.SecondDerivativeGram();
  double smoothness = 0.0;
  for (int j = 0; j < path.nq(); ++j) smoothness += path.control_points.col(j).dot(gram * path.control_points.col(j));
  geometric_->path = path;
  geometric_->objective = point.fit;
  geometric_->smoothness = smoothness;
  geometric_->geometric_error = point.fit - options.geometric.alpha * smoothness;
  geometric_mse_ = GeometricMse(*model_, targets_, param_, path);
  // reach_warning_ stays the decoupled path's: the shape given up for time is
  // the point of this path, not a sign of too few control points or a stroke
  // out of reach.
  ++path_revision_;
  timing_solver_.reset();
  return PrepareStageTwo(options, pace_);
}

Expected<SketchSolver::OuterPoint> SketchSolver::OuterSteps(const SolveOptions& options, OuterPoint current,
                                                             const TimeAwareOptions& time_aware,
                                                             const ProgressCallback& progress, const StopToken& stop,
                                                             int* accepted) const {
  const int nq = model_->nq(), ncp = current.path.basis.num_control_points(), n = nq * ncp;
  Eigen::VectorXd lower(n), upper(n);
  std::vector<bool> held(n);
  const std::vector<bool> unused = UnusedJoints(*model_, targets_);
  for (int a = 0; a < ncp; ++a) {
    for (int j = 0; j < nq; ++j) {
      lower[a * nq + j] = model_->limits()[j].lower;
      upper[a * nq + j] = model_->limits()[j].upper;
      held[a * nq + j] = unused[j];
    }
  }
  double lambda = 1e-3, radius = 0.25;  // damping (relative to the diagonal) and max-norm step (rad)
  // V's curvature, learnt from its gradients along the steps (BFGS, kept
  // positive semidefinite: a direction of negative curvature is skipped).
  Eigen::MatrixXd curvature = Eigen::MatrixXd::Zero(n, n);
  *accepted = 0;
  for (int it = 0; it < time_aware.max_outer_iterations; ++it) {
    if (stop.stop_requested()) return Status(StatusCode::kCancelled, "solve cancelled");
    const Eigen::VectorXd z = FlattenControlPoints(current.path.control_points);
    const Eigen::VectorXd g = current.fit_gradient + current.timing_gradient;
    const Eigen::MatrixXd model_hessian = current.fit_hessian + curvature;
    Eigen::MatrixXd a = model_hessian;
    const double scale = std::max(a.diagonal().maxCoeff(), 1e-12);
    for (int i = 0; i < n; ++i) a(i, i) += lambda * std::max(a(i, i), 1e-6 * scale);
    Eigen::VectorXd d = BoxStep(a, g, z, lower, upper, held);
    const double longest = d.lpNorm<Eigen::Infinity>();
    if (!(longest > 1e-9)) break;
    if (longest > radius) d *= radius / longest;
    const double predicted = -(g.dot(d) + 0.5 * d.dot(model_hessian * d));
    const JointPath moved{current.path.basis, UnflattenControlPoints(z + d, ncp, nq)};
    auto trial = EvaluateOuter(options, moved, true, stop);
    if (!trial.ok() && trial.status().code() == StatusCode::kCancelled) return trial.status();
    const double fall = trial.ok() ? current.total() - trial->total() : -1.0;
    if (trial.ok()) {
      const Eigen::VectorXd y = trial->timing_gradient - current.timing_gradient;
      const double sy = d.dot(y);
      if (sy > 1e-10 * d.norm() * y.norm()) {
        const Eigen::VectorXd bs = curvature * d;
        const double sbs = d.dot(bs);
        curvature += y * y.transpose() / sy;
        if (sbs > 0.0) curvature -= bs * bs.transpose() / sbs;
      }
    }
    const bool keep = trial.ok() && fall > 0.0 && (trial->clear || !current.clear);
    if (progress) {
      progress(ProgressReport{SolveStage::kTimeAware, it, keep ? trial->total() : current.total(), 0.0,
                              StrFormat("outer step %d: E %.6g -> %s (%s), step %.3g rad", it + 1, current.total(),
                                        trial.ok() ? StrFormat("%.6g", trial->total()).c_str() : "failed",
                                        keep ? "kept" : "refused", d.lpNorm<Eigen::Infinity>())});
    }
    if (!keep) {
      lambda *= 4.0;
      radius *= 0.5;
      if (radius < 1e-4) break;
      continue;
    }
    const double rho = predicted > 0.0 ? fall / predicted : 0.0;
    if (rho > 0.5) {
      lambda = std::max(lambda / 3.0, 1e-8);
      radius = std::min(2.0 * radius, 2.0);
    } else if (rho < 0.1) {
      lambda *= 2.0;
    }
    const double relative = fall / std::max(current.total(), 1e-300);
    current = std::move(trial).value();
    ++*accepted;
    if (relative < time_aware.tolerance) break;
  }
  return current;
}

Expected<SolveResult> SketchSolver::SolveTimeAware(const SolveOptions& options, const TimeAwareOptions& time_aware,
                                                   const ProgressCallback& progress, const StopToken& stop) {
  return GuardApi("solving (time-aware path)", [&]() -> Expected<SolveResult> {
    if (options.timing.tempo == Tempo::kSketch) {
      return InvalidInput("the time-aware path stage needs the relative tempo: the sketch's own pace has no beta and "
                          "gamma to trade the shape against");
    }
    if (time_aware.max_outer_iterations < 0) return InvalidInput("outer iterations must be >= 0");
    RestoreDecoupledPath();
    auto base = Solve(options, progress, stop);
    if (!base.ok()) return base.status();
    const auto t0 = std::chrono::steady_clock::now();
    base->metrics.decoupled_objective = base->metrics.objective;
    // The decoupled result, when the outer steps found nothing better.
    const auto decoupled = [&](const std::string& why) {
      RestoreDecoupledPath();
      SolveResult result = *base;
      if (!why.empty()) result.metrics.warnings.push_back(why);
      result.metrics.diagnostics.total_ms += Ms(t0);
      return result;
    };
    auto start = StartOuter(options, progress, stop);
    if (!start.ok() && start.status().code() == StatusCode::kCancelled) return start.status();
    if (!start.ok()) {
      return decoupled("the time-aware path stage could not start (" + start.status().message() +
                       "); this is the decoupled result");
    }
    int accepted = 0;
    auto best = OuterSteps(options, std::move(start).value(), time_aware, progress, stop, &accepted);
    if (!best.ok()) return best.status();
    if (accepted == 0 && best->path.control_points == geometric_->path.control_points) return decoupled("");
    SM_RETURN_IF_ERROR(AdoptPath(options, *best));
    const auto tt = std::chrono::steady_clock::now();
    auto timing = SolveTiming(options, progress, stop);
    if (!timing.ok()) return timing.status();
    ClearanceReport clearance;
    const bool collisions = options.geometric.collision && !options.geometric.collision->empty();
    if (collisions) {
      clearance = CheckTrajectoryClearance(*model_, *options.geometric.collision,
                                           Trajectory{geometric_->path, timing->scaling}, nullptr);
    }
    auto finished = Finish(options, *timing, collisions ? &clearance : nullptr);
    if (!finished.ok()) return finished.status();
    SolveResult result = std::move(finished).value();
    SolveMetrics& m = result.metrics;
    if (collisions) {
      if (!m.clearance.clear() && base->metrics.collision_free()) {
        return decoupled("the time-aware path came closer than the margin at 1 kHz; this is the decoupled result");
      }
      if (!m.clearance.clear()) m.warnings.push_back(DescribeClearance(m.clearance));
    }
    // The outer steps time the path on a coarser grid: on the full one J may
    // come out above the decoupled result's (rare); that one is kept then.
    if (!(m.objective < base->metrics.objective) || (!m.feasible && base->metrics.feasible)) {
      return decoupled("");
    }
    m.outer_iterations = accepted;
    m.decoupled_objective = base->metrics.objective;
    m.diagnostics.geometric_ms = base->metrics.diagnostics.geometric_ms;
    m.diagnostics.geometric_iterations = base->metrics.diagnostics.geometric_iterations;
    m.diagnostics.timing_ms = Ms(tt);
    m.diagnostics.total_ms = base->metrics.diagnostics.total_ms + Ms(t0);
    return result;
  });
}

}  // namespace sketchmimic
