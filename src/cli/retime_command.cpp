// `sketchmimic retime`: time-scale an existing joint path (time-optimal, or
// mimicking a sketch's timing).
#include "cli/cli_util.hpp"
#include "cli/commands.hpp"
#include "io/path_io.hpp"
#include "io/report_io.hpp"
#include "solve/certificate.hpp"
#include "io/sketch_io.hpp"
#include "io/trajectory_io.hpp"
#include "solve/metrics.hpp"
#include "timing/time_optimizer.hpp"

namespace sketchmimic::cli {

namespace {

struct RetimeArgs {
  RetimeArgs() {
    settings.beta = 0.0;  // retime's defaults are time-optimal: no sketch timing, all weight on the time
    settings.gamma = 1.0;
  }
  std::string robot, limits, path, sketch, point, out, report, format = "csv", hold;
  /// --beta, --gamma and --limit-scale (and --no-jerk's jerk limits): the
  /// settings type every command shares (solve/settings.hpp).
  SolveSettings settings;
  double rate = 250.0, max_duration = 3600.0;
  int segments = 0;
  bool no_torque = false, no_jerk = false, allow_infeasible = false, quiet = false;
};

// The metrics of a retimed path: against the sketch when there is one.
SolveMetrics RetimeMetrics(const RobotModel& model, const std::vector<MimicTarget>& targets,
                           const SketchParameterization* param, const Trajectory& trajectory,
                           const TimingOptions& options, const TimingResult& solved) {
  SolveMetrics metrics;
  if (param) {
    metrics = ComputeMetrics(model, targets, *param, trajectory, options.torque_limits, options.feasibility_tolerance);
  } else {
    metrics.duration = trajectory.duration();
    // The verdict is the certificate's, as for every solve.
    CertificateOptions certify;
    certify.tolerance = options.feasibility_tolerance;
    certify.torque = options.torque_limits;
    auto certificate = CertifyTrajectory(model, trajectory, certify);
    metrics.feasible = certificate.ok() && certificate->feasible();
    if (certificate.ok()) {
      metrics.ratios = certificate->limits.ratios;
      metrics.agreement = certificate->limits.agreement;
    }
    metrics.torque_checked = options.torque_limits && model.has_inertials();
    metrics.binding = AnalyzeBinding(model, trajectory, metrics.torque_checked).summary;
  }
  metrics.diagnostics.timing_ms = metrics.diagnostics.total_ms = solved.solve_ms;
  metrics.control_points = trajectory.path.basis.num_control_points();
  metrics.diagnostics.timing_iterations = solved.iterations;
  metrics.diagnostics.timing_refinements = solved.refinements;
  metrics.diagnostics.timing_status = solved.status;
  metrics.jerk_limited = solved.jerk_limited;
  metrics.jerk_free_duration = solved.jerk_free_duration;
  return metrics;
}

int RunRetime(const RetimeArgs& a) {
  if (a.sketch.empty() != a.point.empty()) return ReportError(InvalidInput("--sketch and --point go together"));
  if (a.settings.beta > 0.0 && a.sketch.empty()) return ReportError(InvalidInput("--beta > 0 needs --sketch and --point"));
  if (a.segments < 0 || a.segments > kMaxTimingSegments) {
    return ReportError(InvalidInput("--segments must be 0 (automatic) or 2.." + std::to_string(kMaxTimingSegments)));
  }
  if (auto format = ParseTrajectoryFormat(a.format); !format.ok()) return ReportError(format.status());
  ExportOptions e;
  e.rate_hz = a.rate;
  e.allow_infeasible = a.allow_infeasible;
  if (const Status s = ValidateExportOptions(e); !s.ok()) return ReportError(s);
  std::vector<NamedFile> inputs = RobotInputs(a.robot, a.limits);
  inputs.push_back({"--path", a.path});
  inputs.push_back({"--sketch", a.sketch});
  if (const Status s = CheckOutputs({{"--out", a.out}, {"--report", a.report}}, inputs); !s.ok()) return ReportError(s);
  auto loaded = LoadRobotFor(a.robot, a.limits);
  if (!loaded.ok()) return ReportError(loaded.status());
  SolveSettings planning = a.settings;
  planning.jerk_limits = !a.no_jerk;
  auto model = CheckedPlanningModel(*loaded, planning);
  if (!model.ok()) return ReportError(model.status());
  auto hold = ParseHold(**model, a.hold);
  if (!hold.ok()) return ReportError(hold.status());
  auto path = ReadPathJson(a.path, **model, *hold);
  if (!path.ok()) return ReportError(path.status());
  TimingOptions options;
  options.beta = a.settings.beta;
  options.gamma = a.settings.gamma;
  options.segments = a.segments > 0 ? a.segments : DefaultTimingSegments(0.0, path->basis.num_control_points());
  options.torque_limits = !a.no_torque;
  options.max_duration = a.max_duration;
  SketchTiming timing;
  std::vector<MimicTarget> targets;
  std::optional<SketchParameterization> param;
  if (!a.sketch.empty()) {
    auto point = ParsePoint(**model, a.point);
    if (!point.ok()) return ReportError(point.status());
    auto sketch = ReadSketchCsv(a.sketch);
    if (!sketch.ok()) return ReportError(sketch.status());
    targets.push_back(MimicTarget{*point, std::move(sketch).value(), 1.0});
    if (const Status s = ValidateTargets(**model, targets); !s.ok()) return ReportError(s);
    auto parameterized = ParameterizeTargets(targets);
    if (!parameterized.ok()) return ReportError(parameterized.status());
    param = std::move(parameterized).value();
    timing = MakeSketchTiming(*param, options.segments);
  }
  auto timing_solver = TimingSolver::Create(*model, *path, timing, options);
  if (!timing_solver.ok()) return ReportError(timing_solver.status());
  auto solved = (*timing_solver)->Solve(a.settings.beta, a.settings.gamma, TerminalProgress(!a.quiet));
  EndProgress(!a.quiet);
  if (!solved.ok()) return ReportError(solved.status());
  const Trajectory trajectory{*path, solved->scaling};
  const SolveMetrics metrics = RetimeMetrics(**model, targets, param ? &*param : nullptr, trajectory, options, *solved);
  if (!a.quiet) PrintSummary(**model, OfFullLimits(metrics, a.settings.limit_scale));
  // The trajectory first: a refused export writes no report either.
  if (const int code = WriteExport(ExportSamples(**model, trajectory, metrics, e), a.out, a.format); code != kExitOk) {
    return code;
  }
  if (!a.report.empty()) {
    const Status s = WriteReportJson(a.report, OfFullLimits(metrics, a.settings.limit_scale));
    if (!s.ok()) return ReportError(s);
  }
  return kExitOk;
}

}  // namespace

void RegisterRetimeCommand(CLI::App& app, int& exit_code) {
  static RetimeArgs retime;
  CLI::App* r = app.add_subcommand("retime", "Time-scale an existing joint path (time-optimal, or mimicking a sketch's timing)");
  r->add_option("--robot", retime.robot, "Robot URDF")->required();
  r->add_option("--limits", retime.limits, "Limits JSON");
  r->add_option("--path", retime.path, "Joint path JSON")->required();
  r->add_option("--sketch", retime.sketch, "Sketch whose timing to mimic (with --point)");
  r->add_option("--point", retime.point, "Robot point LINK[@x,y,z] the sketch belongs to");
  r->add_option("--beta", retime.settings.beta, "Timing weight (needs --sketch)")->capture_default_str();
  r->add_option("--gamma", retime.settings.gamma, "Total-time weight")->capture_default_str();
  r->add_option("--segments", retime.segments, "Time-scaling segments (0: automatic)");
  r->add_option("--hold", retime.hold, "Configuration (comma-separated) for joints the path leaves out");
  r->add_option("--out", retime.out, "Output trajectory file")->required();
  r->add_option("--format", retime.format, "csv, json, ros (ROS 2 JointTrajectory YAML) or ros1")->capture_default_str();
  r->add_option("--report", retime.report, "Write a JSON report");
  r->add_option("--rate", retime.rate, "Output sample rate (Hz)")->capture_default_str();
  r->add_option("--max-duration", retime.max_duration, "Refuse limits so tight that the motion would take longer (s)")
      ->capture_default_str();
  r->add_option("--limit-scale", retime.settings.limit_scale,
                 "Plan with this fraction (0..1] of every velocity, acceleration, jerk and torque limit")
      ->capture_default_str();
  r->add_flag("--no-torque", retime.no_torque, "Ignore torque limits");
  r->add_flag("--no-jerk", retime.no_jerk, "Ignore jerk limits (constant-acceleration segments, as in the paper)");
  r->add_flag("--allow-infeasible", retime.allow_infeasible, "Write the trajectory even if it breaks a limit");
  r->add_flag("--quiet", retime.quiet, "Print nothing on success");
  r->callback([&exit_code] { exit_code = RunRetime(retime); });
}

}  // namespace sketchmimic::cli
