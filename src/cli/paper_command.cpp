// `sketchmimic bench paper`: reruns every experiment of the paper on our
// robots and strokes and writes docs/results.md with its tables and PNG
// figures, the example scenes the editor offers, and (when the editor binary
// is next to this one) renders of those scenes. Every trajectory is written
// at 1 kHz, read back and checked exactly as `sketchmimic check` does.
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>

#include "baselines/iterative.hpp"
#include "baselines/pollard.hpp"
#include "cli/commands.hpp"
#include "io/file_util.hpp"
#include "io/robot_loader.hpp"
#include "io/scene_io.hpp"
#include "io/trajectory_io.hpp"
#include "plot/plot.hpp"
#include "robot/kinematics.hpp"
#include "sketch/sketch.hpp"
#include "solve/profiles.hpp"
#include "solve/sketch_solver.hpp"

namespace sketchmimic::cli {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::string Fmt(const char* format, ...) __attribute__((format(printf, 1, 2)));
std::string Fmt(const char* format, ...) {
  char buffer[1024];
  va_list args;
  va_start(args, format);
  std::vsnprintf(buffer, sizeof(buffer), format, args);
  va_end(args);
  return buffer;
}

// Numbers in tables: 4 significant digits, exponent when small or large.
std::string Num(double v) {
  if (!std::isfinite(v)) return "n/a";
  if (v == 0.0) return "0";
  const double a = std::abs(v);
  if (a < 1e-3 || a >= 1e5) return Fmt("%.3e", v);
  if (a < 1) return Fmt("%.4f", v);
  if (a < 100) return Fmt("%.3f", v);
  return Fmt("%.1f", v);
}
std::string Sci(double v) { return v == 0.0 ? "0" : Fmt("%.0e", v); }

struct PaperArgs {
  std::string root = SKETCHMIMIC_SOURCE_DIR;
  std::string out_dir, scenes_dir, editor, keep_trajectories;
  double budget = 40.0;
  bool quick = false, no_render = false;
};

struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::string Markdown() const {
    std::string s = "|";
    for (const auto& h : header) s += " " + h + " |";
    s += "\n|";
    for (size_t i = 0; i < header.size(); ++i) s += i == 0 ? "---|" : "---:|";
    s += "\n";
    for (const auto& r : rows) {
      s += "|";
      for (const auto& c : r) s += " " + c + " |";
      s += "\n";
    }
    return s;
  }
};

class Paper {
 public:
  explicit Paper(PaperArgs args) : a_(std::move(args)) {}
  int Run();

 private:
  struct Example {
    std::shared_ptr<const RobotModel> model;
    std::vector<SketchTarget> targets;
    std::string robot_rel, limits_rel;
  };
  struct Checked {
    bool pass = false;
    LimitRatios ratios;
  };

  std::string Root(const std::string& rel) const { return (fs::path(a_.root) / rel).string(); }
  void Emit(const std::string& text) {
    md_ << text;
    std::cout << text << std::flush;
  }
  Expected<Example> Load(const std::string& robot, const std::vector<std::pair<std::string, std::string>>& points);
  Expected<SolveResult> Decoupled(const Example& ex, double alpha, double beta, double gamma, int cps, int segments = 0);
  Checked Check(const Example& ex, const SampledTrajectory& sampled, const std::string& name);
  Checked Check(const Example& ex, const Trajectory& trajectory, const std::string& name);
  std::string CheckCell(const Checked& c) const {
    return c.pass ? Fmt("pass (%.3f)", c.ratios.Max()) : Fmt("**FAIL** (%.3f)", c.ratios.Max());
  }
  Status Figure(const std::string& name, const std::vector<PlotAxes>& panels, int columns, int w = 640, int h = 420);
  Status WriteScene(const std::string& name, const Example& ex, const SolveResult& r, double alpha, double beta,
                    double gamma, int cps);
  void Render(const std::string& scene_name, double time);

  Status TableOne();
  Status FigureFive();
  Status FigureSix();
  Status FigureSeven();
  Status Hello();

  PaperArgs a_;
  std::ostringstream md_;
  std::string fig_dir_, traj_dir_;
  int checked_ = 0, passed_ = 0;
  std::vector<std::string> rendered_;
};

Expected<Paper::Example> Paper::Load(const std::string& robot,
                                     const std::vector<std::pair<std::string, std::string>>& points) {
  Example ex;
  ex.robot_rel = robot;
  auto model = LoadRobot(Root(robot));
  if (!model.ok()) return model.status();
  ex.model = *model;
  for (const auto& [point, sketch_rel] : points) {
    const size_t at = point.find('@');
    const auto link = ex.model->FindLink(point.substr(0, at));
    if (!link) return InvalidInput(robot + ": no link '" + point.substr(0, at) + "'");
    RobotPoint rp{*link, Eigen::Vector3d::Zero()};
    if (at != std::string::npos) {
      double x, y, z;
      if (std::sscanf(point.c_str() + at + 1, "%lf,%lf,%lf", &x, &y, &z) != 3) return InvalidInput("bad point " + point);
      rp.offset = Eigen::Vector3d(x, y, z);
    }
    auto sketch = ReadSketchCsv(Root(sketch_rel));
    if (!sketch.ok()) return sketch.status();
    ex.targets.push_back(SketchTarget{rp, std::move(sketch).value(), 1.0});
  }
  return ex;
}

Expected<SolveResult> Paper::Decoupled(const Example& ex, double alpha, double beta, double gamma, int cps,
                                       int segments) {
  auto solver = SketchSolver::Create(ex.model, ex.targets);
  if (!solver.ok()) return solver.status();
  SolveOptions o;
  o.geometric.alpha = alpha;
  o.geometric.control_points = cps;
  o.timing.beta = beta;
  o.timing.gamma = gamma;
  o.timing.segments = segments;
  return (*solver)->Solve(o);
}

