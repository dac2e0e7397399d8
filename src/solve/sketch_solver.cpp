#include "solve/sketch_solver.hpp"

#include "core/guard.hpp"

#include <chrono>
#include <cmath>

namespace sketchmimic {

namespace {

double Ms(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - since).count();
}

bool SameGeometryExceptAlpha(const GeometricOptions& a, const GeometricOptions& b) {
  return a.control_points == b.control_points && a.collocation_points == b.collocation_points &&
         a.knots.epsilon == b.knots.epsilon && a.knots.step == b.knots.step && a.knots.samples == b.knots.samples &&
         a.curvature_knots == b.curvature_knots && a.ik_seeds == b.ik_seeds && a.seed == b.seed &&
         a.hessian == b.hessian && a.max_iterations == b.max_iterations && a.tolerance == b.tolerance &&
         a.solver == b.solver;
}

bool SameTimingExceptWeights(const TimingOptions& a, const TimingOptions& b) {
  return a.segments == b.segments && a.torque_limits == b.torque_limits && a.max_refinements == b.max_refinements &&
         a.check_rate_hz == b.check_rate_hz && a.feasibility_tolerance == b.feasibility_tolerance &&
         a.max_iterations == b.max_iterations && a.time_optimal_solver == b.time_optimal_solver &&
         a.temporal_solver == b.temporal_solver && a.objective_tolerance == b.objective_tolerance &&
         a.max_duration == b.max_duration && a.uniform_slowdown == b.uniform_slowdown;
}

}  // namespace

SketchTiming MakeSketchTiming(const SketchParameterization& param, int segments) {
  SketchTiming timing;
  timing.duration = param.duration();
  timing.normalized.resize(segments + 1);
  timing.initial_speed.resize(segments + 1);
  const double h = 1.0 / segments;
  for (int i = 0; i <= segments; ++i) {
    const double s = i * h;
    timing.normalized[i] = param.TimeAt(s) / param.duration();
    const double dt_ds = param.AverageTimeDerivative(s, 2.0 * h);
    timing.initial_speed[i] = dt_ds > 0.0 ? 1.0 / dt_ds : 1.0 / param.duration();
  }
  timing.normalized.front() = 0.0;
  timing.normalized.back() = 1.0;
  return timing;
}

namespace {

// eq. 3 as a weighted mean over the mimicked points (m^2).
double GeometricMse(const RobotModel& model, const std::vector<PathTarget>& targets, const SketchParameterization& param,
                    const JointPath& path) {
  RobotData data(model);
  double weight_sum = 0.0;
  for (const PathTarget& t : targets) weight_sum += param.weights()[t.sketch];
  return GeometricError(model, data, targets, param, path, 1001) / std::max(weight_sum, 1e-300);
}

// eq. 4 on 1001 uniform parameters (s^2).
double TemporalMse(const SketchParameterization& param, const TimeScaling& scaling) {
  const int samples = 1001;
  std::vector<double> normalized(samples);
  for (int i = 0; i < samples; ++i) normalized[i] = param.TimeAt(static_cast<double>(i) / (samples - 1)) / param.duration();
  return RelativeTemporalError(scaling, normalized);
}

}  // namespace

SolveMetrics ComputeMetrics(const RobotModel& model, const std::vector<PathTarget>& targets,
                            const SketchParameterization& param, const Trajectory& trajectory, bool check_torque,
                            double tolerance) {
  SolveMetrics m;
  m.geometric_mse = GeometricMse(model, targets, param, trajectory.path);
  m.temporal_mse = TemporalMse(param, trajectory.scaling);
  m.duration = trajectory.duration();
  m.sketch_duration = param.duration();
  m.torque_checked = check_torque && model.has_inertials;
  const FeasibilityReport report = CheckTrajectory(model, trajectory, 1000.0, m.torque_checked);
  m.ratios = report.ratios;
  m.feasible = report.Feasible(tolerance);
  return m;
}

SketchSolver::SketchSolver(std::shared_ptr<const RobotModel> model, std::vector<SketchTarget> targets,
                           SketchParameterization param)
    : model_(std::move(model)), targets_(std::move(targets)), param_(std::move(param)) {
  for (size_t k = 0; k < targets_.size(); ++k) path_targets_.push_back(PathTarget{targets_[k].point, static_cast<int>(k)});
}

Expected<std::unique_ptr<SketchSolver>> SketchSolver::Create(std::shared_ptr<const RobotModel> model,
                                                             std::vector<SketchTarget> targets) {
  return GuardApi("preparing the solve", [&]() -> Expected<std::unique_ptr<SketchSolver>> {
    if (!model) return InvalidInput("no robot model");
    if (targets.empty()) return InvalidInput("no sketch to follow");
    if (model->nq() == 0) {
      return InvalidInput("robot '" + model->name + "' has no movable joints: there is no motion to plan");
    }
    std::vector<const Sketch*> sketches;
    std::vector<double> weights;
    for (const SketchTarget& t : targets) {
      SM_RETURN_IF_ERROR(ValidatePoint(*model, t.point));
      sketches.push_back(&t.sketch);
      weights.push_back(t.weight);
    }
    auto param = SketchParameterization::Create(sketches, weights);
    if (!param.ok()) return param.status();
    return std::unique_ptr<SketchSolver>(new SketchSolver(std::move(model), std::move(targets), std::move(param).value()));
  });
}

