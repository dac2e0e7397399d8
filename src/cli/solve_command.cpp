// `sketchmimic solve`: a sketch to a feasible trajectory, by the decoupled
// method or one of the paper's baselines.
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "baselines/baselines.hpp"
#include "baselines/pollard.hpp"
#include "cli/cli_util.hpp"
#include "cli/commands.hpp"
#include "core/text.hpp"
#include "io/path_io.hpp"
#include "io/report_io.hpp"
#include "io/sketch_io.hpp"
#include "io/trajectory_io.hpp"
#include "sketch/align.hpp"
#include "solve/pins.hpp"
#include "solve/settings.hpp"
#include "solve/sketch_solver.hpp"

namespace sketchmimic::cli {

namespace {

struct SolveArgs {
  std::string robot, limits, out, path_out, report, format = "csv", method = "decoupled", tempo = "relative",
              align = "hold";
  std::vector<std::string> points, sketches, pins;
  std::vector<double> weights;
  SolveSettings settings;  ///< --alpha, --beta, --gamma, --control-points, --limit-scale (tempo, align, method: below)
  double rate = 250.0;
  int segments = 0, max_iterations = 200, outer_steps = TimeAwareOptions().max_outer_iterations;
  double max_seconds = 600.0, max_duration = 3600.0;
  bool no_torque = false, no_jerk = false, allow_infeasible = false, quiet = false;
  CollisionArgs collision;
  StanceArgs stance;