Paper::Checked Paper::Check(const Example& ex, const SampledTrajectory& sampled, const std::string& name) {
  // Round trip through the file a controller (or `sketchmimic check`) would read.
  Checked c;
  ++checked_;
  const std::string path = (fs::path(traj_dir_) / (name + ".csv")).string();
  Status s = WriteTrajectory(path, sampled, TrajectoryFormat::kCsv);
  if (!s.ok()) {
    std::cerr << "sketchmimic: " << s.message() << "\n";
    return c;
  }
  auto back = ReadTrajectoryCsv(path, *ex.model, ex.model->NeutralConfiguration());
  if (!back.ok()) {
    std::cerr << "sketchmimic: " << back.status().message() << "\n";
    return c;
  }
  c.ratios = CheckSampledTrajectory(*ex.model, *back, true);
  c.pass = c.ratios.Max() <= 1.0 + 1e-3 && c.ratios.position_excess <= 1e-9;
  if (c.pass) ++passed_;
  return c;
}

Paper::Checked Paper::Check(const Example& ex, const Trajectory& trajectory, const std::string& name) {
  auto sampled = SampleTrajectory(*ex.model, trajectory, 1000.0);
  if (!sampled.ok()) {
    ++checked_;
    std::cerr << "sketchmimic: " << sampled.status().message() << "\n";
    return {};
  }
  return Check(ex, *sampled, name);
}

Status Paper::Figure(const std::string& name, const std::vector<PlotAxes>& panels, int columns, int w, int h) {
  return WritePlotPng((fs::path(fig_dir_) / (name + ".png")).string(), RenderPlotGrid(panels, columns, w, h));
}

Status Paper::WriteScene(const std::string& name, const Example& ex, const SolveResult& r, double alpha, double beta,
                         double gamma, int cps) {
  if (a_.scenes_dir.empty()) return Status::Ok();
  const fs::path path = fs::path(a_.scenes_dir) / (name + ".scene.json");
  SceneFile scene;
  // Keep a camera someone chose in the editor.
  if (fs::exists(path)) {
    auto old = ReadSceneFile(path.string());
    if (old.ok()) scene.camera = old->camera;
  }
  std::error_code ec;
  const fs::path base = fs::absolute(path.parent_path(), ec);
  scene.robot = fs::relative(fs::absolute(Root(ex.robot_rel), ec), base, ec).string();
  for (const SketchTarget& t : ex.targets) {
    scene.points.push_back(ScenePoint{ex.model->links[t.point.link].name, t.point.offset, t.weight, t.sketch});
  }
  scene.alpha = alpha;
  scene.beta = beta;
  scene.gamma = gamma;
  scene.control_points = cps;
  scene.joints.assign(ex.model->nq(), 0.0);
  scene.result = MakeSceneResult(ex.model->DofNames(), r.trajectory);
  SM_RETURN_IF_ERROR(WriteSceneFile(path.string(), scene));
  return Status::Ok();
}

void Paper::Render(const std::string& scene_name, double time) {
  if (a_.no_render || a_.scenes_dir.empty() || a_.editor.empty() || !fs::exists(a_.editor)) return;
  const std::string scene = (fs::path(a_.scenes_dir) / (scene_name + ".scene.json")).string();
  const std::string png = (fs::path(fig_dir_) / ("scene_" + scene_name + ".png")).string();
  const std::string cmd = "'" + a_.editor + "' --headless --scene '" + scene + "' --time " + Fmt("%.3f", time) +
                          " --size 1280x800 --screenshot '" + png + "' > /dev/null 2>&1";
  if (std::system(cmd.c_str()) == 0) {
    rendered_.push_back(scene_name);
  } else {
    std::cerr << "sketchmimic: rendering " << scene << " with the editor failed (skipped)\n";
  }
}

PlotSeries Line(std::vector<double> x, std::vector<double> y, Rgb color, std::string label, double width = 2.0) {
  PlotSeries s;
  s.x = std::move(x);
  s.y = std::move(y);
  s.color = color;
  s.label = std::move(label);
  s.width = width;
  return s;
}

// Positions of a robot point along s (for path plots), axes picked by index.
std::pair<std::vector<double>, std::vector<double>> PointPath(const RobotModel& m, const RobotPoint& p,
                                                              const JointPath& path, int ax, int ay) {
  RobotData data(m);
  std::vector<double> xs, ys;
  Eigen::VectorXd q;
  for (int i = 0; i <= 400; ++i) {
    path.Evaluate(i / 400.0, &q);
    (void)ForwardKinematics(m, data, q);
    const Eigen::Vector3d x = PointPosition(m, data, p);
    xs.push_back(x[ax]);
    ys.push_back(x[ay]);
  }
  return {xs, ys};
}

std::pair<std::vector<double>, std::vector<double>> SketchPath(const Sketch& s, int ax, int ay) {
  std::vector<double> xs, ys;
  for (const auto& x : s.x) {
    xs.push_back(x[ax]);
    ys.push_back(x[ay]);
  }
  return {xs, ys};
}

// ---------------------------------------------------------------------------

