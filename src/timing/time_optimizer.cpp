#include "timing/time_optimizer.hpp"

#include "robot/stance.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <optional>

#include "core/guard.hpp"
#include "core/text.hpp"
#include "timing/constraints/piecewise_rows.hpp"
#include "timing/solvers/piecewise_rounds.hpp"
#include "timing/solvers/reachability.hpp"
#include "timing/solvers/smooth_rounds.hpp"

namespace sketchmimic {

namespace {

double Ms(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - since).count();
}

}  // namespace

int DefaultTimingSegments(double sketch_duration, int num_control_points) {
  // Fine enough that the time-optimal duration is within ~0.5% of the
  // continuous optimum (measured against TOPP-RA on a 2000-point grid).
  const double by_time = 40.0 * sketch_duration;
  const double by_path = 12.0 * num_control_points;
  return static_cast<int>(std::clamp(std::max(by_time, by_path), 100.0, 1000.0));
}

int SketchTimingSegments(std::shared_ptr<const RobotModel> model, const JointPath& path, double sketch_duration,
                         bool torque) {
  const int ncp = path.basis.num_control_points();
  const int by_sketch = DefaultTimingSegments(sketch_duration, ncp), by_path = DefaultTimingSegments(0.0, ncp);
  if (by_sketch <= by_path || !model || path.nq() != model->nq()) return by_sketch;
  auto rows = PiecewiseRows::Create(std::move(model), path, by_path, sketch_duration, torque);
  if (!rows.ok()) return by_sketch;
  Reachability reach(*rows);
  const Eigen::VectorXd fastest = reach.TimeOptimal();
  if (fastest.size() == 0 || !fastest.allFinite() || !(fastest.minCoeff() > 0.0)) return by_sketch;
  const double duration = ScalingFromScaledSpeeds(fastest, rows->t_ref()).duration();
  if (!(duration > 0.0) || !std::isfinite(duration)) return by_sketch;
  // Half the sketch's own density stays: the relative timing is the
  // sketch's, and fewer nodes than that lost up to 7 % of the objective on
  // the TX90L's long bench strokes.
  return std::max(DefaultTimingSegments(std::min(sketch_duration, 2.0 * duration), ncp),
                  DefaultTimingSegments(0.5 * sketch_duration, ncp));
}

double RelativeTemporalError(const TimeScaling& scaling, const std::vector<double>& normalized) {
  const int m = static_cast<int>(normalized.size());
  if (m < 2 || scaling.empty()) return 0.0;
  const double tf = scaling.duration();
  double sum = 0.0;
  for (int i = 0; i < m; ++i) {
    const double s = static_cast<double>(i) / (m - 1);
    const double r = scaling.TimeAt(s) - normalized[i] * tf;
    sum += (i == 0 || i == m - 1 ? 0.5 : 1.0) * r * r;
  }
  return sum / (m - 1);
}

const char* TimingStatusName(TimingStatus status) {
  switch (status) {
    case TimingStatus::kTimeOptimal: return "time_optimal";
    case TimingStatus::kConverged: return "converged";
    case TimingStatus::kNotConverged: return "not_converged";
  }
  return "unknown";
}

Status ValidateTimingOptions(const TimingOptions& options) {
  if (options.segments < 0 || options.segments > kMaxTimingSegments) {
    return InvalidInput("time segments must be 0 (automatic) or 2.." + std::to_string(kMaxTimingSegments) + ", got " +
                        std::to_string(options.segments));
  }
  if (!(options.max_duration > 0.0)) return InvalidInput("max duration must be > 0 s");
  if (options.max_iterations < 1) return InvalidInput("max_iterations must be >= 1");
  if (options.max_refinements < 0) return InvalidInput("max_refinements must be >= 0");
  if (!(options.check_rate_hz >= 1.0 && options.check_rate_hz <= 1e5)) {
    return InvalidInput("the dense check rate must be in [1, 100000] Hz");
  }
  if (!(options.feasibility_tolerance >= 0.0 && options.feasibility_tolerance < 1.0)) {
    return InvalidInput("the feasibility tolerance must be in [0, 1)");
  }
  if (options.pins.size() > kMaxPins) {
    return InvalidInput(StrFormat("at most %zu pins, got %zu", kMaxPins, options.pins.size()));
  }
  for (size_t p = 0; p < options.pins.size(); ++p) {
    const PosePin& pin = options.pins[p];
    if (!(std::isfinite(pin.time) && pin.time >= 0.0 && pin.time <= options.max_duration)) {
      return InvalidInput(StrFormat("pin %zu: its time must be a number of seconds in [0, %g] (the max duration), got %g",
                                    p + 1, options.max_duration, pin.time));
    }
    if (pin.target < 0 || pin.sample < 0) return InvalidInput(StrFormat("pin %zu: point and sample must be >= 0", p + 1));
  }
  return Status::Ok();
}

