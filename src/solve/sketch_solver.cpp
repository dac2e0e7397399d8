#include "solve/sketch_solver.hpp"

#include "robot/stance.hpp"

#include <chrono>
#include <cmath>
#include <limits>

#include "core/guard.hpp"
#include "core/text.hpp"
#include "geometric/grow_path.hpp"
#include "geometric/resolution.hpp"
#include "solve/certificate.hpp"
#include "solve/collision_check.hpp"
#include "solve/pins.hpp"

namespace sketchmimic {

namespace {

double Ms(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - since).count();
}

// Options equal except for the weights a re-tune may change.
bool SameGeometryExceptAlpha(GeometricOptions a, const GeometricOptions& b) {
  a.alpha = b.alpha;
  return a == b;
}

bool SameTimingExceptWeights(TimingOptions a, const TimingOptions& b) {
  a.beta = b.beta;
  a.gamma = b.gamma;
  return a == b;
}

}  // namespace

Status ValidateSolveOptions(const SolveOptions& options) {
  SM_RETURN_IF_ERROR(ValidateGeometricOptions(options.geometric));
  // An obstacle the robot is inside in every pose: no motion keeps it clear.
  if (options.geometric.collision) SM_RETURN_IF_ERROR(options.geometric.collision->AlwaysCollidingStatus());
  SM_RETURN_IF_ERROR(ValidateTimingOptions(options.timing));
  return ValidateTimingWeights(options.timing.beta, options.timing.gamma);
}

SketchSolver::SketchSolver(std::shared_ptr<const RobotModel> model, std::vector<MimicTarget> targets,
                           SketchParameterization param)
    : model_(std::move(model)), targets_(std::move(targets)), param_(std::move(param)) {}

Expected<std::unique_ptr<SketchSolver>> SketchSolver::Create(std::shared_ptr<const RobotModel> model,
                                                             std::vector<MimicTarget> targets) {
  return GuardApi("preparing the solve", [&]() -> Expected<std::unique_ptr<SketchSolver>> {
    if (!model) return InvalidInput("no robot model");
    if (targets.empty()) return InvalidInput("no sketch to follow");
    SM_RETURN_IF_ERROR(CheckHasJoints(*model));
    SM_RETURN_IF_ERROR(ValidateTargets(*model, targets));
    auto param = ParameterizeTargets(targets);
    if (!param.ok()) return param.status();
    return std::unique_ptr<SketchSolver>(new SketchSolver(std::move(model), std::move(targets), std::move(param).value()));
  });
}

void SketchSolver::GrowFrom(const SketchSolver& earlier) {
  if (!earlier.geometric_ || earlier.model_->nq() != model_->nq()) return;
  grow_path_ = std::make_unique<JointPath>(earlier.geometric_->path);
  grow_param_ = std::make_unique<SketchParameterization>(earlier.param_);
  grow_reference_ = earlier.geometric_->reference_gradient;
}

Status SketchSolver::UseStoredPath(const JointPath& path, const SolveOptions& options) {
  return GuardApi("adopting the stored path", [&]() -> Status {
    SM_RETURN_IF_ERROR(ValidateSolveOptions(options));
    if (path.nq() != model_->nq() || path.basis.num_control_points() < BSplineBasis::kOrder ||
        path.control_points.rows() != path.basis.num_control_points() || !path.control_points.allFinite()) {
      return InvalidInput(StrFormat("the stored path has %d joints and %d control points; the robot has %d joints",
                                    path.nq(), static_cast<int>(path.control_points.rows()), model_->nq()));
    }
    for (int j = 0; j < model_->nq(); ++j) {
      const DofLimits& l = model_->limits()[j];
      const double lo = path.control_points.col(j).minCoeff(), hi = path.control_points.col(j).maxCoeff();
      if (lo < l.lower - 1e-9 || hi > l.upper + 1e-9) {
        return InvalidInput(StrFormat("the stored path leaves joint '%s''s limits [%g, %g]: it spans [%g, %g]",
                                      model_->DofName(j).c_str(), l.lower, l.upper, lo, hi));
      }
    }
    Reset();
    auto result = std::make_unique<GeometricResult>();
    result->path = path;
    geometric_mse_ = GeometricMse(*model_, targets_, param_, path);
    result->geometric_error = geometric_mse_;
    geometric_ = std::move(result);
    last_geometric_ = std::make_unique<GeometricOptions>(options.geometric);
    grown_ = false;
    competed_ = false;
    ++path_revision_;
    reach_warning_ =
        ReachWarning(*model_, targets_, param_, path, geometric_mse_, options.geometric.collision.get());
    return Status::Ok();
  });
}