Status Paper::TableOne() {
  auto ex = Load("robots/planar4.urdf", {{"tip", "assets/sketches/planar4_loops.csv"}});
  if (!ex.ok()) return ex.status();
  Emit("## Table I and Fig. 3: the smoothing weight α\n\n"
       "planar4 (reach 6 m), the loops stroke (`assets/sketches/planar4_loops.csv`, 3 s, slow start and fast middle), "
       "16 control points, time-optimal timing (β = 0). Deviation is the root of the geometric MSE (eq. 3); "
       "execution time is t_f.\n\n");
  const std::vector<double> alphas{0, 1e-12, 1e-10, 1e-8, 1e-6, 1e-4, 1e-3};
  const std::map<double, std::pair<double, double>> paper{{0, {0.042, 4.69}}, {1e-12, {0.226, 2.69}},
                                                          {1e-10, {0.459, 2.11}}, {1e-8, {0.960, 0.92}}};
  Table t{{"α", "paper: deviation", "paper: t_f (s)", "RMS deviation (m)", "geometric MSE (m²)", "t_f (s)",
           "solve (ms)", "1 kHz check"}, {}};
  PlotAxes paths, speeds;
  paths.title = "tip path (x-z plane)";
  paths.x_label = "x (m)";
  paths.y_label = "z (m)";
  paths.equal_aspect = true;
  paths.legend_corner = PlotAxes::Corner::kBottomLeft;
  auto [sx, sy] = SketchPath(ex->targets[0].sketch, 0, 2);
  paths.series.push_back(Line(sx, sy, kPlotBlack, "sketch", 2.5));
  speeds.title = "tip speed along the path";
  speeds.x_label = "path parameter s";
  speeds.y_label = "speed (m/s)";
  int color = 0;
  std::map<double, double> deviation_at, duration_at;
  for (double alpha : alphas) {
    auto r = Decoupled(*ex, alpha, 0.0, 1.0, 16);
    if (!r.ok()) return r.status();
    const Checked c = Check(*ex, r->trajectory, Fmt("table1_alpha_%g", alpha));
    deviation_at[alpha] = std::sqrt(r->metrics.geometric_mse);
    duration_at[alpha] = r->metrics.duration;
    const auto p = paper.find(alpha);
    t.rows.push_back({Sci(alpha), p != paper.end() ? Num(p->second.first) : "", p != paper.end() ? Num(p->second.second) : "",
                      Num(std::sqrt(r->metrics.geometric_mse)), Num(r->metrics.geometric_mse), Num(r->metrics.duration),
                      Num(r->metrics.total_ms), CheckCell(c)});
    if (alpha == 0 || alpha == 1e-6 || alpha == 1e-4 || alpha == 1e-3) {
      const Rgb col = PlotColor(color++);
      auto [px, py] = PointPath(*ex->model, ex->targets[0].point, r->trajectory.path, 0, 2);
      paths.series.push_back(Line(px, py, col, "alpha = " + Sci(alpha), 1.5));
      auto prof = PointSpeedProfile(*ex->model, (*SketchSolver::Create(ex->model, ex->targets))->parameterization(), 0,
                                    ex->targets[0].point, r->trajectory);
      if (prof.ok()) speeds.series.push_back(Line(prof->s, prof->executed, col, "alpha = " + Sci(alpha)));
    }
  }
  Emit(t.Markdown() + "\n");
  SM_RETURN_IF_ERROR(Figure("fig3_alpha", {paths, speeds}, 2));
  Emit(Fmt("![Fig. 3 counterpart: paths and tip speeds for several α](results/fig3_alpha.png)\n\n"
           "As in the paper, a larger α gives a smoother path that deviates more from the sketch and executes "
           "faster: from α = 1e-8 to 1e-3 the RMS deviation grows from %s to %s m and t_f falls from %s to %s s. "
           "The α at which this starts differs from the paper's: f_c here is ∫‖p''(s)‖² ds over s ∈ [0, 1] in "
           "joint units (rad²) and f_g a mean in m², and the paper does not give its normalisation; our smoothing "
           "matters from about 1e-7 on. Below that it is negligible and t_f differs between α values only by the "
           "local optimum stage 1 lands in. The paper's deviations (0.04 to 0.96 on a 6 m arm) are far larger than "
           "ours at every α, its α = 0 path included; its sketch and deviation measure are not given exactly.\n\n",
           Num(deviation_at.at(1e-8)).c_str(), Num(deviation_at.at(1e-3)).c_str(), Num(duration_at.at(1e-8)).c_str(),
           Num(duration_at.at(1e-3)).c_str()));
  return Status::Ok();
}