const char* TempoName(Tempo tempo) {
  switch (tempo) {
    case Tempo::kRelative: return "relative";
    case Tempo::kSketch: return "sketch";
  }
  return "unknown";
}

Status ValidateTimingWeights(double beta, double gamma) {
  if (!std::isfinite(beta) || beta < 0.0) return InvalidInput("beta must be a finite number >= 0");
  if (!std::isfinite(gamma) || gamma < 0.0) return InvalidInput("gamma must be a finite number >= 0");
  if (beta == 0.0 && gamma == 0.0) return InvalidInput("beta and gamma cannot both be 0 (nothing to optimize)");
  return Status::Ok();
}

// The path's jerk-free rows with the reachability passes over them (the time
// unit, the jerk-free optimum and the sketch-tempo guess come from them), the
// rounds of the discretization in use, and the last result.
class TimingSolver::Impl {
 public:
  Impl(std::shared_ptr<const RobotModel> m, JointPath p, SketchTiming t, const TimingOptions& o, PiecewiseRows r)
      : model(std::move(m)), path(std::move(p)), timing(std::move(t)), options(o), rows(std::move(r)), reach(rows) {}

  std::shared_ptr<const RobotModel> model;
  JointPath path;
  SketchTiming timing;
  TimingOptions options;
  bool torque = false;
  PiecewiseRows rows;
  Reachability reach;
  std::unique_ptr<RoundSolver> rounds;
  SmoothRounds* smooth = nullptr;  // rounds, when jerk-limited
  // The last result and its weights: the same weights again give it back.
  std::optional<TimingResult> last_result;
  double last_beta = -1.0, last_gamma = -1.0;

  // Adds the worst violating state of each segment as a constraint point;
  // returns how many were new.
  Expected<int> Refine(const FeasibilityReport& report) {
    std::map<int, std::pair<double, double>> worst;  // segment -> (ratio, lambda)
    const double h = rows.ds();
    for (size_t v = 0; v < report.violations.size(); ++v) {
      const PathState& st = report.violations[v];
      const double lambda = std::clamp((st.s - (st.segment - 1) * h) / h, 0.0, 1.0);
      auto it = worst.find(st.segment);
      if (it == worst.end() || report.violation_ratios[v] > it->second.first) {
        worst[st.segment] = {report.violation_ratios[v], lambda};
      }
    }
    RobotData data(*model);
    PathConstraints& constraints = rounds->constraints();
    const int before = constraints.num_points();
    for (const auto& [segment, rl] : worst) SM_RETURN_IF_ERROR(constraints.AddPoint(segment, rl.second, data));
    return constraints.num_points() - before;
  }

  // Last resort when refinement did not close the gap (rare: a few ppm over a
  // limit after every round; or, standing, a limit the rows leave free: the
  // feet's yaw, a leg's torque): slows the whole profile down uniformly. The
  // relative timing is unchanged; velocities fall with sqrt(f), accelerations
  // and the inertial part of the torques with f, jerks with f^(3/2).
  Status UniformSlowdown(TimingResult& result, const StopToken& stop) {
    const double tolerance = options.feasibility_tolerance;
    if (!result.feasible) result.slowed_from = result.ratios;
    TimingResult before;  // the infeasible timing the last step slowed
    double last = 1.0;
    const auto slowed = [&](const TimingResult& from, double f, TimingResult& to) -> Status {
      to = from;
      to.scaling = from.scaling.Scaled(f);
      to.slowdown = from.slowdown * std::sqrt(f);
      const FeasibilityReport report =
          CheckTrajectory(*model, Trajectory{path, to.scaling}, options.check_rate_hz, torque);
      return Verdict(report, to);
    };
    for (int slow = 0; !result.feasible && result.ratios.position_excess <= 1e-9 && slow < 30; ++slow) {
      if (stop.stop_requested()) return Status(StatusCode::kCancelled, "solve cancelled");
      const double worst = result.ratios.Max();
      if (!std::isfinite(worst) || worst <= 0.0) break;
      last = std::clamp(1.0 / (worst * (1.0 + 0.25 * tolerance)), 0.5, 0.9995);
      before = result;
      SM_RETURN_IF_ERROR(slowed(before, last, result));
    }
    // A ratio with a static part (gravity's torque, the resting ZMP) falls
    // slower than the step assumed, so the last step can overshoot: halve
    // the gap to the infeasible timing three times, keeping the fastest that
    // passes (the balance's 1.70 came down to 0.77 in one step).
    if (result.feasible && last < 0.98) {
      double lo = last, hi = 1.0;
      for (int b = 0; b < 3; ++b) {
        if (stop.stop_requested()) return Status(StatusCode::kCancelled, "solve cancelled");
        const double mid = 0.5 * (lo + hi);
        TimingResult trial;
        SM_RETURN_IF_ERROR(slowed(before, mid, trial));
        if (trial.feasible) {
          result = std::move(trial);
          lo = mid;
        } else {
          hi = mid;
        }
      }
    }
    return Status::Ok();
  }

