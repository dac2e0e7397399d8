// Table I (the smoothing weight) and Fig. 5 (decoupled vs coupled vs
// iterative decoupled, and the Pollard-style baseline).
#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <map>

#include "baselines/baselines.hpp"
#include "baselines/pollard.hpp"
#include "core/text.hpp"
#include "paper/paper.hpp"
#include "solve/profiles.hpp"

namespace sketchmimic::paper {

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
  auto [sx, sy] = SketchPath(ex->targets[0].stroke, 0, 2);
  paths.series.push_back(Line(sx, sy, kPlotBlack, "sketch", 2.5));
  speeds.title = "tip speed along the path";
  speeds.x_label = "path parameter s";
  speeds.y_label = "speed (m/s)";
  int color = 0;
  std::map<double, double> deviation_at, duration_at;
  for (double alpha : alphas) {
    auto r = Decoupled(*ex, alpha, 0.0, 1.0, 16);
    if (!r.ok()) return r.status();
    const Checked c = Check(*ex, r->trajectory, StrFormat("table1_alpha_%g", alpha));
    deviation_at[alpha] = std::sqrt(r->metrics.geometric_mse);
    duration_at[alpha] = r->metrics.duration;
    const auto p = paper.find(alpha);
    t.rows.push_back({Sci(alpha), p != paper.end() ? Num(p->second.first) : "", p != paper.end() ? Num(p->second.second) : "",
                      Num(std::sqrt(r->metrics.geometric_mse)), Num(r->metrics.geometric_mse), Num(r->metrics.duration),
                      Num(r->metrics.diagnostics.total_ms), CheckCell(c)});
    if (alpha == 0 || alpha == 1e-6 || alpha == 1e-4 || alpha == 1e-3) {
      const Rgb col = PlotColor(color++);
      auto [px, py] = PointPath(*ex->model, ex->targets[0].point, r->trajectory.path, 0, 2);
      paths.series.push_back(Line(px, py, col, "alpha = " + Sci(alpha), 1.5));
      auto prof = PointSpeedProfile(*ex->model, *ex->param, 0,
                                    ex->targets[0].point, r->trajectory);
      if (prof.ok()) speeds.series.push_back(Line(prof->s, prof->executed, col, "alpha = " + Sci(alpha)));
    }
  }
  Emit(t.Markdown() + "\n");
  SM_RETURN_IF_ERROR(Figure("fig3_alpha", {paths, speeds}, 2));
  Emit(StrFormat("![Fig. 3 counterpart: paths and tip speeds for several α](results/fig3_alpha.png)\n\n"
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

struct Paper::MethodsRun {
  double gamma = 0.01;
  int segments = 60, cps = 16;
  std::vector<std::string> cats;
  std::vector<std::array<double, 4>> bar_values[4];  // per set: f_g, f_t, t_f, compute
  std::vector<double> ratio_c, ratio_id, mse_ratio, time_ratio, recovered;
  bool baselines_lower = true;
  std::vector<std::pair<std::string, double>> pollard_vs;
  std::vector<double> stretch;  // t_f / T_f of the decoupled runs
  std::string notes;
  std::vector<double> plus_vs_c, plus_vs_d_ms;  // decoupled+: J / J(C) and compute / D's
  double Objective(const SolveMetrics& m, double beta) const {
    return m.geometric_mse + beta * m.temporal_mse + gamma * m.duration;
  }
};

Status Paper::FigureFive() {
  auto ex = Load("robots/planar4.urdf", {{"tip", "assets/sketches/planar4_loops.csv"}});
  if (!ex.ok()) return ex.status();
  MethodsRun run;
  const int segments = run.segments, cps = run.cps;
  const double gamma = run.gamma;
  Emit(StrFormat("## Fig. 5: decoupled vs coupled vs iterative decoupled\n\n"
           "planar4 (reach 6 m), the loops stroke, γ = %g, %d control points, the same knots and IK-seeded initial "
           "control points for every method, K = %d time segments for every method. Decoupled (D) is sketchmimic's "
           "solver (α = 1e-8, and α = 0 and 1e-6); coupled (C, eq. 9) optimizes control points and path speeds together in "
           "Ipopt with the limits at the segment nodes and midpoints; iterative decoupled (ID, eq. 10) puts stage 2 "
           "inside stage 1's objective (Ipopt, L-BFGS, finite-difference gradients of the inner optimum). C and ID "
           "stop at %g s or 3000 iterations. D+ is `--method decoupled+`: D's stage 1 then moved to lower J, "
           "the timing's cost in its objective and its gradient from stage 2's multipliers (docs/optimizer.md). "
           "C's own timing breaks the limits between its constraint points, so its "
           "path is re-timed by stage 2 with the 1 kHz check (its uncertified figures are listed too). "
           "J = f_g + β f_t + γ t_f is the objective every method here minimizes.\n\n",
           gamma, cps, segments, a_.budget));
  Table t{{"β", "method", "f_g: geometric MSE (m²)", "f_t: temporal MSE (s²)", "t_f (s)", "J", "compute (ms)",
           "iterations", "stopped", "1 kHz check"}, {}};
  for (double beta : {0.0, 1.0, 10.0}) SM_RETURN_IF_ERROR(MethodRows(*ex, beta, t, run));
  Emit(t.Markdown() + "\n");
  SM_RETURN_IF_ERROR(MethodsFigure(run));
  SM_RETURN_IF_ERROR(PollardSection(*ex, run));
  // The example scene: the loops at the editor's defaults.
  auto scene = Decoupled(*ex, 1e-8, 1.0, gamma, cps);
  if (!scene.ok()) return scene.status();
  Check(*ex, scene->trajectory, "scene_planar4_loops");
  SM_RETURN_IF_ERROR(WriteScene("planar4_loops", *ex, *scene, 1e-8, 1.0, gamma, cps));
  Render("planar4_loops", 0.45 * scene->metrics.duration);
  return Status::Ok();
}


// The rows of one beta: D at three alphas, C (and its own timing) and ID.
Status Paper::MethodRows(const Example& ex, double beta, Table& table, MethodsRun& run) {

  run.cats.push_back(StrFormat("beta = %g", beta));
  const auto row = [&](const std::string& method, const SolveMetrics& m, double ms_value, int iterations,
                       const std::string& stopped, const Checked& chk) {
    table.rows.push_back({StrFormat("%g", beta), method, Num(m.geometric_mse), Num(m.temporal_mse), Num(m.duration),
                      Num(run.Objective(m, beta)), Num(ms_value), std::to_string(iterations), stopped, CheckCell(chk)});
  };
  std::vector<SolveMetrics> dm;
  for (double alpha : {0.0, 1e-8, 1e-6}) {
    auto r = Decoupled(ex, alpha, beta, run.gamma, run.cps, run.segments);
    if (!r.ok()) return r.status();
    row("D, α = " + Sci(alpha), r->metrics, r->metrics.diagnostics.total_ms,
        r->metrics.diagnostics.geometric_iterations + r->metrics.diagnostics.timing_iterations,
        r->metrics.diagnostics.geometric_status == PathFitStatus::kIterationLimit ? "stage 1 at its iteration limit"
                                                                                  : "converged",
        Check(ex, r->trajectory, StrFormat("fig5_D_a%g_b%g", alpha, beta)));
    dm.push_back(r->metrics);
  }
  // decoupled+ from D at alpha = 1e-8 (its compute time includes D's).
  SolveResult plus;
  {
    auto solver = SketchSolver::Create(ex.model, ex.targets);
    if (!solver.ok()) return solver.status();
    SolveOptions o;
    o.geometric.alpha = 1e-8;
    o.geometric.control_points = run.cps;
    o.timing.beta = beta;
    o.timing.gamma = run.gamma;
    o.timing.segments = run.segments;
    auto r = (*solver)->SolveTimeAware(o);
    if (!r.ok()) return r.status();
    plus = std::move(r).value();
    row("D+, α = 1e-08", plus.metrics, plus.metrics.diagnostics.total_ms, plus.metrics.outer_iterations,
        StrFormat("%d outer steps", plus.metrics.outer_iterations),
        Check(ex, plus.trajectory, StrFormat("fig5_Dplus_b%g", beta)));
  }
  BaselineOptions bo;
  bo.beta = beta;
  bo.gamma = run.gamma;
  bo.control_points = run.cps;
  bo.segments = run.segments;
  bo.max_iterations = 3000;
  bo.max_seconds = a_.budget;
  const auto stopped = [&](const BaselineResult& r) -> std::string {
    if (r.status != NlpStatus::kIterationLimit) return NlpStatusName(r.status);
    return r.compute_ms >= 0.98e3 * a_.budget ? "time budget" : "iteration limit";
  };
  // A baseline that fails (e.g. its budget-limited path admits no feasible timing)
  // gets a "failed" row and NaN metrics, which the ranges below leave out; the page
  // goes on. Only a cancel stops it.
  const auto baseline = [&](const char* method, const Expected<BaselineResult>& r, BaselineResult* out) -> Status {
    if (r.ok()) {
      *out = *r;
      row(method, out->metrics, out->compute_ms, out->iterations, stopped(*out),
          Check(ex, out->trajectory, StrFormat("fig5_%s_b%g", method, beta)));
      return Status::Ok();
    }
    if (r.status().code() == StatusCode::kCancelled) return r.status();
    out->metrics.geometric_mse = out->metrics.temporal_mse = out->metrics.duration = NAN;
    out->compute_ms = NAN;
    table.rows.push_back({StrFormat("%g", beta), method, "", "", "", "", "", "", "failed: " + r.status().message(), ""});
    return Status::Ok();
  };
  BaselineResult rc, ri;
  std::cerr << "coupled, beta " << beta << " ...\n";
  auto rc_or = SolveCoupled(ex.model, ex.targets, bo);
  SM_RETURN_IF_ERROR(baseline("C", rc_or, &rc));
  if (rc_or.ok()) {
    const SolveMetrics& u = rc.uncertified;
    table.rows.push_back({"", "C, own timing (uncertified)", Num(u.geometric_mse), Num(u.temporal_mse),
                      Num(u.duration), Num(run.Objective(u, beta)), "", "", "", StrFormat("limits up to %.3f", u.ratios.Max())});
  }
  std::cerr << "iterative decoupled, beta " << beta << " ...\n";
  SM_RETURN_IF_ERROR(baseline("ID", SolveIterativeDecoupled(ex.model, ex.targets, bo), &ri));
  // Bar values per set: geometric, temporal, duration, compute time.
  const SolveMetrics* of[4] = {&dm[1], &dm[2], &rc.metrics, &ri.metrics};
  const double time_of[4] = {dm[1].diagnostics.total_ms, dm[2].diagnostics.total_ms, rc.compute_ms, ri.compute_ms};
  for (int k = 0; k < 4; ++k) run.bar_values[k].push_back({of[k]->geometric_mse, of[k]->temporal_mse, of[k]->duration, time_of[k]});
  const SolveMetrics& d = dm[1];
  run.ratio_c.push_back(rc.compute_ms / d.diagnostics.total_ms);
  run.ratio_id.push_back(ri.compute_ms / d.diagnostics.total_ms);
  run.mse_ratio.push_back(std::fmin(rc.metrics.geometric_mse, ri.metrics.geometric_mse) / d.geometric_mse);
  run.time_ratio.push_back(std::fmax(rc.metrics.duration, ri.metrics.duration) / d.duration);
  run.plus_vs_c.push_back(run.Objective(plus.metrics, beta) / run.Objective(rc.metrics, beta));
  run.plus_vs_d_ms.push_back(plus.metrics.diagnostics.total_ms / d.diagnostics.total_ms);
  run.notes += StrFormat("- β = %g: C took %.0f× and ID %.0f× the compute time of D (α = 1e-8), D+ %.1f×. J: D %s (α = 1e-8), "
               "%s (α = 1e-6); C %s; ID %s; D+ %s (%.3f× C's).\n",
               beta, run.ratio_c.back(), run.ratio_id.back(), run.plus_vs_d_ms.back(), Num(run.Objective(d, beta)).c_str(),
               Num(run.Objective(dm[2], beta)).c_str(), Num(run.Objective(rc.metrics, beta)).c_str(),
               Num(run.Objective(ri.metrics, beta)).c_str(), Num(run.Objective(plus.metrics, beta)).c_str(),
               run.plus_vs_c.back());
  const double best = std::fmin(run.Objective(rc.metrics, beta), run.Objective(ri.metrics, beta));
  run.baselines_lower = run.baselines_lower && best < run.Objective(d, beta);
  run.recovered.push_back((run.Objective(d, beta) - run.Objective(dm[2], beta)) / (run.Objective(d, beta) - best));
  run.pollard_vs.push_back({StrFormat("%g", beta), d.geometric_mse});
  run.stretch.push_back(d.duration / d.sketch_duration);
  return Status::Ok();
}

Status Paper::MethodsFigure(const MethodsRun& run) {
  // Bars: D at alpha = 1e-8 and 1e-6, C, ID.
  const std::vector<PlotBarSet> sets{{"decoupled, alpha = 1e-8", PlotColor(0), {}},
                                     {"decoupled, alpha = 1e-6", PlotColor(5), {}},
                                     {"coupled", PlotColor(1), {}},
                                     {"iterative decoupled", PlotColor(2), {}}};
  PlotAxes fg, ft, tf, ms;
  PlotAxes* panels[4] = {&fg, &ft, &tf, &ms};
  for (int p = 0; p < 4; ++p) {
    panels[p]->categories = run.cats;
    panels[p]->bars = sets;
    for (int k = 0; k < 4; ++k) {
      for (const auto& v : run.bar_values[k]) panels[p]->bars[k].values.push_back(v[p]);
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
  const std::vector<double> ratio_c = finite(run.ratio_c), ratio_id = finite(run.ratio_id),
                            mse_ratio = finite(run.mse_ratio), time_ratio = finite(run.time_ratio),
                            recovered = finite(run.recovered), plus_vs_c = finite(run.plus_vs_c),
                            plus_ms = finite(run.plus_vs_d_ms);
  
  
  
  
  
  Emit("![Fig. 5 counterpart](results/fig5_methods.png)\n\n" + run.notes +
       StrFormat("\nCompute-time ratio to decoupled (α = 1e-8), measured in this run: coupled %.0f× to %.0f× (median %.0f×), "
           "iterative decoupled %.0f× to %.0f× (median %.0f×).\n\n",
           ratio_c.front(), ratio_c.back(), ratio_c[ratio_c.size() / 2], ratio_id.front(), ratio_id.back(),
           ratio_id[ratio_id.size() / 2]) +
       StrFormat("D+ (the time-aware path stage) reached %.3f× to %.3f× C's J at %.1f× to %.1f× D's compute time "
                 "(target: at most 1.10× and 10×).\n\n",
                 plus_vs_c.front(), plus_vs_c.back(), plus_ms.front(), plus_ms.back()) +
       (!run.baselines_lower ? std::string("**In this run C or ID did not reach a lower J than D at every β** (see the "
                                       "table); the paragraph below describes the usual outcome.\n\n")
                         : std::string()) +
       StrFormat("C and ID reach a lower J than D, and the reason is visible in the table: they take "
           "%.0f×–%.0f× D's geometric MSE to cut the motion to %.0f–%.0f %% of D's t_f. With f_g in m² and "
           "planar4's loops a few metres wide, γ t_f outweighs f_g, and an optimizer that sees both trades shape "
           "for time. D's stage 1 never sees the timing — the decoupling's known risk (paper section V) — and "
           "keeps the shape; a larger α (1e-6 above, smoother and faster paths) closes %.0f–%.0f %% of the gap in J "
           "at D's speed. Runs that stopped at the time budget had not converged, so their compute-time "
           "ratios are lower bounds.\n\n",
           mse_ratio.front(), mse_ratio.back(), 100 * time_ratio.front(), 100 * time_ratio.back(),
           100 * recovered.front(), 100 * recovered.back()));

  return Status::Ok();
}

// Pollard et al. 2002: the sketch's clock, the path gives way.
Status Paper::PollardSection(const Example& ex, const MethodsRun& run) {
  auto rp = SolvePollard(ex.model, ex.targets);
  if (!rp.ok()) return rp.status();
  const Checked pc = Check(ex, rp->trajectory, "pollard");
  Emit("### Pollard et al. (2002)-style baseline\n\n"
       "Tracks the sketch's IK at the sketch's own timing (t_f = T_f, f_t = 0) under the position, velocity, "
       "acceleration and torque limits, giving way on the path where the robot cannot keep up "
       "(`sketchmimic solve --method pollard`).\n\n");
  Table pt{{"method", "geometric MSE (m²)", "t_f (s)", "compute (ms)", "1 kHz check"}, {}};
  pt.rows.push_back({"Pollard-style tracking", Num(rp->metrics.geometric_mse), Num(rp->trajectory.t.back()), Num(rp->metrics.diagnostics.total_ms),
                     CheckCell(pc)});
  const double d_mse = run.pollard_vs.front().second;
  pt.rows.push_back({"decoupled, α = 1e-8 (any β: stage 1 does not see β)", Num(d_mse), "see above", "see above",
                     "see above"});
  Emit(pt.Markdown() +
       StrFormat("\nPaper: Pollard ≈ 0.3, about 10× worse than decoupled. Here Pollard's geometric MSE is %.0f× "
           "decoupled's: this sketch is far faster than planar4 can go (the decoupled trajectories take %.1f–%.1f× "
           "T_f), so keeping the sketch's clock makes the tip cut every loop short, while the decoupled method "
           "keeps the shape and gives up time.\n\n",
           rp->metrics.geometric_mse / d_mse, *std::min_element(run.stretch.begin(), run.stretch.end()),
           *std::max_element(run.stretch.begin(), run.stretch.end())));

  return Status::Ok();
}

}  // namespace sketchmimic::paper