Status Paper::FigureFive() {
  auto ex = Load("robots/planar4.urdf", {{"tip", "assets/sketches/planar4_loops.csv"}});
  if (!ex.ok()) return ex.status();
  const int segments = 60, cps = 16;
  const double gamma = 0.01;
  Emit(Fmt("## Fig. 5: decoupled vs coupled vs iterative decoupled\n\n"
           "planar4 (reach 6 m), the loops stroke, γ = %g, %d control points, the same knots and IK-seeded initial "
           "control points for every method, K = %d time segments for every method. Decoupled (D) is sketchmimic's "
           "solver (α = 1e-8, and α = 0 and 1e-6); coupled (C, eq. 9) optimizes control points and path speeds together in "
           "Ipopt with the limits at the segment nodes and midpoints; iterative decoupled (ID, eq. 10) puts stage 2 "
           "inside stage 1's objective (Ipopt, L-BFGS, finite-difference gradients of the inner optimum). C and ID "
           "stop at %g s or 3000 iterations. C's own timing breaks the limits between its constraint points, so its "
           "path is re-timed by stage 2 with the 1 kHz check (its uncertified figures are listed too). "
           "J = f_g + β f_t + γ t_f is the objective all three minimize.\n\n",
           gamma, cps, segments, a_.budget));
  Table t{{"β", "method", "f_g: geometric MSE (m²)", "f_t: temporal MSE (s²)", "t_f (s)", "J", "compute (ms)",
           "iterations", "stopped", "1 kHz check"}, {}};
  const std::vector<double> betas{0.0, 1.0, 10.0};
  const std::vector<double> alphas{0.0, 1e-8, 1e-6};
  std::vector<std::string> cats;
  // Bars: D at alpha = 1e-8 and 1e-6, C, ID.
  std::vector<PlotBarSet> sets{{"decoupled, alpha = 1e-8", PlotColor(0), {}},
                               {"decoupled, alpha = 1e-6", PlotColor(5), {}},
                               {"coupled", PlotColor(1), {}},
                               {"iterative decoupled", PlotColor(2), {}}};
  PlotAxes fg, ft, tf, ms;
  std::vector<double> ratio_c, ratio_id, mse_ratio, time_ratio, recovered;
  bool baselines_lower = true;
  std::vector<std::array<double, 4>> bar_values[4];
  std::vector<std::pair<std::string, double>> pollard_vs;
  std::vector<double> stretch;  // t_f / T_f of the decoupled runs
  std::string notes;
  const auto objective = [&](const SolveMetrics& m, double beta) {
    return m.geometric_mse + beta * m.temporal_mse + gamma * m.duration;
  };
  for (double beta : betas) {
    cats.push_back(Fmt("beta = %g", beta));
    const auto row = [&](const std::string& method, const SolveMetrics& m, double ms_value, int iterations,
                         const std::string& stopped, const Checked& chk) {
      t.rows.push_back({Fmt("%g", beta), method, Num(m.geometric_mse), Num(m.temporal_mse), Num(m.duration),
                        Num(objective(m, beta)), Num(ms_value), std::to_string(iterations), stopped, CheckCell(chk)});
    };
    std::vector<SolveMetrics> dm;
    for (double alpha : alphas) {
      auto r = Decoupled(*ex, alpha, beta, gamma, cps, segments);
      if (!r.ok()) return r.status();
      row("D, α = " + Sci(alpha), r->metrics, r->metrics.total_ms,
          r->metrics.geometric_iterations + r->metrics.timing_iterations,
          r->metrics.geometric_status.find("iteration_limit") != std::string::npos ? "stage 1 at its iteration limit" : "converged",
          Check(*ex, r->trajectory, Fmt("fig5_D_a%g_b%g", alpha, beta)));
      dm.push_back(r->metrics);
    }
    BaselineOptions bo;
    bo.beta = beta;
    bo.gamma = gamma;
    bo.control_points = cps;
    bo.segments = segments;
    bo.max_iterations = 3000;
    bo.max_seconds = a_.budget;
    const auto stopped = [&](const BaselineResult& r) {
      return r.status == "iteration_limit" ? (r.compute_ms >= 0.98e3 * a_.budget ? "time budget" : "iteration limit")
                                           : r.status;
    };
    // A baseline that fails (e.g. its budget-limited path admits no feasible timing)
    // gets a "failed" row and NaN metrics, which the ranges below leave out; the page
    // goes on. Only a cancel stops it.
    const auto baseline = [&](const char* method, const Expected<BaselineResult>& r, BaselineResult* out) -> Status {
      if (r.ok()) {
        *out = *r;
        row(method, out->metrics, out->compute_ms, out->iterations, stopped(*out),
            Check(*ex, out->trajectory, Fmt("fig5_%s_b%g", method, beta)));
        return Status::Ok();
      }
      if (r.status().code() == StatusCode::kCancelled) return r.status();
      out->metrics.geometric_mse = out->metrics.temporal_mse = out->metrics.duration = NAN;
      out->compute_ms = NAN;
      out->status = "failed: " + r.status().message();
      t.rows.push_back({Fmt("%g", beta), method, "", "", "", "", "", "", out->status, ""});
      return Status::Ok();
    };
    BaselineResult rc, ri;
    std::cerr << "coupled, beta " << beta << " ...\n";
    auto rc_or = SolveCoupled(ex->model, ex->targets, bo);
    SM_RETURN_IF_ERROR(baseline("C", rc_or, &rc));
    if (rc_or.ok()) {
      const SolveMetrics& u = rc.uncertified;
      t.rows.push_back({"", "C, own timing (uncertified)", Num(u.geometric_mse), Num(u.temporal_mse),
                        Num(u.duration), Num(objective(u, beta)), "", "", "", Fmt("limits up to %.3f", u.ratios.Max())});
    }
    std::cerr << "iterative decoupled, beta " << beta << " ...\n";
    SM_RETURN_IF_ERROR(baseline("ID", SolveIterativeDecoupled(ex->model, ex->targets, bo), &ri));
    // Bar values per set: geometric, temporal, duration, compute time.
    const SolveMetrics* of[4] = {&dm[1], &dm[2], &rc.metrics, &ri.metrics};
    const double time_of[4] = {dm[1].total_ms, dm[2].total_ms, rc.compute_ms, ri.compute_ms};
    for (int k = 0; k < 4; ++k) bar_values[k].push_back({of[k]->geometric_mse, of[k]->temporal_mse, of[k]->duration, time_of[k]});
    const SolveMetrics& d = dm[1];
    ratio_c.push_back(rc.compute_ms / d.total_ms);
    ratio_id.push_back(ri.compute_ms / d.total_ms);
    mse_ratio.push_back(std::fmin(rc.metrics.geometric_mse, ri.metrics.geometric_mse) / d.geometric_mse);
    time_ratio.push_back(std::fmax(rc.metrics.duration, ri.metrics.duration) / d.duration);
    notes += Fmt("- β = %g: C took %.0f× and ID %.0f× the compute time of D (α = 1e-8). J: D %s (α = 1e-8), %s "
                 "(α = 1e-6); C %s; ID %s.\n",
                 beta, ratio_c.back(), ratio_id.back(), Num(objective(d, beta)).c_str(),
                 Num(objective(dm[2], beta)).c_str(), Num(objective(rc.metrics, beta)).c_str(),
                 Num(objective(ri.metrics, beta)).c_str());
    const double best = std::fmin(objective(rc.metrics, beta), objective(ri.metrics, beta));
    baselines_lower = baselines_lower && best < objective(d, beta);
    recovered.push_back((objective(d, beta) - objective(dm[2], beta)) / (objective(d, beta) - best));
    pollard_vs.push_back({Fmt("%g", beta), d.geometric_mse});
    stretch.push_back(d.duration / d.sketch_duration);
  }
  Emit(t.Markdown() + "\n");
  PlotAxes* panels[4] = {&fg, &ft, &tf, &ms};
  for (int p = 0; p < 4; ++p) {
    panels[p]->categories = cats;
    panels[p]->bars = sets;
    for (int k = 0; k < 4; ++k) {
      for (const auto& v : bar_values[k]) panels[p]->bars[k].values.push_back(v[p]);
    }
  }
  fg.title = "geometric objective f_g (m^2)";
  ft.title = "temporal objective f_t (s^2)";
  tf.title = "execution time t_f (s)";
  ms.title = "compute time (ms, log scale)";
  ms.log_y = true;
  ft.legend = tf.legend = ms.legend = false;
  fg.legend_corner = PlotAxes::Corner::kTopLeft;
  SM_RETURN_IF_ERROR(Figure("fig5_methods", {fg, ft, tf, ms}, 2, 600, 380));
  // Failed runs are NaN and left out of the ranges.
  const auto finite = [](std::vector<double> v) {
    v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
    std::sort(v.begin(), v.end());
    if (v.empty()) v.push_back(NAN);
    return v;
  };
  ratio_c = finite(ratio_c);
  ratio_id = finite(ratio_id);
  mse_ratio = finite(mse_ratio);
  time_ratio = finite(time_ratio);
  recovered = finite(recovered);
  Emit("![Fig. 5 counterpart](results/fig5_methods.png)\n\n" + notes +
       Fmt("\nCompute-time ratio to decoupled (α = 1e-8), measured in this run: coupled %.0f× to %.0f× (median %.0f×), "
           "iterative decoupled %.0f× to %.0f× (median %.0f×).\n\n",
           ratio_c.front(), ratio_c.back(), ratio_c[ratio_c.size() / 2], ratio_id.front(), ratio_id.back(),
           ratio_id[ratio_id.size() / 2]) +
       (!baselines_lower ? std::string("**In this run C or ID did not reach a lower J than D at every β** (see the "
                                       "table); the paragraph below describes the usual outcome.\n\n")
                         : std::string()) +
       Fmt("C and ID reach a lower J than D, and the reason is visible in the table: they take "
           "%.0f×–%.0f× D's geometric MSE to cut the motion to %.0f–%.0f %% of D's t_f. With f_g in m² and "
           "planar4's loops a few metres wide, γ t_f outweighs f_g, and an optimizer that sees both trades shape "
           "for time. D's stage 1 never sees the timing — the decoupling's known risk (paper section V) — and "
           "keeps the shape; a larger α (1e-6 above, smoother and faster paths) closes %.0f–%.0f %% of the gap in J "
           "at D's speed. Runs that stopped at the time budget had not converged, so their compute-time "
           "ratios are lower bounds.\n\n",
           mse_ratio.front(), mse_ratio.back(), 100 * time_ratio.front(), 100 * time_ratio.back(),
           100 * recovered.front(), 100 * recovered.back()));

  // Pollard et al. 2002: the sketch's clock, the path gives way.
  auto rp = SolvePollard(ex->model, ex->targets);
  if (!rp.ok()) return rp.status();
  const Checked pc = Check(*ex, rp->trajectory, "pollard");
  Emit("### Pollard et al. (2002)-style baseline\n\n"
       "Tracks the sketch's IK at the sketch's own timing (t_f = T_f, f_t = 0) under the position, velocity, "
       "acceleration and torque limits, giving way on the path where the robot cannot keep up "
       "(`sketchmimic solve --method pollard`).\n\n");
  Table pt{{"method", "geometric MSE (m²)", "t_f (s)", "compute (ms)", "1 kHz check"}, {}};
  pt.rows.push_back({"Pollard-style tracking", Num(rp->geometric_mse), Num(rp->trajectory.t.back()), Num(rp->compute_ms),
                     CheckCell(pc)});
  const double d_mse = pollard_vs.front().second;
  pt.rows.push_back({"decoupled, α = 1e-8 (any β: stage 1 does not see β)", Num(d_mse), "see above", "see above",
                     "see above"});
  Emit(pt.Markdown() +
       Fmt("\nPaper: Pollard ≈ 0.3, about 10× worse than decoupled. Here Pollard's geometric MSE is %.0f× "
           "decoupled's: this sketch is far faster than planar4 can go (the decoupled trajectories take %.1f–%.1f× "
           "T_f), so keeping the sketch's clock makes the tip cut every loop short, while the decoupled method "
           "keeps the shape and gives up time.\n\n",
           rp->geometric_mse / d_mse, *std::min_element(stretch.begin(), stretch.end()),
           *std::max_element(stretch.begin(), stretch.end())));

  // The example scene: the loops at the editor's defaults.
  auto scene = Decoupled(*ex, 1e-8, 1.0, gamma, cps);
  if (!scene.ok()) return scene.status();
  Check(*ex, scene->trajectory, "scene_planar4_loops");
  SM_RETURN_IF_ERROR(WriteScene("planar4_loops", *ex, *scene, 1e-8, 1.0, gamma, cps));
  Render("planar4_loops", 0.45 * scene->metrics.duration);
  return Status::Ok();
}