  ExportOptions Export() const {
    ExportOptions e;
    e.rate_hz = rate;
    e.allow_infeasible = allow_infeasible;
    return e;
  }
};

void PrintBaselineSummary(const RobotModel& model, const std::string& method, const SolveMetrics& m, int iterations,
                          int evaluations, const std::string& status) {
  std::printf("method %s: %s after %d iterations, %d evaluations\n", method.c_str(), status.c_str(), iterations,
              evaluations);
  std::printf("geometric MSE %.6g m^2, relative temporal MSE %.6g s^2\n", m.geometric_mse, m.temporal_mse);
  std::printf("duration %.4f s (sketch %.4f s), %s\n", m.duration, m.sketch_duration, Verdict(m).c_str());
  std::printf("worst ratios%s: %s\n", m.limit_scale < 1.0 ? " (to the full limits)" : "",
              DescribeRatios(model, m.ratios, m.torque_checked).c_str());
  std::printf("solve %.1f ms\n", m.diagnostics.total_ms);
}

// The trajectory, then the report and the path, when asked for: only once
// the solve succeeded and the export pipeline took its result, so that a
// failed run writes nothing.
int WriteOutputs(const SolveArgs& a, const RobotModel& model, const SolveMetrics& metrics, const JointPath* path,
                 const Expected<SampledTrajectory>& samples) {
  if (const int code = WriteExport(samples, a.out, a.format); code != kExitOk) return code;
  if (!a.report.empty()) {
    const Status s = WriteReportJson(a.report, OfFullLimits(metrics, a.settings.limit_scale));
    if (!s.ok()) return ReportError(s);
  }
  if (!a.path_out.empty() && path) {
    const Status s = WritePathJson(a.path_out, *path, model.DofNames());
    if (!s.ok()) return ReportError(s);
  }
  return kExitOk;
}

// Pollard-style tracking keeps the sketch's clock: its samples are the output.
int RunPollard(const SolveArgs& a, std::shared_ptr<const RobotModel> model, const std::vector<MimicTarget>& targets) {
  if (!(a.rate > 0.0 && a.rate <= 1000.0)) {
    return ReportError(InvalidInput("--rate " + FormatNumber(a.rate) + ": Pollard-style tracking samples at 1 kHz, so "
                                    "the rate must be in (0, 1000] Hz"));
  }
  auto result = SolvePollard(model, targets, {}, !a.no_torque);
  if (!result.ok()) return ReportError(result.status());
  const SolveMetrics m = WithObjective(result->metrics, a.settings.beta, a.settings.gamma);
  if (!a.quiet) PrintBaselineSummary(*model, "pollard", OfFullLimits(m, a.settings.limit_scale), 0, 0, "tracked");
  ExportOptions e = a.Export();
  e.origin = "sketchmimic Pollard-style tracking (sketch timing kept)";
  return WriteOutputs(a, *model, m, nullptr, ExportSamples(*model, result->trajectory, result->rate_hz, m, e));
}

int RunBaseline(const SolveArgs& a, std::shared_ptr<const RobotModel> model, const std::vector<MimicTarget>& targets) {
  BaselineOptions o;
  o.beta = a.settings.beta;
  o.gamma = a.settings.gamma;
  o.control_points = a.settings.control_points;
  if (a.segments > 0) o.segments = a.segments;
  o.max_iterations = a.max_iterations;
  o.max_seconds = a.max_seconds;
  o.torque_limits = !a.no_torque;
  auto result = a.method == "coupled" ? SolveCoupled(model, targets, o, TerminalProgress(!a.quiet))
                                      : SolveIterativeDecoupled(model, targets, o, TerminalProgress(!a.quiet));
  EndProgress(!a.quiet);
  if (!result.ok()) return ReportError(result.status());
  result->metrics.diagnostics.total_ms = result->compute_ms;
  result->metrics = WithObjective(result->metrics, a.settings.beta, a.settings.gamma);
  if (!a.quiet) {
    PrintBaselineSummary(*model, a.method, OfFullLimits(result->metrics, a.settings.limit_scale), result->iterations,
                         result->evaluations,
                         NlpStatusName(result->status));
    if (a.method == "coupled") {
      const SolveMetrics& u = result->uncertified;
      std::printf("coupled timing before 1 kHz re-timing: geometric MSE %.6g, temporal MSE %.6g, duration %.4f s, %s\n",
                  u.geometric_mse, u.temporal_mse, u.duration,
                  DescribeRatios(*model, u.ratios, u.torque_checked).c_str());
    }
  }
  return WriteOutputs(a, *model, result->metrics, &result->trajectory.path,
                      ExportSamples(*model, result->trajectory, result->metrics, a.Export()));
}

// The (point, sketch, weight) triples of the arguments.
Expected<std::vector<MimicTarget>> ReadTargets(const SolveArgs& a, StrokeAlignment alignment,
                                               const RobotModel& model) {
  if (a.points.size() != a.sketches.size()) {
    return InvalidInput("give one --point per --sketch (got " + std::to_string(a.points.size()) + " points and " +
                        std::to_string(a.sketches.size()) + " sketches)");
  }
  if (!a.weights.empty() && a.weights.size() != a.sketches.size()) {
    return InvalidInput("give one --weight per --sketch or none");
  }
  std::vector<MimicTarget> targets;
  for (size_t k = 0; k < a.points.size(); ++k) {
    auto point = ParsePoint(model, a.points[k]);
    if (!point.ok()) return point.status();
    auto sketch = ReadSketchCsv(a.sketches[k]);
    if (!sketch.ok()) return sketch.status();
    targets.push_back(MimicTarget{*point, std::move(sketch).value(), a.weights.empty() ? 1.0 : a.weights[k]});
  }
  // Sketches of different lengths go on one timeline as --align says, and say so.
  if (!a.quiet && StrokesDiffer(targets)) {
    std::vector<std::string> labels;
    for (size_t k = 0; k < targets.size(); ++k) labels.push_back(a.sketches[k]);
    std::fprintf(stderr, "sketchmimic: note: the sketches differ in length (--align %s): %s\n", a.align.c_str(),
                 DescribeAlignment(targets, labels, alignment).c_str());
  }
  return targets;  // aligned by the caller, which maps the pins with them
}

// --pin POINT:INDEX@SECONDS: POINT is a --point as given, its link, or its
// number (1-based); INDEX a sample of its sketch (0-based, the CSV's data
// rows); SECONDS from the motion's start.
Expected<std::vector<PosePin>> ParsePins(const SolveArgs& a, const RobotModel& model) {
  std::vector<PosePin> pins;
  for (const std::string& text : a.pins) {
    const std::string usage = "--pin '" + text + "': expected POINT:INDEX@SECONDS (e.g. tip:40@2.5)";
    const size_t at = text.rfind('@');
    const size_t colon = at == std::string::npos ? std::string::npos : text.rfind(':', at);
    if (at == std::string::npos || colon == std::string::npos || colon == 0) return InvalidInput(usage);
    const std::string point = text.substr(0, colon), index = text.substr(colon + 1, at - colon - 1),
                      seconds = text.substr(at + 1);
    PosePin pin;
    pin.target = -1;
    for (size_t k = 0; k < a.points.size() && pin.target < 0; ++k) {
      if (a.points[k] == point) pin.target = static_cast<int>(k);
    }
    for (size_t k = 0; k < a.points.size() && pin.target < 0; ++k) {
      auto parsed = ParsePoint(model, a.points[k]);
      if (parsed.ok() && model.links()[parsed->link].name == point) pin.target = static_cast<int>(k);
    }
    char* end = nullptr;
    if (pin.target < 0) {
      const long number = std::strtol(point.c_str(), &end, 10);
      if (end && *end == '\0' && number >= 1 && number <= static_cast<long>(a.points.size())) {
        pin.target = static_cast<int>(number - 1);
      }
    }
    if (pin.target < 0) return InvalidInput("--pin '" + text + "': no --point '" + point + "' (give a --point, its link or its number)");
    errno = 0;
    const long sample = std::strtol(index.c_str(), &end, 10);
    if (index.empty() || !end || *end != '\0' || errno != 0 || sample < 0 || sample > 100000000) {
      return InvalidInput(usage + "; the sample index must be a whole number >= 0");
    }
    pin.sample = static_cast<int>(sample);
    const double t = std::strtod(seconds.c_str(), &end);
    if (seconds.empty() || !end || *end != '\0' || !std::isfinite(t)) return InvalidInput(usage + "; SECONDS must be a number");
    pin.time = t;
    pins.push_back(pin);
  }
  return pins;
}

int RunSolve(const SolveArgs& a) {
  // Every argument is checked before anything is loaded, solved or written.
  if (const Status s = ValidateExportOptions(a.Export()); !s.ok()) return ReportError(s);
  if (auto format = ParseTrajectoryFormat(a.format); !format.ok()) return ReportError(format.status());
  std::vector<NamedFile> inputs = RobotInputs(a.robot, a.limits);
  for (const std::string& sketch : a.sketches) inputs.push_back({"--sketch", sketch});
  inputs.push_back({"--obstacles", a.collision.obstacles});
  if (const Status s = CheckOutputs({{"--out", a.out}, {"--report", a.report}, {"--path-out", a.path_out}}, inputs);
      !s.ok()) {
    return ReportError(s);
  }
  auto robot = LoadRobotFor(a.robot, a.limits);
  if (!robot.ok()) return ReportError(robot.status());
  auto loaded = StanceModelFor(*robot, a.stance);
  if (!loaded.ok()) return ReportError(loaded.status());
  // The paper's baselines time-scale with constant-acceleration segments: they cannot hold jerk limits.
  const bool time_aware = a.method == "decoupled+";
  const bool baseline = a.method != "decoupled" && !time_aware;
  if (baseline && (*loaded)->has_jerk_limits() && !a.no_jerk && !a.quiet) {
    std::fprintf(stderr, "sketchmimic: note: --method %s ignores the robot's jerk limits\n", a.method.c_str());
  }
  SolveSettings settings = a.settings;
  settings.jerk_limits = !(a.no_jerk || baseline);
  settings.tempo = a.tempo == "sketch" ? Tempo::kSketch : Tempo::kRelative;
  settings.align = StrokeAlignmentFromKey(a.align).value_or(StrokeAlignment::kHold);
  auto model = CheckedPlanningModel(*loaded, settings);
  if (!model.ok()) return ReportError(model.status());
  auto drawn = ReadTargets(a, settings.align, **model);
  if (!drawn.ok()) return ReportError(drawn.status());
  Expected<std::vector<MimicTarget>> targets = AlignStrokes(*drawn, settings.align);
  if (a.tempo == "sketch" && a.method != "decoupled") {
    if (time_aware) {
      return ReportError(InvalidInput("--tempo sketch works with --method decoupled only: the sketch's own pace has no "
                                      "beta and gamma for decoupled+ to trade the shape against"));
    }
    return ReportError(InvalidInput("--tempo sketch works with --method decoupled only (got --method " + a.method + ")"));
  }
  auto parsed_pins = ParsePins(a, **model);
  if (!parsed_pins.ok()) return ReportError(parsed_pins.status());
  auto pins = AlignPins(*drawn, *targets, *parsed_pins, settings.align);
  if (!pins.ok()) return ReportError(pins.status());
  if (!pins->empty() && a.method != "decoupled" && !time_aware) {
    return ReportError(InvalidInput("--pin works with --method decoupled or decoupled+ (got --method " + a.method + ")"));
  }
  if (a.method == "pollard") return RunPollard(a, *model, *targets);
  if (a.method == "coupled" || a.method == "iterative") return RunBaseline(a, *model, *targets);
  std::vector<std::string> collision_warnings;
  auto world = CollisionWorldFor(**model, a.collision, &collision_warnings);
  if (!world.ok()) return ReportError(world.status());
  auto solver = SketchSolver::Create(*model, std::move(targets).value());
  if (!solver.ok()) return ReportError(solver.status());
  SolveOptions options = ApplySettings(settings);
  options.geometric.collision = *world;
  options.timing.segments = a.segments;
  options.timing.torque_limits = !a.no_torque;
  options.timing.max_duration = a.max_duration;
  options.timing.pins = *pins;
  if (a.outer_steps < 0) return ReportError(InvalidInput("--outer-steps must be >= 0"));
  TimeAwareOptions time_aware_options;
  time_aware_options.max_outer_iterations = a.outer_steps;
  auto result = time_aware ? (*solver)->SolveTimeAware(options, time_aware_options, TerminalProgress(!a.quiet))
                           : (*solver)->Solve(options, TerminalProgress(!a.quiet));
  EndProgress(!a.quiet);
  if (!result.ok()) return ReportError(result.status());
  if (!a.quiet) PrintSummary(**model, OfFullLimits(result->metrics, a.settings.limit_scale));
  PrintWarnings(collision_warnings);
  PrintWarnings(result->metrics.warnings);
  return WriteOutputs(a, **model, result->metrics, &result->trajectory.path,
                      ExportSamples(**model, result->trajectory, result->metrics, a.Export()));
}

}  // namespace

void RegisterSolveCommand(CLI::App& app, int& exit_code) {
  static SolveArgs solve;
  CLI::App* s = app.add_subcommand("solve", "Fit a sketch with the decoupled optimizer and write a feasible trajectory");
  s->add_option("--robot", solve.robot, "Robot URDF")->required();
  s->add_option("--limits", solve.limits, "Limits JSON (default: NAME.limits.json next to the URDF)");
  s->add_option("--point", solve.points, "Robot point LINK[@x,y,z] (repeat with --sketch for several)")->required();
  s->add_option("--sketch", solve.sketches, "Sketch CSV (t,x,y,z), one per --point")->required();
  s->add_option("--weight", solve.weights, "Weight of each (point, sketch) pair");
  s->add_option("--pin", solve.pins,
                "Pose pin POINT:INDEX@SECONDS: the point passes its sketch's sample INDEX (0-based) at SECONDS "
                "(repeat for several)");
  s->add_option("--alpha", solve.settings.alpha, "Smoothing weight")->capture_default_str();
  s->add_option("--beta", solve.settings.beta, "Timing weight")->capture_default_str();
  s->add_option("--gamma", solve.settings.gamma, "Total-time weight")->capture_default_str();
  s->add_option("--control-points", solve.settings.control_points,
                "B-spline control points (0, the default: from the stroke's turning, 16 to 64)")
      ->capture_default_str();
  s->add_option("--tempo", solve.tempo,
                "relative (the paper's: the sketch's relative timing, as fast as beta and gamma trade it) or sketch "
                "(the sketch's own pace, slower only where a limit forces it; beta and gamma do not apply)")
      ->check(CLI::IsMember({"relative", "sketch"}))
      ->capture_default_str();
  s->add_option("--align", solve.align,
                "Sketches of different lengths: hold (each keeps its timing, a shorter one holds its end), stretch "
                "(each stretched to the longest) or trim (only the time all cover)")
      ->check(CLI::IsMember({"hold", "stretch", "trim"}))
      ->capture_default_str();
  s->add_option("--segments", solve.segments, "Time-scaling segments (0: automatic)");
  s->add_option("--out", solve.out, "Output trajectory file")->required();
  s->add_option("--format", solve.format, "csv, json, ros (ROS 2 JointTrajectory YAML) or ros1")->capture_default_str();
  s->add_option("--path-out", solve.path_out, "Also write the joint path (JSON)");
  s->add_option("--report", solve.report, "Write a JSON report of the solve");
  s->add_option("--rate", solve.rate, "Output sample rate (Hz)")->capture_default_str();
  s->add_option("--method", solve.method,
                 "decoupled (the paper's method), decoupled+ (its path stage sees the timing's cost: lower J, a few "
                 "times the compute), coupled (eq. 9), iterative (eq. 10) or pollard (sketch timing kept)")
      ->check(CLI::IsMember({"decoupled", "decoupled+", "coupled", "iterative", "pollard"}))
      ->capture_default_str();
  s->add_option("--outer-steps", solve.outer_steps, "Outer steps of decoupled+ (each a stage-2 solve)")
      ->capture_default_str();
  s->add_option("--max-iterations", solve.max_iterations, "Outer iterations (coupled, iterative)")->capture_default_str();
  s->add_option("--max-seconds", solve.max_seconds, "Time budget (coupled, iterative)")->capture_default_str();
  s->add_option("--max-duration", solve.max_duration, "Refuse limits so tight that the motion would take longer (s)")
      ->capture_default_str();
  s->add_option("--limit-scale", solve.settings.limit_scale,
                 "Plan with this fraction (0..1] of every velocity, acceleration, jerk and torque limit")
      ->capture_default_str();
  AddCollisionOptions(s, solve.collision);
  AddStanceOptions(s, solve.stance, /*balance_flag=*/true);
  s->add_flag("--no-torque", solve.no_torque, "Ignore torque limits");
  s->add_flag("--no-jerk", solve.no_jerk, "Ignore jerk limits (constant-acceleration segments, as in the paper)");
  s->add_flag("--allow-infeasible", solve.allow_infeasible, "Write the trajectory even if it breaks a limit");
  s->add_flag("--quiet", solve.quiet, "Print nothing on success");
  s->callback([&exit_code] { exit_code = RunSolve(solve); });
}

}  // namespace sketchmimic::cli