double SketchSolver::path_objective() const {
  return geometric_ ? geometric_->objective : std::numeric_limits<double>::infinity();
}

void SketchSolver::Reset() {
  decoupled_geometric_.reset();
  last_geometric_.reset();
  last_timing_.reset();
  geometric_.reset();
  timing_solver_.reset();
  extra_collision_points_.clear();
}

Expected<int> SketchSolver::RunStageOne(const SolveOptions& options, bool warm, const ProgressCallback& progress,
                                        const StopToken& stop, double& ms, bool refit) {
  if (progress) progress(ProgressReport{SolveStage::kInitialization, 0, 0.0, 0.0, {}});
  const auto tg = std::chrono::steady_clock::now();
  GeometricOptions geometric = options.geometric;
  FitStart fit;
  fit.collision_points = extra_collision_points_;
  // A refinement starts where the last penalty rounds ended.
  if (!extra_collision_points_.empty() && geometric_) {
    geometric.collision_weight = std::max(geometric.collision_weight, geometric_->collision_weight);
  }
  // A refit of the dense check's is a step of the penalty continuation too.
  if (refit) geometric.settle_tolerance = std::max(geometric.settle_tolerance, kContinuationSettle);
  // Grown from the fit of the stroke's first part: its knots and count are
  // this stroke's, its configurations the earlier path's where they overlap.
  std::unique_ptr<JointPath> grown;
  if (!warm && grow_path_) {
    const BSplineBasis basis = PathBasis(targets_, param_, options.geometric);
    auto cp = GrowControlPoints(*model_, targets_, param_, basis, *grow_path_, *grow_param_);
    if (cp.ok()) grown = std::make_unique<JointPath>(JointPath{basis, std::move(cp).value()});
    grow_path_.reset();
    grow_param_.reset();
  }
  fit.path = warm ? &geometric_->path : grown.get();
  // A warm or grown start converges as far as the cold fit it comes from.
  if (warm) fit.reference_gradient = geometric_->reference_gradient;
  if (grown) fit.reference_gradient = grow_reference_;
  auto fitted = FitPath(*model_, targets_, param_, geometric, fit, progress, stop);
  if (!fitted.ok()) return fitted.status();
  geometric_ = std::make_unique<GeometricResult>(std::move(fitted).value());
  if (!warm) competed_ = false;
  if (!warm) grown_ = grown != nullptr;  // a warm re-run (alpha, collision points) keeps where the path came from
  ++path_revision_;
  last_geometric_ = std::make_unique<GeometricOptions>(options.geometric);
  geometric_mse_ = GeometricMse(*model_, targets_, param_, geometric_->path);
  // A property of the path alone (a beta/gamma re-tune reuses it).
  reach_warning_ =
      ReachWarning(*model_, targets_, param_, geometric_->path, geometric_mse_, options.geometric.collision.get());
  ms = Ms(tg);
  timing_solver_.reset();
  return geometric_->iterations;
}

Expected<int> SketchSolver::FitPathOnly(const SolveOptions& options, const ProgressCallback& progress,
                                        const StopToken& stop) {
  return GuardApi("fitting the path", [&]() -> Expected<int> {
    SM_RETURN_IF_ERROR(CheckPlannable(*model_));
    SM_RETURN_IF_ERROR(ValidateSolveOptions(options));
    RestoreDecoupledPath();
    const bool warm = geometric_ && last_geometric_ && SameGeometryExceptAlpha(*last_geometric_, options.geometric);
    if (warm && last_geometric_->alpha == options.geometric.alpha) return 0;
    double ms = 0.0;
    return RunStageOne(options, warm, progress, stop, ms);
  });
}