Status Paper::FigureSix() {
  auto ex = Load("robots/planar4.urdf", {{"tip", "assets/sketches/planar4_hammer.csv"}});
  if (!ex.ok()) return ex.status();
  const double alpha = 1e-7, gamma = 0.01;
  const int cps = 24;
  Emit(Fmt("## Fig. 6: the hammer, tip speed for several β\n\n"
           "planar4, the hammer stroke (`assets/sketches/planar4_hammer.csv`: three strikes, each a 0.25 s fall "
           "accelerating into the anvil, an instantaneous rebound and a 0.9 s rise; 3.45 s), α = %g, γ = %g, "
           "%d control points. The rebound cannot be followed exactly (the velocity reverses instantly).\n\n",
           alpha, gamma, cps));
  Table t{{"β", "t_f (s)", "f_t: temporal MSE (s²)", "RMS timing error / t_f", "geometric MSE (m²)", "solve (ms)",
           "1 kHz check"}, {}};
  auto solver = SketchSolver::Create(ex->model, ex->targets);
  if (!solver.ok()) return solver.status();
  PlotAxes actual, tempo;
  actual.title = "tip speed along the path";
  tempo.title = "tip speed at the sketch's tempo (x t_f / T_f)";
  for (auto* p : {&actual, &tempo}) {
    p->x_label = "path parameter s";
    p->y_label = "speed (m/s)";
  }
  const std::vector<double> betas{0.0, 1.0, 10.0, 100.0};
  std::vector<double> errors;
  std::optional<SolveResult> for_scene;
  for (size_t k = 0; k < betas.size(); ++k) {
    auto r = Decoupled(*ex, alpha, betas[k], gamma, cps);
    if (!r.ok()) return r.status();
    const Checked c = Check(*ex, r->trajectory, Fmt("fig6_b%g", betas[k]));
    const SolveMetrics& m = r->metrics;
    errors.push_back(m.temporal_mse);
    t.rows.push_back({Fmt("%g", betas[k]), Num(m.duration), Num(m.temporal_mse), Fmt("%.2f %%", 100 * std::sqrt(m.temporal_mse) / m.duration),
                      Num(m.geometric_mse), Num(m.total_ms), CheckCell(c)});
    auto prof = PointSpeedProfile(*ex->model, (*solver)->parameterization(), 0, ex->targets[0].point, r->trajectory);
    if (!prof.ok()) return prof.status();
    if (k == 0) {
      actual.series.push_back(Line(prof->s, prof->desired, kPlotBlack, "sketch", 2.5));
      tempo.series.push_back(Line(prof->s, prof->desired, kPlotBlack, "sketch", 2.5));
    }
    std::vector<double> scaled = prof->executed;
    for (double& v : scaled) v *= m.duration / m.sketch_duration;
    actual.series.push_back(Line(prof->s, prof->executed, PlotColor(k), Fmt("beta = %g", betas[k])));
    tempo.series.push_back(Line(prof->s, scaled, PlotColor(k), Fmt("beta = %g", betas[k])));
    if (betas[k] == 10.0) for_scene = *r;
  }
  Emit(t.Markdown() + "\n");
  SM_RETURN_IF_ERROR(Figure("fig6_hammer", {actual, tempo}, 2));
  bool falling = true;
  for (size_t k = 1; k < errors.size(); ++k) falling = falling && errors[k] < errors[k - 1];
  Emit("![Fig. 6 counterpart: hammer tip speed for several β](results/fig6_hammer.png)\n\n" +
       std::string(falling ? "The temporal error falls monotonically as β rises, as in the paper. "
                           : "**The temporal error does not fall monotonically with β in this run.** ") +
       "f_t is in s² and grows with t_f², so the RMS timing error relative to t_f is listed too. At β = 0 the arm "
       "sweeps the strokes at its own best speed (the paper's \"waving\"); with β the falls are fast and the rises "
       "slow, and the robot takes longer overall so that the relative phases match.\n\n");
  if (for_scene) {
    SM_RETURN_IF_ERROR(WriteScene("planar4_hammer", *ex, *for_scene, alpha, 10.0, gamma, cps));
    Render("planar4_hammer", 0.3 * for_scene->metrics.duration);
  }
  return Status::Ok();
}

