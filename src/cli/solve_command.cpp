// `sketchmimic solve`, `retime` and `check`: the optimizer from the command line.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

#include "cli/commands.hpp"
#include "baselines/iterative.hpp"
#include "baselines/pollard.hpp"
#include "io/path_io.hpp"
#include "io/report_io.hpp"
#include "io/robot_loader.hpp"
#include "io/trajectory_io.hpp"
#include "robot/dynamics.hpp"
#include "sketch/sketch.hpp"
#include "solve/sketch_solver.hpp"
#include "timing/feasibility.hpp"

namespace sketchmimic::cli {

namespace {

// Parses "LINK" or "LINK@x,y,z".
Expected<RobotPoint> ParsePoint(const RobotModel& model, const std::string& text) {
  const size_t at = text.find('@');
  const std::string link_name = text.substr(0, at);
  const auto link = model.FindLink(link_name);
  if (!link) {
    std::string names;
    for (size_t i = 0; i < model.links.size() && i < 12; ++i) names += (i ? ", " : "") + model.links[i].name;
    return InvalidInput("--point: robot '" + model.name + "' has no link '" + link_name + "' (links: " + names +
                        (model.links.size() > 12 ? ", ..." : "") + ")");
  }
  RobotPoint point{*link, Eigen::Vector3d::Zero()};
  if (at != std::string::npos) {
    double x, y, z;
    char extra;
    if (std::sscanf(text.c_str() + at + 1, "%lf,%lf,%lf%c", &x, &y, &z, &extra) != 3 || !std::isfinite(x) ||
        !std::isfinite(y) || !std::isfinite(z)) {
      return InvalidInput("--point '" + text + "': expected LINK@x,y,z with three finite numbers (metres)");
    }
    point.offset = Eigen::Vector3d(x, y, z);
  }
  return point;
}

// Loads the robot and prints its warnings (no inertials, missing meshes...) on stderr.
Expected<std::shared_ptr<const RobotModel>> LoadRobotFor(const std::string& urdf, const std::string& limits) {
  RobotLoadOptions options;
  options.limits_path = limits;
  auto model = LoadRobot(urdf, options);
  if (model.ok()) {
    for (const std::string& w : (*model)->warnings) std::fprintf(stderr, "sketchmimic: warning: %s\n", w.c_str());
  }
  return model;
}

ProgressCallback TerminalProgress(bool enabled) {
  if (!enabled || !::isatty(2)) return {};
  return [](const ProgressReport& r) {
    std::fprintf(stderr, "\r%-14s iteration %4d  objective %-12.6g infeasibility %-10.3g", SolveStageName(r.stage),
                 r.iteration, r.objective, r.infeasibility);
    std::fflush(stderr);
  };
}

void EndProgress(bool enabled) {
  if (enabled && ::isatty(2)) std::fprintf(stderr, "\r%80s\r", "");
}

void PrintWarnings(const std::vector<std::string>& warnings) {
  for (const std::string& w : warnings) std::fprintf(stderr, "sketchmimic: warning: %s\n", w.c_str());
}

void PrintSummary(const RobotModel& model, const SolveMetrics& m) {
  std::printf("geometric MSE %.6g m^2, relative temporal MSE %.6g s^2\n", m.geometric_mse, m.temporal_mse);
  std::printf("duration %.4f s (sketch %.4f s), %s\n", m.duration, m.sketch_duration,
              m.feasible ? "feasible at 1 kHz" : "NOT feasible at 1 kHz");
  std::printf("worst ratios: %s\n", DescribeRatios(model, m.ratios, m.torque_checked).c_str());
  std::printf("solve %.1f ms (geometric %.1f ms, %d it; timing %.1f ms, %d it, %d refinements)\n", m.total_ms,
              m.geometric_ms, m.geometric_iterations, m.timing_ms, m.timing_iterations, m.timing_refinements);
}

// Samples, annotates and writes the trajectory; refuses infeasible ones unless allowed.
int WriteOutputs(const RobotModel& model, const Trajectory& trajectory, const SolveMetrics& metrics,
                 const std::string& out, const std::string& format_name, double rate, bool allow_infeasible) {
  auto format = ParseTrajectoryFormat(format_name);
  if (!format.ok()) return ReportError(format.status());
  if (!metrics.feasible && !allow_infeasible) {
    return ReportError(Status(StatusCode::kInfeasible,
                              "the trajectory breaks a limit when re-sampled at 1 kHz (" +
                                  DescribeRatios(model, metrics.ratios, metrics.torque_checked) +
                                  "); not written (pass --allow-infeasible to write it anyway)"));
  }
  auto sampled = SampleTrajectory(model, trajectory, rate);
  if (!sampled.ok()) return ReportError(sampled.status());
  sampled->header_notes.push_back("sketchmimic trajectory for robot '" + model.name + "'");
  if (!metrics.feasible) {
    sampled->header_notes.push_back("INFEASIBLE: breaks a limit at 1 kHz (" +
                                    DescribeRatios(model, metrics.ratios, metrics.torque_checked) + ")");
  }
  const Status status = WriteTrajectory(out, *sampled, *format);
  if (!status.ok()) return ReportError(status);
  return kExitOk;
}

struct SolveArgs {
  std::string robot, limits, out, path_out, report, format = "csv", method = "decoupled";
  std::vector<std::string> points, sketches;
  std::vector<double> weights;
  double alpha = 1e-8, beta = 1.0, gamma = 0.01, rate = 250.0;
  int control_points = 16, segments = 0, max_iterations = 200;
  double max_seconds = 600.0, max_duration = 3600.0;
  bool no_torque = false, allow_infeasible = false, quiet = false;
};

void PrintBaselineSummary(const RobotModel& model, const std::string& method, const SolveMetrics& m, int iterations,
                          int evaluations, const std::string& status) {
  std::printf("method %s: %s after %d iterations, %d evaluations\n", method.c_str(), status.c_str(), iterations,
              evaluations);
  std::printf("geometric MSE %.6g m^2, relative temporal MSE %.6g s^2\n", m.geometric_mse, m.temporal_mse);
  std::printf("duration %.4f s (sketch %.4f s), %s\n", m.duration, m.sketch_duration,
              m.feasible ? "feasible at 1 kHz" : "NOT feasible at 1 kHz");
  std::printf("worst ratios: %s\n", DescribeRatios(model, m.ratios, m.torque_checked).c_str());
  std::printf("solve %.1f ms\n", m.total_ms);
}

// Pollard-style tracking keeps the sketch's clock: its samples are the output.
int RunPollard(const SolveArgs& a, std::shared_ptr<const RobotModel> model, const std::vector<SketchTarget>& targets) {
  if (a.rate <= 0.0 || a.rate > 1000.0) return ReportError(InvalidInput("--rate must be in (0, 1000] Hz"));
  auto format = ParseTrajectoryFormat(a.format);
  if (!format.ok()) return ReportError(format.status());
  auto result = SolvePollard(model, targets);
  if (!result.ok()) return ReportError(result.status());
  SolveMetrics m;
  m.geometric_mse = result->geometric_mse;
  m.duration = m.sketch_duration = result->trajectory.t.back();
  m.ratios = result->ratios;
  m.torque_checked = !a.no_torque && model->has_inertials;
  if (!m.torque_checked) m.ratios.torque = 0.0;
  m.feasible = m.ratios.Max() <= 1.0 + 1e-3 && m.ratios.position_excess <= 1e-9;
  m.total_ms = result->compute_ms;
  if (!a.quiet) PrintBaselineSummary(*model, "pollard", m, 0, 0, "tracked");
  if (!a.report.empty()) {
    const Status s = WriteReportJson(a.report, m, m.feasible ? "ok" : "infeasible");
    if (!s.ok()) return ReportError(s);
  }
  if (!m.feasible && !a.allow_infeasible) {
    return ReportError(Status(StatusCode::kInfeasible, "the tracked motion breaks a limit (" +
                                                           DescribeRatios(*model, m.ratios, m.torque_checked) +
                                                           "); not written (pass --allow-infeasible to write it anyway)"));
  }
  // Every 1 kHz sample, or a subset at the requested rate (always the last).
  const SampledTrajectory& full = result->trajectory;
  const int stride = std::max(1, static_cast<int>(std::lround(1000.0 / a.rate)));
  std::vector<int> rows;
  for (int k = 0; k < full.samples(); k += stride) rows.push_back(k);
  if (rows.back() != full.samples() - 1) rows.push_back(full.samples() - 1);
  SampledTrajectory out;
  out.joint_names = full.joint_names;
  const auto pick = [&rows](const Eigen::MatrixXd& src) {
    Eigen::MatrixXd dst(rows.size(), src.cols());
    for (size_t i = 0; i < rows.size() && src.rows() > 0; ++i) dst.row(i) = src.row(rows[i]);
    return src.rows() > 0 ? dst : Eigen::MatrixXd();
  };
  for (int k : rows) out.t.push_back(full.t[k]);
  out.q = pick(full.q);
  out.qd = pick(full.qd);
  out.qdd = pick(full.qdd);
  out.tau = pick(full.tau);
  out.header_notes.push_back("sketchmimic Pollard-style tracking (sketch timing kept) for robot '" + model->name + "'");
  if (!m.feasible) {
    out.header_notes.push_back("INFEASIBLE: breaks a limit (" + DescribeRatios(*model, m.ratios, m.torque_checked) + ")");
  }
  const Status status = WriteTrajectory(a.out, out, *format);
  return status.ok() ? kExitOk : ReportError(status);
}

int RunBaseline(const SolveArgs& a, std::shared_ptr<const RobotModel> model, const std::vector<SketchTarget>& targets) {
  BaselineOptions o;
  o.beta = a.beta;
  o.gamma = a.gamma;
  o.control_points = a.control_points;
  if (a.segments > 0) o.segments = a.segments;
  o.max_iterations = a.max_iterations;
  o.max_seconds = a.max_seconds;
  o.torque_limits = !a.no_torque;
  auto result = a.method == "coupled" ? SolveCoupled(model, targets, o, TerminalProgress(!a.quiet))
                                      : SolveIterativeDecoupled(model, targets, o, TerminalProgress(!a.quiet));
  EndProgress(!a.quiet);
  if (!result.ok()) return ReportError(result.status());
  result->metrics.total_ms = result->compute_ms;
  if (!a.quiet) {
    PrintBaselineSummary(*model, a.method, result->metrics, result->iterations, result->evaluations, result->status);
    if (a.method == "coupled") {
      const SolveMetrics& u = result->uncertified;
      std::printf("coupled timing before 1 kHz re-timing: geometric MSE %.6g, temporal MSE %.6g, duration %.4f s, %s\n",
                  u.geometric_mse, u.temporal_mse, u.duration,
                  DescribeRatios(*model, u.ratios, u.torque_checked).c_str());
    }
  }
  if (!a.report.empty()) {
    const Status s = WriteReportJson(a.report, result->metrics, result->metrics.feasible ? "ok" : "infeasible");
    if (!s.ok()) return ReportError(s);
  }
  if (!a.path_out.empty()) {
    const Status s = WritePathJson(a.path_out, result->trajectory.path, model->DofNames());
    if (!s.ok()) return ReportError(s);
  }
  return WriteOutputs(*model, result->trajectory, result->metrics, a.out, a.format, a.rate, a.allow_infeasible);
}

int RunSolve(const SolveArgs& a) {
  auto model = LoadRobotFor(a.robot, a.limits);
  if (!model.ok()) return ReportError(model.status());
  if (a.points.size() != a.sketches.size()) {
    return ReportError(InvalidInput("give one --point per --sketch (got " + std::to_string(a.points.size()) +
                                    " points and " + std::to_string(a.sketches.size()) + " sketches)"));
  }
  if (!a.weights.empty() && a.weights.size() != a.sketches.size()) {
    return ReportError(InvalidInput("give one --weight per --sketch or none"));
  }
  std::vector<SketchTarget> targets;
  for (size_t k = 0; k < a.points.size(); ++k) {
    auto point = ParsePoint(**model, a.points[k]);
    if (!point.ok()) return ReportError(point.status());
    auto sketch = ReadSketchCsv(a.sketches[k]);
    if (!sketch.ok()) return ReportError(sketch.status());
    targets.push_back(SketchTarget{*point, std::move(sketch).value(), a.weights.empty() ? 1.0 : a.weights[k]});
  }
  auto format = ParseTrajectoryFormat(a.format);
  if (!format.ok()) return ReportError(format.status());
  if (a.method == "pollard") return RunPollard(a, *model, targets);
  if (a.method == "coupled" || a.method == "iterative") return RunBaseline(a, *model, targets);
  auto solver = SketchSolver::Create(*model, std::move(targets));
  if (!solver.ok()) return ReportError(solver.status());
  SolveOptions options;
  options.geometric.alpha = a.alpha;
  options.geometric.control_points = a.control_points;
  options.timing.beta = a.beta;
  options.timing.gamma = a.gamma;
  options.timing.segments = a.segments;
  options.timing.torque_limits = !a.no_torque;
  options.timing.max_duration = a.max_duration;
  auto result = (*solver)->Solve(options, TerminalProgress(!a.quiet));
  EndProgress(!a.quiet);
  if (!result.ok()) return ReportError(result.status());
  if (!a.quiet) PrintSummary(**model, result->metrics);
  PrintWarnings(result->metrics.warnings);
  if (!a.report.empty()) {
    const Status s = WriteReportJson(a.report, result->metrics, result->metrics.feasible ? "ok" : "infeasible");
    if (!s.ok()) return ReportError(s);
  }
  if (!a.path_out.empty()) {
    const Status s = WritePathJson(a.path_out, result->trajectory.path, (*model)->DofNames());
    if (!s.ok()) return ReportError(s);
  }
  return WriteOutputs(**model, result->trajectory, result->metrics, a.out, a.format, a.rate, a.allow_infeasible);
}

struct RetimeArgs {
  std::string robot, limits, path, sketch, point, out, report, format = "csv", hold;
  double beta = 0.0, gamma = 1.0, rate = 250.0, max_duration = 3600.0;
  int segments = 0;
  bool no_torque = false, allow_infeasible = false, quiet = false;
};

Expected<Eigen::VectorXd> ParseHold(const RobotModel& model, const std::string& text) {
  Eigen::VectorXd hold = model.NeutralConfiguration();
  if (text.empty()) return hold;
  std::stringstream ss(text);
  std::string item;
  int i = 0;
  while (std::getline(ss, item, ',')) {
    if (i >= model.nq()) return InvalidInput("--hold has more than " + std::to_string(model.nq()) + " values");
    char* end = nullptr;
    hold[i] = std::strtod(item.c_str(), &end);
    if (end == item.c_str() || !std::isfinite(hold[i])) return InvalidInput("--hold value '" + item + "' is not a number");
    ++i;
  }
  if (i != model.nq()) return InvalidInput("--hold needs " + std::to_string(model.nq()) + " values, got " + std::to_string(i));
  return hold;
}

int RunRetime(const RetimeArgs& a) {
  if (a.sketch.empty() != a.point.empty()) return ReportError(InvalidInput("--sketch and --point go together"));
  if (a.beta > 0.0 && a.sketch.empty()) return ReportError(InvalidInput("--beta > 0 needs --sketch and --point"));
  if (a.segments < 0 || a.segments > kMaxTimingSegments) {
    return ReportError(InvalidInput("--segments must be 0 (automatic) or 2.." + std::to_string(kMaxTimingSegments)));
  }
  auto format = ParseTrajectoryFormat(a.format);
  if (!format.ok()) return ReportError(format.status());
  auto model = LoadRobotFor(a.robot, a.limits);
  if (!model.ok()) return ReportError(model.status());
  auto hold = ParseHold(**model, a.hold);
  if (!hold.ok()) return ReportError(hold.status());
  auto path = ReadPathJson(a.path, **model, *hold);
  if (!path.ok()) return ReportError(path.status());
  TimingOptions options;
  options.beta = a.beta;
  options.gamma = a.gamma;
  options.segments = a.segments;
  options.torque_limits = !a.no_torque;
  options.max_duration = a.max_duration;
  SketchTiming timing;
  std::unique_ptr<SketchSolver> sketch_solver;
  const int segments = a.segments > 0 ? a.segments : DefaultTimingSegments(0.0, path->basis.num_control_points());
  options.segments = segments;
  if (!a.sketch.empty()) {
    auto point = ParsePoint(**model, a.point);
    if (!point.ok()) return ReportError(point.status());
    auto sketch = ReadSketchCsv(a.sketch);
    if (!sketch.ok()) return ReportError(sketch.status());
    auto solver = SketchSolver::Create(*model, {SketchTarget{*point, std::move(sketch).value(), 1.0}});
    if (!solver.ok()) return ReportError(solver.status());
    sketch_solver = std::move(solver).value();
    timing = MakeSketchTiming(sketch_solver->parameterization(), segments);
  }
  auto timing_solver = TimingSolver::Create(*model, *path, timing, options);
  if (!timing_solver.ok()) return ReportError(timing_solver.status());
  auto solved = (*timing_solver)->Solve(a.beta, a.gamma, TerminalProgress(!a.quiet));
  EndProgress(!a.quiet);
  if (!solved.ok()) return ReportError(solved.status());
  const Trajectory trajectory{*path, solved->scaling};
  SolveMetrics metrics;
  if (sketch_solver) {
    metrics = ComputeMetrics(**model, sketch_solver->path_targets(), sketch_solver->parameterization(), trajectory,
                             options.torque_limits, options.feasibility_tolerance);
  } else {
    metrics.duration = trajectory.duration();
    metrics.ratios = solved->ratios;
    metrics.feasible = solved->feasible;
    metrics.torque_checked = options.torque_limits && (*model)->has_inertials;
  }
  metrics.timing_ms = metrics.total_ms = solved->solve_ms;
  metrics.timing_iterations = solved->iterations;
  metrics.timing_refinements = solved->refinements;
  if (!a.quiet) PrintSummary(**model, metrics);
  if (!a.report.empty()) {
    const Status s = WriteReportJson(a.report, metrics, metrics.feasible ? "ok" : "infeasible");
    if (!s.ok()) return ReportError(s);
  }
  return WriteOutputs(**model, trajectory, metrics, a.out, a.format, a.rate, a.allow_infeasible);
}

struct CheckArgs {
  std::string robot, limits, traj, hold;
  double tolerance = 1e-3;
  bool no_torque = false;
};

int RunCheck(const CheckArgs& a) {
  auto model = LoadRobotFor(a.robot, a.limits);
  if (!model.ok()) return ReportError(model.status());
  const RobotModel& m = **model;
  if (!m.has_acceleration_limits) return ReportError(InvalidInput("robot '" + m.name + "' has no acceleration limits"));
  auto hold = ParseHold(m, a.hold);
  if (!hold.ok()) return ReportError(hold.status());
  auto tr = ReadTrajectoryCsv(a.traj, m, *hold);
  if (!tr.ok()) return ReportError(tr.status());
  const bool torque = !a.no_torque && m.has_inertials;
  const LimitRatios ratios = CheckSampledTrajectory(m, *tr, torque);
  const int rows = tr->samples();
  const bool feasible = ratios.Max() <= 1.0 + a.tolerance && ratios.position_excess <= 1e-9;
  std::printf("%s: %d samples over %.4f s\n", a.traj.c_str(), rows, tr->t.back() - tr->t.front());
  std::printf("worst ratios: %s\n", DescribeRatios(m, ratios, torque).c_str());
  std::printf("%s\n", feasible ? "feasible" : "NOT feasible");
  return feasible ? kExitOk : kExitFailure;
}

}  // namespace

void RegisterSolveCommands(CLI::App& app, int& exit_code) {
  static SolveArgs solve;
  CLI::App* s = app.add_subcommand("solve", "Fit a sketch with the decoupled optimizer and write a feasible trajectory");
  s->add_option("--robot", solve.robot, "Robot URDF")->required();
  s->add_option("--limits", solve.limits, "Limits JSON (default: NAME.limits.json next to the URDF)");
  s->add_option("--point", solve.points, "Robot point LINK[@x,y,z] (repeat with --sketch for several)")->required();
  s->add_option("--sketch", solve.sketches, "Sketch CSV (t,x,y,z), one per --point")->required();
  s->add_option("--weight", solve.weights, "Weight of each (point, sketch) pair");
  s->add_option("--alpha", solve.alpha, "Smoothing weight")->capture_default_str();
  s->add_option("--beta", solve.beta, "Timing weight")->capture_default_str();
  s->add_option("--gamma", solve.gamma, "Total-time weight")->capture_default_str();
  s->add_option("--control-points", solve.control_points, "B-spline control points")->capture_default_str();
  s->add_option("--segments", solve.segments, "Time-scaling segments (0: automatic)");
  s->add_option("--out", solve.out, "Output trajectory file")->required();
  s->add_option("--format", solve.format, "csv, json or ros")->capture_default_str();
  s->add_option("--path-out", solve.path_out, "Also write the joint path (JSON)");
  s->add_option("--report", solve.report, "Write a JSON report of the solve");
  s->add_option("--rate", solve.rate, "Output sample rate (Hz)")->capture_default_str();
  s->add_option("--method", solve.method,
                 "decoupled (the paper's method), coupled (eq. 9), iterative (eq. 10) or pollard (sketch timing kept)")
      ->check(CLI::IsMember({"decoupled", "coupled", "iterative", "pollard"}))
      ->capture_default_str();
  s->add_option("--max-iterations", solve.max_iterations, "Outer iterations (coupled, iterative)")->capture_default_str();
  s->add_option("--max-seconds", solve.max_seconds, "Time budget (coupled, iterative)")->capture_default_str();
  s->add_option("--max-duration", solve.max_duration, "Refuse limits so tight that the motion would take longer (s)")
      ->capture_default_str();
  s->add_flag("--no-torque", solve.no_torque, "Ignore torque limits");
  s->add_flag("--allow-infeasible", solve.allow_infeasible, "Write the trajectory even if it breaks a limit");
  s->add_flag("--quiet", solve.quiet, "Print nothing on success");
  s->callback([&exit_code] { exit_code = RunSolve(solve); });

  static RetimeArgs retime;
  CLI::App* r = app.add_subcommand("retime", "Time-scale an existing joint path (time-optimal, or mimicking a sketch's timing)");
  r->add_option("--robot", retime.robot, "Robot URDF")->required();
  r->add_option("--limits", retime.limits, "Limits JSON");
  r->add_option("--path", retime.path, "Joint path JSON")->required();
  r->add_option("--sketch", retime.sketch, "Sketch whose timing to mimic (with --point)");
  r->add_option("--point", retime.point, "Robot point LINK[@x,y,z] the sketch belongs to");
  r->add_option("--beta", retime.beta, "Timing weight (needs --sketch)")->capture_default_str();
  r->add_option("--gamma", retime.gamma, "Total-time weight")->capture_default_str();
  r->add_option("--segments", retime.segments, "Time-scaling segments (0: automatic)");
  r->add_option("--hold", retime.hold, "Configuration (comma-separated) for joints the path leaves out");
  r->add_option("--out", retime.out, "Output trajectory file")->required();
  r->add_option("--format", retime.format, "csv, json or ros")->capture_default_str();
  r->add_option("--report", retime.report, "Write a JSON report");
  r->add_option("--rate", retime.rate, "Output sample rate (Hz)")->capture_default_str();
  r->add_option("--max-duration", retime.max_duration, "Refuse limits so tight that the motion would take longer (s)")
      ->capture_default_str();
  r->add_flag("--no-torque", retime.no_torque, "Ignore torque limits");
  r->add_flag("--allow-infeasible", retime.allow_infeasible, "Write the trajectory even if it breaks a limit");
  r->add_flag("--quiet", retime.quiet, "Print nothing on success");
  r->callback([&exit_code] { exit_code = RunRetime(retime); });

  static CheckArgs check;
  CLI::App* c = app.add_subcommand("check", "Check a trajectory CSV against every limit (exit 0 feasible, 1 not)");
  c->add_option("--robot", check.robot, "Robot URDF")->required();
  c->add_option("--limits", check.limits, "Limits JSON");
  c->add_option("--traj", check.traj, "Trajectory CSV")->required();
  c->add_option("--hold", check.hold, "Configuration for joints the file leaves out");
  c->add_option("--tolerance", check.tolerance, "Accepted relative excess over a limit")->capture_default_str();
  c->add_flag("--no-torque", check.no_torque, "Ignore torque limits");
  c->callback([&exit_code] { exit_code = RunCheck(check); });
}

}  // namespace sketchmimic::cli