// A path whose joints all hold still (every stroke out of reach, the nearest
// pose at joint limits): there is no motion to time, and a scaling of it
// squeezes nothing into microseconds with jerks between its samples.
Status SketchSolver::CheckPathMoves() const {
  constexpr double kStill = 1e-6;  // rad or m over the whole path
  const Eigen::MatrixXd& cp = geometric_->path.control_points;
  if (cp.rows() == 0 || (cp.colwise().maxCoeff() - cp.colwise().minCoeff()).maxCoeff() > kStill) return Status::Ok();
  std::vector<std::string> points;
  for (const MimicTarget& t : targets_) points.push_back("'" + model_->links()[t.point.link].name + "'");
  return InvalidInput(StrFormat("the path does not move: the pose nearest to the stroke%s of %s holds still (the "
                                "robot stays %.3g m (RMS) from %s); nothing to time: draw within the robot's reach",
                                targets_.size() == 1 ? "" : "s", Join(points, ", ").c_str(), std::sqrt(geometric_mse_),
                                targets_.size() == 1 ? "it" : "them"));
}

int SketchSolver::TimingSegments(const SolveOptions& options) const {
  if (options.timing.segments > 0) return options.timing.segments;
  // The sketch's own pace sets the motion's duration.
  if (options.timing.tempo == Tempo::kSketch) {
    return DefaultTimingSegments(param_.duration(), geometric_->path.basis.num_control_points());
  }
  const bool torque = options.timing.torque_limits && model_->has_inertials();
  if (segments_path_ != path_revision_ || segments_torque_ != torque) {
    segments_ = SketchTimingSegments(model_, geometric_->path, param_.duration(), torque);
    segments_path_ = path_revision_;
    segments_torque_ = torque;
  }
  return segments_;
}

Status SketchSolver::PrepareStageTwo(const SolveOptions& options, double pace) {
  SM_RETURN_IF_ERROR(CheckPathMoves());
  const int segments = TimingSegments(options);
  TimingOptions timing = options.timing;
  timing.segments = segments;
  const auto t0 = std::chrono::steady_clock::now();
  SketchTiming sketch_timing = MakeSketchTiming(param_, segments);
  auto pins = PinsOnPath(*model_, targets_, param_, options.timing.pins);
  if (!pins.ok()) return pins.status();
  sketch_timing.pins = std::move(pins).value();
  auto solver = TimingSolver::Create(model_, geometric_->path, std::move(sketch_timing), timing, pace);
  if (!solver.ok()) return solver.status();
  timing_solver_ = std::move(solver).value();
  profile_.setup += Ms(t0);
  last_timing_ = std::make_unique<TimingOptions>(options.timing);
  return Status::Ok();
}