Status Paper::FigureSeven() {
  auto ex = Load("robots/unitree_g1_29dof.urdf", {{"left_rubber_hand", "assets/sketches/golf_left_hand.csv"},
                                                  {"right_rubber_hand", "assets/sketches/golf_right_hand.csv"},
                                                  {"head_link@0.03,0,0.40", "assets/sketches/golf_head.csv"}});
  if (!ex.ok()) return ex.status();
  const double alpha = 1e-8, gamma = 0.01;
  const int cps = 24;
  Emit(Fmt("## Fig. 7: golf swing on the Unitree G1\n\n"
           "The CMU swing (`assets/mocap/cmu/64_08.bvh` from frame 1, frame 0 being a T-pose: %zu frames, %.2f s) on "
           "the 29-DOF Unitree G1 with a fixed "
           "pelvis: the left hand, right hand and head are mimicked, their BVH positions taken relative to the "
           "Hips joint so the pelvis' own translation is removed (see [mocap.md](mocap.md) for the transform). α = %g, "
           "γ = %g, %d control points.\n\n",
           ex->targets[0].sketch.t.size(), ex->targets[0].sketch.t.back() - ex->targets[0].sketch.t.front(), alpha,
           gamma, cps));
  Table t{{"β", "paper: t_f (s)", "t_f (s)", "f_t: temporal MSE (s²)", "RMS timing error / t_f", "geometric MSE (m²)",
           "solve (ms)", "1 kHz check"}, {}};
  auto solver = SketchSolver::Create(ex->model, ex->targets);
  if (!solver.ok()) return solver.status();
  PlotAxes actual, tempo;
  actual.title = "left hand speed along the path";
  tempo.title = "left hand speed at the sketch's tempo";
  for (auto* p : {&actual, &tempo}) {
    p->x_label = "path parameter s";
    p->y_label = "speed (m/s)";
    p->legend_corner = PlotAxes::Corner::kTopLeft;
  }
  const std::vector<std::pair<double, std::string>> betas{{0.0, "4.5"}, {100.0, ""}, {800.0, "7.8"}};
  std::optional<SolveResult> for_scene;
  double first_duration = 0, last_duration = 0;
  for (size_t k = 0; k < betas.size(); ++k) {
    const double beta = betas[k].first;
    auto r = Decoupled(*ex, alpha, beta, gamma, cps);
    if (!r.ok()) return r.status();
    const Checked c = Check(*ex, r->trajectory, Fmt("fig7_b%g", beta));
    const SolveMetrics& m = r->metrics;
    t.rows.push_back({Fmt("%g", beta), betas[k].second, Num(m.duration), Num(m.temporal_mse),
                      Fmt("%.2f %%", 100 * std::sqrt(m.temporal_mse) / m.duration), Num(m.geometric_mse),
                      Num(m.total_ms), CheckCell(c)});
    auto prof = PointSpeedProfile(*ex->model, (*solver)->parameterization(), 0, ex->targets[0].point, r->trajectory);
    if (!prof.ok()) return prof.status();
    if (k == 0) {
      actual.series.push_back(Line(prof->s, prof->desired, kPlotBlack, "mocap", 2.5));
      tempo.series.push_back(Line(prof->s, prof->desired, kPlotBlack, "mocap", 2.5));
    }
    std::vector<double> scaled = prof->executed;
    for (double& v : scaled) v *= m.duration / m.sketch_duration;
    actual.series.push_back(Line(prof->s, prof->executed, PlotColor(k), Fmt("beta = %g", beta)));
    tempo.series.push_back(Line(prof->s, scaled, PlotColor(k), Fmt("beta = %g", beta)));
    if (beta == 800.0) for_scene = *r;
    if (k == 0) first_duration = m.duration;
    last_duration = m.duration;
  }
  Emit(t.Markdown() + "\n");
  SM_RETURN_IF_ERROR(Figure("fig7_golf", {actual, tempo}, 2));
  Emit(Fmt("![Fig. 7 counterpart: left-hand speed for β = 0 and large β](results/fig7_golf.png)\n\n"
           "As in the paper, β = 0 runs the whole swing at the robot's best speed, backswing included, and a large β "
           "slows it so that the slow backswing and the fast downswing keep their proportions (right plot: at the "
           "sketch's tempo the β = 800 profile lies on the mocap's). β = 800 takes %.2f× as long as β = 0 (paper: "
           "7.8 / 4.5 = 1.73×). Our durations are shorter than the paper's because the G1's limits (its URDF's "
           "speeds and efforts, and the accelerations in `robots/unitree_g1_29dof.limits.json`) are not those of "
           "the paper's human-like humanoid, and our swing is the %.2f s of this CMU take; the paper does not say "
           "how long its excerpt was. The pelvis, fixed on our G1, is not mimicked (the paper's fourth point).\n\n",
           last_duration / first_duration, ex->targets[0].sketch.t.back() - ex->targets[0].sketch.t.front()));
  if (for_scene) {
    SM_RETURN_IF_ERROR(WriteScene("g1_golf", *ex, *for_scene, alpha, 800.0, gamma, cps));
    Render("g1_golf", 0.55 * for_scene->metrics.duration);
  }
  return Status::Ok();
}