void SketchSolver::Reset() {
  last_geometric_.reset();
  last_timing_.reset();
  geometric_.reset();
  timing_solver_.reset();
}

Expected<SolveResult> SketchSolver::Solve(const SolveOptions& options, const ProgressCallback& progress,
                                          const StopToken& stop) {
  return GuardApi("solving", [&]() -> Expected<SolveResult> {
    const auto t0 = std::chrono::steady_clock::now();
    if (!model_->has_acceleration_limits) {
      return InvalidInput("robot '" + model_->name + "' has no acceleration limits (write " +
                          (model_->source_path.empty() ? std::string("NAME.limits.json") : model_->source_path) +
                          "'s limits sidecar NAME.limits.json, or pass --limits)");
    }
    // Checked before anything is allocated for them (TimingSolver::Create checks the rest).
    if (options.timing.segments < 0 || options.timing.segments > kMaxTimingSegments) {
      return InvalidInput("time segments must be 0 (automatic) or 2.." + std::to_string(kMaxTimingSegments) +
                          ", got " + std::to_string(options.timing.segments));
    }
    const bool reuse_path = geometric_ && last_geometric_ && SameGeometryExceptAlpha(*last_geometric_, options.geometric) &&
                            last_geometric_->alpha == options.geometric.alpha;
    const bool warm_path = geometric_ && last_geometric_ && SameGeometryExceptAlpha(*last_geometric_, options.geometric);
    const bool reuse_timing = reuse_path && timing_solver_ && last_timing_ &&
                              SameTimingExceptWeights(*last_timing_, options.timing);
    double geometric_ms = 0.0;
    int geometric_iterations = 0;
    if (!reuse_path) {
      if (progress) progress(ProgressReport{SolveStage::kInitialization, 0, 0.0, 0.0});
      const auto tg = std::chrono::steady_clock::now();
      auto fitted = FitPath(*model_, path_targets_, param_, options.geometric, warm_path ? &geometric_->path : nullptr,
                            progress, stop);
      if (!fitted.ok()) return fitted.status();
      geometric_ = std::make_unique<GeometricResult>(std::move(fitted).value());
      last_geometric_ = std::make_unique<GeometricOptions>(options.geometric);
      geometric_mse_ = GeometricMse(*model_, path_targets_, param_, geometric_->path);
      geometric_ms = Ms(tg);
      geometric_iterations = geometric_->iterations;
      timing_solver_.reset();
    }
    if (!reuse_timing) {
      const int segments = options.timing.segments > 0
                               ? options.timing.segments
                               : DefaultTimingSegments(param_.duration(), geometric_->path.basis.num_control_points());
      auto solver = TimingSolver::Create(model_, geometric_->path, MakeSketchTiming(param_, segments), options.timing);
      if (!solver.ok()) return solver.status();
      timing_solver_ = std::move(solver).value();
      last_timing_ = std::make_unique<TimingOptions>(options.timing);
    }
    const auto tt = std::chrono::steady_clock::now();
    auto timing = timing_solver_->Solve(options.timing.beta, options.timing.gamma, progress, stop);
    if (!timing.ok()) return timing.status();
    const double timing_ms = Ms(tt);
    auto result = Finish(options, geometric_->path, *timing);
    if (!result.ok()) return result;
    SolveMetrics& m = result->metrics;
    m.geometric_ms = geometric_ms;
    m.timing_ms = timing_ms;
    m.total_ms = Ms(t0);
    m.geometric_iterations = geometric_iterations;
    m.timing_iterations = timing->iterations;
    m.timing_refinements = timing->refinements;
    m.geometric_warm = !reuse_path && warm_path;
    m.timing_warm = reuse_timing;
    m.geometric_status = geometric_->solver_status;
    m.timing_status = timing->solver_status;
    return result;
  });
}

Expected<SolveResult> SketchSolver::Finish(const SolveOptions& options, const JointPath& path,
                                           const TimingResult& timing) {
  SolveResult result;
  result.trajectory = Trajectory{path, timing.scaling};
  SolveMetrics& m = result.metrics;
  m.geometric_mse = geometric_mse_;
  m.temporal_mse = TemporalMse(param_, timing.scaling);
  m.duration = timing.scaling.duration();
  m.sketch_duration = param_.duration();
  m.ratios = timing.ratios;  // from the stage's own dense 1 kHz check
  m.feasible = timing.feasible;
  m.torque_checked = options.timing.torque_limits && model_->has_inertials;
  // A sketch mostly out of reach is followed as closely as the robot can; say so.
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  for (const SketchTarget& t : targets_) {
    for (const Eigen::Vector3d& x : t.sketch.x) {
      lo = lo.cwiseMin(x);
      hi = hi.cwiseMax(x);
    }
  }
  const double extent = (hi - lo).norm(), rms = std::sqrt(m.geometric_mse);
  if (rms > std::max(0.05, 0.1 * extent)) {
    char buffer[200];
    std::snprintf(buffer, sizeof(buffer),
                  "the robot stays %.3g m (RMS) from the sketch, which spans %.3g m: much of it is out of reach", rms,
                  extent);
    m.warnings.push_back(buffer);
  }
  return result;
}

}  // namespace sketchmimic