Expected<SolveResult> SketchSolver::Solve(const SolveOptions& options, const ProgressCallback& progress,
                                          const StopToken& stop, const PathReadyCallback& path_ready) {
  return GuardApi("solving", [&]() -> Expected<SolveResult> {
    const auto t0 = std::chrono::steady_clock::now();
    // Everything is checked before anything is allocated or solved.
    SM_RETURN_IF_ERROR(CheckPlannable(*model_));
    SM_RETURN_IF_ERROR(ValidateSolveOptions(options));
    // Keeping the sketch's own pace makes the motion as long as the sketch.
    if (options.timing.tempo == Tempo::kSketch && param_.duration() > options.timing.max_duration) {
      return InvalidInput(StrFormat("the sketch lasts %.6g s and its own pace keeps that, more than the %.6g s "
                                    "allowed (the max duration setting)",
                                    param_.duration(), options.timing.max_duration));
    }
    SM_RETURN_IF_ERROR(PinsOnPath(*model_, targets_, param_, options.timing.pins).status());
    RestoreDecoupledPath();
    profile_ = {};
    const bool cached = geometric_ && last_geometric_;
    const bool warm_path = cached && SameGeometryExceptAlpha(*last_geometric_, options.geometric);
    const bool reuse_path = warm_path && last_geometric_->alpha == options.geometric.alpha;
    const bool reuse_timing =
        reuse_path && timing_solver_ && last_timing_ && SameTimingExceptWeights(*last_timing_, options.timing);
    double geometric_ms = 0.0;
    int geometric_iterations = 0;
    if (!reuse_path) {
      auto iterations = RunStageOne(options, warm_path, progress, stop, geometric_ms);
      if (!iterations.ok()) return iterations.status();
      geometric_iterations = *iterations;
      if (path_ready) path_ready(*this);
    }
    if (!reuse_timing) {
      pace_ = 1.0;
      SM_RETURN_IF_ERROR(PrepareStageTwo(options, pace_));
    }
    const auto tt = std::chrono::steady_clock::now();
    auto timing = SolveTiming(options, progress, stop);
    if (!timing.ok()) return timing.status();
    ClearanceReport clearance;
    int collision_refinements = 0;
    if (options.geometric.collision && !options.geometric.collision->empty()) {
      auto cleared = KeepClearDensely(options, std::move(*timing), &clearance, &collision_refinements, progress, stop);
      if (!cleared.ok()) return cleared.status();
      timing = std::move(cleared);
    }
    const auto tf = std::chrono::steady_clock::now();
    auto finished = Finish(options, *timing, clearance.checked ? &clearance : nullptr);
    if (!finished.ok()) return finished.status();
    SolveResult result = std::move(finished).value();
    profile_.finish += Ms(tf);
    if (geometric_->balance_checked) {
      result.metrics.diagnostics.stage1_com_margin = geometric_->com_margin;
      result.metrics.diagnostics.balance_rounds = geometric_->balance_rounds;
    }
    if (clearance.checked) {
      result.metrics.diagnostics.collision_refinements = collision_refinements;
      result.metrics.diagnostics.stage1_clearance = geometric_->clearance;
      result.metrics.diagnostics.collision_rounds = geometric_->collision_rounds;
      if (!clearance.clear()) result.metrics.warnings.push_back(DescribeClearance(clearance));
      // A property of the path alone: a beta/gamma re-tune reuses it.
      if (gave_way_path_ != path_revision_) {
        gave_way_ = GaveWayWarning(*model_, *options.geometric.collision, targets_, param_, geometric_->path);
        gave_way_path_ = path_revision_;
      }
      // Where it gave way to keep clear: said only of a result that is clear.
      if (!gave_way_.empty() && clearance.clear()) result.metrics.warnings.push_back(gave_way_);
    }
    SolveMetrics& m = result.metrics;
    m.diagnostics.geometric_ms = geometric_ms;
    m.diagnostics.timing_ms = Ms(tt);
    m.diagnostics.stage2 = profile_;
    m.diagnostics.total_ms = Ms(t0);
    m.diagnostics.geometric_iterations = geometric_iterations;
    m.diagnostics.geometric_warm = !reuse_path && warm_path;
    m.diagnostics.geometric_grown = grown_;
    m.diagnostics.geometric_competed = competed_;
    m.diagnostics.timing_warm = reuse_timing;
    return result;
  });
}

Expected<SolveResult> SketchSolver::Preview(const SolveOptions& options, const StopToken& stop) const {
  return GuardApi("previewing", [&]() -> Expected<SolveResult> {
    const auto t0 = std::chrono::steady_clock::now();
    if (!geometric_) return InvalidInput("no path to preview: fit the path first");
    SM_RETURN_IF_ERROR(ValidateSolveOptions(options));
    constexpr double kPreviewCheckHz = 100.0;
    TimingOptions timing = options.timing;
    timing.jerk_limits = false;
    timing.smooth_profile = false;
    timing.max_refinements = 0;
    timing.uniform_slowdown = false;
    timing.check_rate_hz = kPreviewCheckHz;
    // A quarter of stage 2's grid: a quarter of the cost, durations within
    // about 1 % of the jerk-free timing on the full grid (planar4 bench).
    constexpr int kCoarsening = 4, kMinSegments = 25;
    const int segments = TimingSegments(options);
    const auto time_on = [&](int k) -> Expected<TimingResult> {
      timing.segments = k;
      auto solver = TimingSolver::Create(model_, geometric_->path, MakeSketchTiming(param_, k), timing);
      if (!solver.ok()) return solver.status();
      return (*solver)->Solve(timing.beta, timing.gamma, {}, stop);
    };
    SM_RETURN_IF_ERROR(CheckPathMoves());
    auto timed = time_on(std::max(kMinSegments, segments / kCoarsening));
    // A coarse node can land where the limits allow no motion at all (a
    // gravity torque over its limit that the motion itself carries the arm
    // through): the full grid then decides.
    if (!timed.ok() && timed.status().code() == StatusCode::kInfeasible) timed = time_on(segments);
    if (!timed.ok()) return timed.status();
    SolveResult result;
    result.trajectory = Trajectory{geometric_->path, timed->scaling};
    SolveMetrics& m = result.metrics;
    m.preview = true;
    m.feasible = false;
    m.ratios = timed->ratios;
    m.geometric_mse = geometric_mse_;
    m.temporal_mse = TemporalMse(param_, timed->scaling);
    m.duration = timed->scaling.duration();
    m.sketch_duration = param_.duration();
    m.torque_checked = timing.torque_limits && model_->has_inertials();
    m.balance_checked = m.torque_checked && model_->stance();
    m.diagnostics.timing_iterations = timed->iterations;
    m.control_points = geometric_->path.basis.num_control_points();
    m.diagnostics.geometric_status = geometric_->status;
    m.diagnostics.timing_status = timed->status;
    m.tempo = timing.tempo;
    if (!reach_warning_.empty()) m.warnings.push_back(reach_warning_);
    m.diagnostics.timing_ms = m.diagnostics.total_ms = Ms(t0);
    m = WithObjective(m, timing.beta, timing.gamma);
    return result;
  });
}