Status Paper::Hello() {
  auto ex = Load("robots/staubli_tx90l.urdf", {{"tool0", "assets/sketches/hello_tx90l.csv"}});
  if (!ex.ok()) return ex.status();
  const double alpha = 1e-9, gamma = 0.01;
  const int cps = 48;
  const Sketch& sk = ex->targets[0].sketch;
  double length = 0;
  for (size_t i = 1; i < sk.x.size(); ++i) length += (sk.x[i] - sk.x[i - 1]).norm();
  Emit(Fmt("## Hello on the Staubli TX90L\n\n"
           "The cursive \"hello\" (`assets/sketches/hello_tx90l.csv`, built from the Hershey script glyphs with "
           "mouse-like timing: %.2f m, %.2f s) in the plane x = 0.60 m, α = %g, γ = %g, %d control points, the "
           "TX90L's data-sheet speeds and efforts with the estimated accelerations of "
           "`robots/staubli_tx90l.limits.json`.\n\n",
           length, sk.t.back() - sk.t.front(), alpha, gamma, cps));
  Table t{{"run", "stroke length (m)", "T_f (s)", "geometric MSE (m²)", "f_t: temporal MSE (s²)", "t_f (s)",
           "solve (ms)", "1 kHz check"}, {}};
  t.rows.push_back({"paper", "3.68", "12.13", "0.02", "0.13", "18", "", ""});
  std::optional<SolveResult> shown;
  double beta0_duration = 0;
  for (double beta : {0.0, 1.0}) {
    auto r = Decoupled(*ex, alpha, beta, gamma, cps);
    if (!r.ok()) return r.status();
    const Checked c = Check(*ex, r->trajectory, Fmt("hello_b%g", beta));
    const SolveMetrics& m = r->metrics;
    t.rows.push_back({Fmt("β = %g", beta), Num(length), Num(m.sketch_duration), Num(m.geometric_mse),
                      Num(m.temporal_mse), Num(m.duration), Num(m.total_ms), CheckCell(c)});
    if (beta == 1.0) shown = *r;
    if (beta == 0.0) beta0_duration = m.duration;
  }
  Emit(t.Markdown() + "\n");
  PlotAxes path, speed;
  path.title = "hello: sketch and tool path (y-z plane)";
  path.x_label = "y (m)";
  path.y_label = "z (m)";
  path.equal_aspect = true;
  path.legend_corner = PlotAxes::Corner::kTopLeft;
  auto [sx, sy] = SketchPath(sk, 1, 2);
  path.series.push_back(Line(sx, sy, kPlotBlack, "sketch", 3.0));
  auto [px, py] = PointPath(*ex->model, ex->targets[0].point, shown->trajectory.path, 1, 2);
  path.series.push_back(Line(px, py, PlotColor(1), "tool0 (beta = 1)", 1.5));
  auto solver = SketchSolver::Create(ex->model, ex->targets);
  if (!solver.ok()) return solver.status();
  auto prof = PointSpeedProfile(*ex->model, (*solver)->parameterization(), 0, ex->targets[0].point, shown->trajectory, 400);
  if (!prof.ok()) return prof.status();
  std::vector<double> scaled = prof->executed;
  for (double& v : scaled) v *= shown->metrics.duration / shown->metrics.sketch_duration;
  speed.title = "tool speed at the sketch's tempo";
  speed.x_label = "path parameter s";
  speed.y_label = "speed (m/s)";
  speed.series.push_back(Line(prof->s, prof->desired, kPlotBlack, "sketch", 2.0));
  speed.series.push_back(Line(prof->s, scaled, PlotColor(1), "robot x t_f / T_f", 1.5));
  SM_RETURN_IF_ERROR(Figure("hello_tx90l", {path, speed}, 2, 700, 420));
  Emit(Fmt("![Hello: path and speed](results/hello_tx90l.png)\n\n"
           "Our TX90L writes the word in %.0f %% of the sketch's time: with its data-sheet joint speeds (6.8 to "
           "13.3 rad/s) and our acceleration estimates it is not the bottleneck the paper's 18 s suggests; the paper "
           "does not give the limits its robot ran with. The relative temporal MSE is small because the robot can "
           "keep the stroke's relative timing at any overall pace, and it needs no slowing down to do so (β = 1 "
           "costs %.0f ms of execution time over β = 0). The geometric MSE is far below the paper's 0.02 (whose unit "
           "the paper does not state; in m² it would be a 14 cm RMS error on a 3.7 m word).\n\n",
           100 * shown->metrics.duration / shown->metrics.sketch_duration,
           1000 * (shown->metrics.duration - beta0_duration)));
  SM_RETURN_IF_ERROR(WriteScene("tx90l_hello", *ex, *shown, alpha, 1.0, gamma, cps));
  Render("tx90l_hello", 0.6 * shown->metrics.duration);
  return Status::Ok();
}