  // The final verdict: the dense check and the certificate's own samples
  // (what they imply between them too), so that a result the stage calls
  // feasible is one the certificate calls feasible.
  Status Verdict(const FeasibilityReport& report, TimingResult& result) const {
    auto samples = CertificateSamples(*model, Trajectory{path, result.scaling});
    if (!samples.ok()) return samples.status();
    result.certified_samples = std::make_shared<const SampledTrajectory>(std::move(samples).value());
    result.certified = CheckSamples(*model, *result.certified_samples, torque);
    result.ratios = report.ratios;
    result.ratios.Merge(result.certified->ratios);
    result.feasible = report.Feasible(options.feasibility_tolerance) &&
                      result.certified->Feasible(options.feasibility_tolerance);
    return Status::Ok();
  }
};

TimingSolver::TimingSolver(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
TimingSolver::~TimingSolver() = default;
int TimingSolver::segments() const { return impl_->rows.segments(); }
const JointPath& TimingSolver::path() const { return impl_->path; }
bool TimingSolver::jerk_limited() const { return impl_->smooth != nullptr; }
void TimingSolver::ResetWarmStart() {
  impl_->rounds->ResetWarmStart();
  impl_->last_result.reset();
}

Expected<Eigen::MatrixXd> TimingSolver::ObjectiveGradient(double beta, double gamma) {
  return GuardApi("the timing's gradient in the path", [&]() -> Expected<Eigen::MatrixXd> {
    Impl& d = *impl_;
    if (!d.smooth) return InvalidInput("the timing's gradient in the path needs a jerk-limited time scaling");
    if (!d.smooth->solved() || !d.last_result) return InvalidInput("the timing has not been solved");
    if (d.options.tempo == Tempo::kSketch) return InvalidInput("tempo 'sketch' has no weighted objective");
    // SolveSmoothRound minimizes F = (beta f_t + gamma t_f) / (gamma t_ref + beta t_ref^2)
    // with beta > 0, and F = t_f / t_ref with beta = 0.
    const double t_ref = d.rows.t_ref();
    const bool temporal = beta > 0.0 && !d.timing.normalized.empty();
    const double units = temporal ? gamma * t_ref + beta * t_ref * t_ref : gamma * t_ref;
    auto g = d.smooth->WeightedTermPathGradient();
    if (!g.ok()) return g.status();
    return Eigen::MatrixXd(-units * *g);
  });
}

Expected<std::unique_ptr<TimingSolver>> TimingSolver::Create(std::shared_ptr<const RobotModel> model, JointPath path,
                                                             SketchTiming sketch_timing, const TimingOptions& options,
                                                             double pace) {
  return GuardApi("preparing the time scaling", [&]() -> Expected<std::unique_ptr<TimingSolver>> {
    if (!model) return InvalidInput("no robot model");
    SM_RETURN_IF_ERROR(CheckPlannable(*model));
    SM_RETURN_IF_ERROR(ValidateTimingOptions(options));
    // Jerk limits switched off: the dense check must not hold them either.
    if (!options.jerk_limits && model->has_jerk_limits()) {
      model = std::make_shared<const RobotModel>(WithoutJerkLimits(*model));
    }
    // Balance switched off (--no-balance): neither rows nor the stage's dense
    // check hold it; the certificate still judges it (solve/sketch_solver.cpp).
    if (model->stance() && !model->stance()->settings.balance) {
      model = std::make_shared<const RobotModel>(WithStance(*model, nullptr));
    }
    if (path.nq() != model->nq()) {
      return InvalidInput("path has " + std::to_string(path.nq()) + " joints, robot has " + std::to_string(model->nq()));
    }
    if (!path.control_points.allFinite()) return InvalidInput("path control points are not finite");
    const int k = options.segments > 0 ? options.segments
                                       : DefaultTimingSegments(sketch_timing.duration, path.basis.num_control_points());
    if (k < 2) return InvalidInput("time scaling needs at least 2 segments");
    if (!sketch_timing.normalized.empty() && static_cast<int>(sketch_timing.normalized.size()) != k + 1) {
      return Internal("sketch timing has " + std::to_string(sketch_timing.normalized.size()) + " nodes, expected " +
                      std::to_string(k + 1));
    }
    const bool torque = options.torque_limits && model->has_inertials();
    // Tempo "sketch": the sketch's speed along the path bounds the robot's.
    std::vector<double> cap;
    if (options.tempo == Tempo::kSketch) {
      if (sketch_timing.initial_speed.size() != static_cast<size_t>(k + 1) || !(sketch_timing.duration > 0.0)) {
        return InvalidInput("tempo 'sketch' needs a sketch to take the pace from");
      }
      if (!(pace >= 1.0 && pace <= kMaxPace)) return InvalidInput("the pace must be in [1, 1.05]");
      for (double sd : sketch_timing.initial_speed) cap.push_back(sd * sd * pace * pace);
    }
    auto rows = PiecewiseRows::Create(model, path, k, sketch_timing.duration, torque, cap);
    if (!rows.ok()) return rows.status();
    auto impl = std::make_unique<Impl>(model, std::move(path), std::move(sketch_timing), options,
                                       std::move(rows).value());
    impl->torque = torque;
    if ((options.jerk_limits && impl->model->has_jerk_limits()) || options.smooth_profile || !impl->timing.pins.empty()) {
      // The smooth profile's end patches leave rest as s ~ t^3 (smooth_profile.hpp)
      // and last 3 h / sd at their inner node; an eased stroke does the same,
      // but its path speed averaged over the first two segments (the cap) is
      // about half its speed at the node, and the patch then took twice the
      // sketch's time (a 10 s eased stroke became 10.84 s). The cap at the
      // patches' inner nodes is the speed with which the patch takes the
      // sketch's own time through its segment.
      std::vector<double> smooth_cap = cap;
      if (!cap.empty() && k >= kMinSmoothSegments && impl->timing.normalized.size() == static_cast<size_t>(k + 1)) {
        const double h = 1.0 / k, total = impl->timing.duration;
        const double first = total * impl->timing.normalized[1], last = total * (1.0 - impl->timing.normalized[k - 1]);
        const double pace2 = pace * pace;
        if (first > 0.0) smooth_cap[1] = std::max(smooth_cap[1], pace2 * std::pow(3.0 * h / first, 2));
        if (last > 0.0) smooth_cap[k - 1] = std::max(smooth_cap[k - 1], pace2 * std::pow(3.0 * h / last, 2));
      }
      auto terms = SmoothTerms::Create(impl->model, impl->path, k, impl->rows.t_ref(), torque, smooth_cap);
      if (!terms.ok()) return terms.status();
      SmoothRounds::Choice choice;
      choice.ipopt_time_optimal = options.time_optimal_solver == TimeOptimalSolver::kIpopt;
      choice.ipopt_temporal = options.temporal_solver == TemporalSolver::kIpopt;
      choice.coarse_start = options.coarse_start;
      auto smooth = std::make_unique<SmoothRounds>(std::move(terms).value(), impl->rows, impl->reach, impl->timing,
                                                   choice);
      impl->smooth = smooth.get();
      impl->rounds = std::move(smooth);
    } else {
      impl->rounds = std::make_unique<PiecewiseRounds>(impl->rows, impl->reach, impl->timing,
                                                       options.time_optimal_solver, options.temporal_solver);
    }
    return std::unique_ptr<TimingSolver>(new TimingSolver(std::move(impl)));
  });
}

Expected<TimingResult> TimingSolver::Solve(double beta, double gamma, const ProgressCallback& progress,
                                           const StopToken& stop) {
  return GuardApi("time scaling", [&]() -> Expected<TimingResult> {
    Impl& d = *impl_;
    SM_RETURN_IF_ERROR(ValidateTimingWeights(beta, gamma));
    if (beta > 0.0 && d.timing.normalized.empty()) return InvalidInput("beta > 0 needs a sketch to mimic the timing of");
    // Tempo "sketch": the fastest timing under the sketch's pace (beta, gamma do not apply).
    if (d.options.tempo == Tempo::kSketch) beta = 0.0;
    if (beta == 0.0) gamma = 1.0;  // pure time-optimal: the weight only scales the objective
    const auto t0 = std::chrono::steady_clock::now();
    if (d.last_result && d.last_beta == beta && d.last_gamma == gamma) {
      TimingResult same = *d.last_result;
      same.iterations = same.solves = same.refinements = 0;
      same.solve_ms = Ms(t0);
      return same;
    }
    const double tolerance = d.options.feasibility_tolerance;
    RoundSettings settings;
    settings.beta = beta;
    settings.gamma = gamma;
    settings.max_iterations = d.options.max_iterations;
    settings.objective_tolerance = d.options.objective_tolerance;
    settings.max_duration = d.options.max_duration;
    TimingResult result;
    FeasibilityReport report;  // the last round's
    for (int round = 0;; ++round) {
      settings.round = round;
      auto tr = std::chrono::steady_clock::now();
      auto solved = d.rounds->Solve(settings, progress, stop);
      if (!solved.ok()) return solved.status();
      result.rounds_ms += Ms(tr);
      tr = std::chrono::steady_clock::now();
      result.iterations += solved->iterations;
      ++result.solves;
      result.status = solved->status;
      result.scaling = d.rounds->Scaling(solved->y);
      // The dense check: every 1 kHz sample and segment boundary.
      if (progress) progress(ProgressReport{SolveStage::kVerification, round, 0.0, 0.0, solved->detail});
      report = CheckTrajectory(*d.model, Trajectory{d.path, result.scaling}, d.options.check_rate_hz, d.torque,
                               0.25 * tolerance);
      result.ratios = report.ratios;
      result.feasible = report.Feasible(tolerance);
      if (progress) {
        progress(ProgressReport{SolveStage::kVerification, round, 0.0, result.ratios.Max() - 1.0,
                                StrFormat("round %d: worst limit ratio %.6f, %zu samples over a limit", round,
                                          result.ratios.Max(), report.violations.size())});
      }
      const bool done = (result.feasible && report.violations.empty()) || round >= d.options.max_refinements;
      auto added = done ? Expected<int>(0) : d.Refine(report);
      result.check_ms += Ms(tr);
      if (!added.ok()) return added.status();
      if (*added == 0) break;  // done, or nothing new to add
      result.refinements += *added;
    }
    const auto tc = std::chrono::steady_clock::now();
    SM_RETURN_IF_ERROR(d.Verdict(report, result));
    if (d.options.uniform_slowdown) SM_RETURN_IF_ERROR(d.UniformSlowdown(result, stop));
    result.certificate_ms = Ms(tc);
    result.constraints = d.rounds->num_constraints();
    if (d.smooth) {
      // Smooth also without jerk limits (pins, --no-jerk): it holds them only where the robot has them.
      result.jerk_limited = d.model->has_jerk_limits();
      result.jerk_free_duration = ScalingFromScaledSpeeds(d.smooth->fastest(), d.rows.t_ref()).duration();
    }
    if (!d.timing.normalized.empty()) result.temporal_error = RelativeTemporalError(result.scaling, d.timing.normalized);
    if (!d.timing.pins.empty() && d.smooth) {
      // No timing within the limits passes a pin before the jerk-free
      // time-optimal one does (up to the grid's 1 %).
      const TimeScaling fastest = ScalingFromScaledSpeeds(d.smooth->fastest(), d.rows.t_ref());
      for (const TimePin& pin : d.timing.pins) {
        result.pin_times.push_back(result.scaling.TimeAt(pin.s));
        result.pin_earliest.push_back(fastest.TimeAt(pin.s));
      }
    }
    result.solve_ms = Ms(t0);
    d.last_result = result;
    d.last_beta = beta;
    d.last_gamma = gamma;
    return result;
  });
}

}  // namespace sketchmimic