Expected<TimingResult> SketchSolver::SolveTiming(const SolveOptions& options, const ProgressCallback& progress,
                                                 const StopToken& stop) {
  const auto add = [&](const TimingResult& t) {
    profile_.rounds += t.rounds_ms;
    profile_.check += t.check_ms;
    profile_.certificate += t.certificate_ms;
  };
  auto timing = timing_solver_->Solve(options.timing.beta, options.timing.gamma, progress, stop);
  if (timing.ok()) add(*timing);
  if (options.timing.tempo != Tempo::kSketch || !timing.ok()) return timing;
  // Starting and stopping at rest (and a profile that cannot follow the
  // sketch's speed exactly) lose time against the sketch: a slightly higher
  // pace makes it up where the limits allow, so a feasible sketch keeps its
  // duration. Duration falls about as the pace rises.
  const double target = param_.duration();
  double pace = pace_;
  for (int round = 0; round < 3; ++round) {
    const double ratio = timing->scaling.duration() / target;
    if (std::abs(ratio - 1.0) < 2e-3 || (ratio > 1.0 && pace >= kMaxPace)) break;
    const double next = std::clamp(pace * ratio, 1.0, kMaxPace);
    if (std::abs(next - pace) < 1e-4) break;
    SM_RETURN_IF_ERROR(PrepareStageTwo(options, next));
    auto faster = timing_solver_->Solve(options.timing.beta, options.timing.gamma, progress, stop);
    if (!faster.ok()) return faster.status();
    add(*faster);
    pace = next;
    timing = std::move(faster);
  }
  pace_ = pace;
  return timing;
}

Expected<TimingResult> SketchSolver::KeepClearDensely(const SolveOptions& options, TimingResult timing,
                                                     ClearanceReport* report, int* rounds,
                                                     const ProgressCallback& progress, const StopToken& stop) {
  constexpr int kCollisionRounds = 3;
  const CollisionWorld& world = *options.geometric.collision;
  for (*rounds = 0;; ++*rounds) {
    std::vector<double> s;
    const auto tc = std::chrono::steady_clock::now();
    *report = timing.certified_samples
                  ? CheckSampledClearance(*model_, world, *timing.certified_samples, timing.scaling, &s)
                  : CheckTrajectoryClearance(*model_, world, Trajectory{geometric_->path, timing.scaling}, &s);
    profile_.clearance += Ms(tc);
    if (report->clear() || *rounds == kCollisionRounds) return timing;
    // Collision points where the check failed, and halfway to their neighbours.
    for (double v : s) extra_collision_points_.push_back(v);
    double ms = 0.0;
    auto iterations = RunStageOne(options, /*warm=*/true, progress, stop, ms, /*refit=*/true);
    if (!iterations.ok()) return iterations.status();
    profile_.refit += ms;
    SM_RETURN_IF_ERROR(PrepareStageTwo(options, pace_));
    auto retimed = SolveTiming(options, progress, stop);
    if (!retimed.ok()) return retimed.status();
    timing = std::move(*retimed);
  }
}