std::string MachineDescription() {
  std::ifstream cpu("/proc/cpuinfo");
  std::string line, model = "unknown CPU";
  while (std::getline(cpu, line)) {
    if (line.rfind("model name", 0) == 0) {
      model = line.substr(line.find(':') + 2);
      break;
    }
  }
  return Fmt("%s, %ld cores", model.c_str(), ::sysconf(_SC_NPROCESSORS_ONLN));
}

int Paper::Run() {
  const auto t0 = Clock::now();
  if (a_.out_dir.empty()) a_.out_dir = Root("docs");
  fig_dir_ = (fs::path(a_.out_dir) / "results").string();
  std::error_code ec;
  fs::create_directories(fig_dir_, ec);
  if (ec) return ReportError(Status(StatusCode::kIoError, fig_dir_ + ": cannot create (" + ec.message() + ")"));
  if (!a_.scenes_dir.empty()) {
    fs::create_directories(a_.scenes_dir, ec);
    if (ec) return ReportError(Status(StatusCode::kIoError, a_.scenes_dir + ": cannot create (" + ec.message() + ")"));
  }
  if (!a_.keep_trajectories.empty()) {
    traj_dir_ = a_.keep_trajectories;
    fs::create_directories(traj_dir_, ec);
  } else {
    char tmpl[] = "/tmp/sketchmimic-paper-XXXXXX";
    if (!::mkdtemp(tmpl)) return ReportError(Status(StatusCode::kIoError, "cannot create a temporary folder"));
    traj_dir_ = tmpl;
  }
  const std::time_t now = std::time(nullptr);
  char date[64];
  std::strftime(date, sizeof(date), "%Y-%m-%d", std::localtime(&now));
  Emit(std::string("# Results: the paper's experiments on sketchmimic\n\n") +
       "Generated by `sketchmimic bench paper` (via `scripts/paper-results`) on " + date + ", on " +
       MachineDescription() + (a_.quick ? ", **quick mode (short baseline budgets; not the published figures)**" : "") +
       ". Every number on this page is printed by that command as it runs; rerun it to reproduce them. "
       "Compute times are single runs on a shared, noisy machine: compare them as ratios within one run. "
       "Every trajectory was written at 1 kHz, read back, and checked like `sketchmimic check` does "
       "(\"1 kHz check\": pass, with the worst ratio of velocity, acceleration or torque to its limit).\n\n");
  Emit("Paper figures refer to `../shared/paper.md` (Interactive Generation of Dynamically Feasible Robot "
       "Trajectories from Sketches Using Temporal Mimicking).\n\n");
  for (const auto& step : std::vector<std::function<Status()>>{[this] { return TableOne(); }, [this] { return FigureFive(); },
                                                               [this] { return FigureSix(); },
                                                               [this] { return FigureSeven(); }, [this] { return Hello(); }}) {
    const Status s = step();
    if (!s.ok()) return ReportError(s);
  }
  if (!rendered_.empty()) {
    Emit("## The examples in the editor\n\nEach example above is saved as a scene in `assets/scenes/` (the editor's "
         "*Examples* menu opens them, result included). Rendered by `sketchmimic-editor --headless`:\n\n");
    for (const auto& name : rendered_) Emit("![" + name + "](results/scene_" + name + ".png)\n\n");
  }
  const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  Emit(Fmt("---\n%d trajectories checked at 1 kHz, %d passed. The whole page took %.0f s to regenerate.\n", checked_,
           passed_, seconds));
  const Status s = WriteFileAtomic((fs::path(a_.out_dir) / "results.md").string(), md_.str());
  if (a_.keep_trajectories.empty()) fs::remove_all(traj_dir_, ec);
  if (!s.ok()) return ReportError(s);
  std::cerr << "wrote " << (fs::path(a_.out_dir) / "results.md").string() << "\n";
  return passed_ == checked_ ? kExitOk : kExitFailure;
}

std::string DefaultEditor() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return "";
  return (self.parent_path() / "sketchmimic-editor").string();
}

}  // namespace

void RegisterBenchCommands(CLI::App& app, int& exit_code) {
  static PaperArgs paper;
  CLI::App* bench = app.add_subcommand("bench", "Benchmarks and the paper's experiments");
  bench->require_subcommand(1);
  CLI::App* p = bench->add_subcommand("paper", "Rerun the paper's experiments and write docs/results.md with figures");
  p->add_option("--root", paper.root, "Repository root (robots/, assets/)")->capture_default_str();
  p->add_option("--out-dir", paper.out_dir, "Where results.md and results/*.png go (default: ROOT/docs)");
  p->add_option("--scenes-dir", paper.scenes_dir, "Also write the example scenes here (e.g. ROOT/assets/scenes)");
  p->add_option("--editor", paper.editor, "Editor binary for scene renders (default: next to this binary)");
  p->add_option("--budget", paper.budget, "Seconds per coupled / iterative-decoupled solve")->capture_default_str();
  p->add_option("--keep-trajectories", paper.keep_trajectories, "Keep the checked 1 kHz trajectory CSVs in this folder");
  p->add_flag("--quick", paper.quick, "Short baseline budgets (2 s) for a smoke run; needs --out-dir");
  p->add_flag("--no-render", paper.no_render, "Skip the editor renders of the scenes");
  p->callback([&exit_code] {
    PaperArgs a = paper;
    if (a.quick) {
      if (a.out_dir.empty()) {
        exit_code = ReportError(InvalidInput("--quick needs --out-dir (it would overwrite the published results)"));
        return;
      }
      a.budget = std::min(a.budget, 2.0);
    }
    if (!(a.budget > 0)) {
      exit_code = ReportError(InvalidInput("--budget must be positive"));
      return;
    }
    if (a.editor.empty()) a.editor = DefaultEditor();
    exit_code = Paper(a).Run();
  });
}

}  // namespace sketchmimic::cli