namespace {

// "slowed uniformly to 99.6 % of stage 2's speed: its timing broke balance
// 1.0278 (ZMP, friction and yaw at 0.605 s), which its rows do not model".
std::string SlowdownWarning(const RobotModel& model, const TimingResult& timing) {
  LimitKind worst = kDynamicLimits[0];
  for (const LimitKind kind : kDynamicLimits) {
    if (timing.slowed_from[kind].ratio > timing.slowed_from[worst].ratio) worst = kind;
  }
  const LimitExtreme& e = timing.slowed_from[worst];
  std::string what = StrFormat("%s %.4f", LimitKindName(worst), e.ratio);
  if (worst == LimitKind::kBalance) {
    what += StrFormat(" (ZMP, friction and yaw at %.3f s)", e.time);
  } else {
    what += StrFormat(" (%s at %.3f s)", e.joint >= 0 ? model.DofName(e.joint).c_str() : "-", e.time);
  }
  const std::vector<bool> legs = StanceChainJoints(model);
  const bool leg = worst == LimitKind::kTorque && e.joint >= 0 && e.joint < static_cast<int>(legs.size()) && legs[e.joint];
  const char* why = worst == LimitKind::kBalance ? "which stage 2's rows leave free (the feet's yaw)"
                    : leg                        ? "which stage 2's rows leave free (a leg carrying the body)"
                                                 : "which refinement did not close";
  return StrFormat("slowed uniformly to %.1f %% of stage 2's speed: its timing broke %s, %s", 100.0 * timing.slowdown,
                   what.c_str(), why);
}

}  // namespace

Expected<SolveResult> SketchSolver::Finish(const SolveOptions& options, const TimingResult& timing,
                                           const ClearanceReport* clearance) const {
  SolveResult result;
  result.trajectory = Trajectory{geometric_->path, timing.scaling};
  // The verdict is the certificate's (solve/certificate.hpp), the code
  // `sketchmimic check` runs, never the timing stage's own claim.
  CertificateOptions certify;
  certify.tolerance = options.timing.feasibility_tolerance;
  certify.torque = options.timing.torque_limits;
  // The timing stage's check of the same samples is reused, unless it left
  // out the balance the certificate judges (--no-balance).
  const bool same_limits = !(model_->stance() && !model_->stance()->settings.balance);
  auto certificate = CertifyTrajectory(*model_, result.trajectory, certify, clearance,
                                       timing.certified && same_limits ? &*timing.certified : nullptr);
  if (!certificate.ok()) return certificate.status();
  SolveMetrics& m = result.metrics;
  m.ratios = certificate->limits.ratios;
  m.agreement = certificate->limits.agreement;
  m.feasible = certificate->feasible();
  if (clearance) m.clearance = certificate->clearance;
  m.geometric_mse = geometric_mse_;
  m.temporal_mse = TemporalMse(param_, timing.scaling);
  m.duration = timing.scaling.duration();
  m.sketch_duration = param_.duration();
  m.torque_checked = options.timing.torque_limits && model_->has_inertials();
  m.balance_checked = m.torque_checked && model_->stance();
  m.diagnostics.timing_iterations = timing.iterations;
  m.diagnostics.timing_refinements = timing.refinements;
  m.control_points = geometric_->path.basis.num_control_points();
  m.diagnostics.geometric_status = geometric_->status;
  m.diagnostics.timing_status = timing.status;
  m.jerk_limited = timing.jerk_limited;
  m.tempo = options.timing.tempo;
  m.jerk_free_duration = timing.jerk_free_duration;
  BindingReport binding = AnalyzeBinding(*model_, result.trajectory, m.torque_checked);
  m.binding = binding.summary;
  result.binding = std::move(binding.points);
  // A sketch out of reach is followed as closely as the robot can, and a
  // path with too few control points as closely as it can bend; say which.
  if (!reach_warning_.empty()) m.warnings.push_back(reach_warning_);
  // A uniform slowdown leaves no limit binding: say what it was for.
  if (timing.slowdown < 1.0) m.warnings.push_back(SlowdownWarning(*model_, timing));
  // Strokes of different lengths are never cut silently.
  const std::string spans = TimeSpanWarning(*model_, targets_);
  if (!spans.empty()) m.warnings.push_back(spans);
  if (!options.timing.pins.empty()) {
    auto on_path = PinsOnPath(*model_, targets_, param_, options.timing.pins);
    if (!on_path.ok()) return on_path.status();
    m.pins = PinOutcomes(*model_, targets_, options.timing.pins, *on_path, timing.scaling, timing.pin_earliest);
    for (std::string& w : PinWarnings(*model_, targets_, m.pins)) m.warnings.push_back(std::move(w));
  }
  m = WithObjective(m, options.timing.beta, options.timing.gamma);
  return result;
}

}  // namespace sketchmimic
