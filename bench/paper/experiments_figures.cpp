// Fig. 6 (the hammer), Fig. 7 (the G1 golf swing) and the TX90L "hello".
#include <cmath>
#include <optional>

#include "core/text.hpp"
#include "paper/paper.hpp"
#include "solve/profiles.hpp"

namespace sketchmimic::paper {

Status Paper::FigureSix() {
  auto ex = Load("robots/planar4.urdf", {{"tip", "assets/sketches/planar4_hammer.csv"}});
  if (!ex.ok()) return ex.status();
  const double alpha = 1e-7, gamma = 0.01;
  const int cps = 24;
  Emit(StrFormat("## Fig. 6: the hammer, tip speed for several β\n\n"
           "planar4, the hammer stroke (`assets/sketches/planar4_hammer.csv`: three strikes, each a 0.25 s fall "
           "accelerating into the anvil, an instantaneous rebound and a 0.9 s rise; 3.45 s), α = %g, γ = %g, "
           "%d control points. The rebound cannot be followed exactly (the velocity reverses instantly).\n\n",
           alpha, gamma, cps));
  Table t{{"β", "t_f (s)", "f_t: temporal MSE (s²)", "RMS timing error / t_f", "geometric MSE (m²)", "solve (ms)",
           "1 kHz check"}, {}};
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
    const Checked c = Check(*ex, r->trajectory, StrFormat("fig6_b%g", betas[k]));
    const SolveMetrics& m = r->metrics;
    errors.push_back(m.temporal_mse);
    t.rows.push_back({StrFormat("%g", betas[k]), Num(m.duration), Num(m.temporal_mse), StrFormat("%.2f %%", 100 * std::sqrt(m.temporal_mse) / m.duration),
                      Num(m.geometric_mse), Num(m.diagnostics.total_ms), CheckCell(c)});
    auto prof = PointSpeedProfile(*ex->model, *ex->param, 0, ex->targets[0].point, r->trajectory);
    if (!prof.ok()) return prof.status();
    if (k == 0) {
      actual.series.push_back(Line(prof->s, prof->desired, kPlotBlack, "sketch", 2.5));
      tempo.series.push_back(Line(prof->s, prof->desired, kPlotBlack, "sketch", 2.5));
    }
    std::vector<double> scaled = prof->executed;
    for (double& v : scaled) v *= m.duration / m.sketch_duration;
    actual.series.push_back(Line(prof->s, prof->executed, PlotColor(k), StrFormat("beta = %g", betas[k])));
    tempo.series.push_back(Line(prof->s, scaled, PlotColor(k), StrFormat("beta = %g", betas[k])));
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
  Emit(StrFormat("## Fig. 7: golf swing on the Unitree G1\n\n"
           "The CMU swing (`assets/mocap/cmu/64_08.bvh` from frame 1, frame 0 being a T-pose: %zu frames, %.2f s) on "
           "the 29-DOF Unitree G1 with a fixed "
           "pelvis: the left hand, right hand and head are mimicked, their BVH positions taken relative to the "
           "Hips joint so the pelvis' own translation is removed (see [mocap.md](mocap.md) for the transform). α = %g, "
           "γ = %g, %d control points.\n\n",
           ex->targets[0].stroke.t.size(), ex->targets[0].stroke.t.back() - ex->targets[0].stroke.t.front(), alpha,
           gamma, cps));
  Table t{{"β", "paper: t_f (s)", "t_f (s)", "f_t: temporal MSE (s²)", "RMS timing error / t_f", "geometric MSE (m²)",
           "solve (ms)", "1 kHz check"}, {}};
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
    const Checked c = Check(*ex, r->trajectory, StrFormat("fig7_b%g", beta));
    const SolveMetrics& m = r->metrics;
    t.rows.push_back({StrFormat("%g", beta), betas[k].second, Num(m.duration), Num(m.temporal_mse),
                      StrFormat("%.2f %%", 100 * std::sqrt(m.temporal_mse) / m.duration), Num(m.geometric_mse),
                      Num(m.diagnostics.total_ms), CheckCell(c)});
    auto prof = PointSpeedProfile(*ex->model, *ex->param, 0, ex->targets[0].point, r->trajectory);
    if (!prof.ok()) return prof.status();
    if (k == 0) {
      actual.series.push_back(Line(prof->s, prof->desired, kPlotBlack, "mocap", 2.5));
      tempo.series.push_back(Line(prof->s, prof->desired, kPlotBlack, "mocap", 2.5));
    }
    std::vector<double> scaled = prof->executed;
    for (double& v : scaled) v *= m.duration / m.sketch_duration;
    actual.series.push_back(Line(prof->s, prof->executed, PlotColor(k), StrFormat("beta = %g", beta)));
    tempo.series.push_back(Line(prof->s, scaled, PlotColor(k), StrFormat("beta = %g", beta)));
    if (beta == 800.0) for_scene = *r;
    if (k == 0) first_duration = m.duration;
    last_duration = m.duration;
  }
  Emit(t.Markdown() + "\n");
  SM_RETURN_IF_ERROR(Figure("fig7_golf", {actual, tempo}, 2));
  Emit(StrFormat("![Fig. 7 counterpart: left-hand speed for β = 0 and large β](results/fig7_golf.png)\n\n"
           "As in the paper, β = 0 runs the whole swing at the robot's best speed, backswing included, and a large β "
           "slows it so that the slow backswing and the fast downswing keep their proportions (right plot: at the "
           "sketch's tempo the β = 800 profile lies on the mocap's). β = 800 takes %.2f× as long as β = 0 (paper: "
           "7.8 / 4.5 = 1.73×). Our durations are shorter than the paper's because the G1's limits (its URDF's "
           "speeds and efforts, and the accelerations in `robots/unitree_g1_29dof.limits.json`) are not those of "
           "the paper's human-like humanoid, and our swing is the %.2f s of this CMU take; the paper does not say "
           "how long its excerpt was. The pelvis, fixed on our G1, is not mimicked (the paper's fourth point).\n\n",
           last_duration / first_duration, ex->targets[0].stroke.t.back() - ex->targets[0].stroke.t.front()));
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
  const Sketch& sk = ex->targets[0].stroke;
  double length = 0;
  for (size_t i = 1; i < sk.x.size(); ++i) length += (sk.x[i] - sk.x[i - 1]).norm();
  Emit(StrFormat("## Hello on the Staubli TX90L\n\n"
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
    const Checked c = Check(*ex, r->trajectory, StrFormat("hello_b%g", beta));
    const SolveMetrics& m = r->metrics;
    t.rows.push_back({StrFormat("β = %g", beta), Num(length), Num(m.sketch_duration), Num(m.geometric_mse),
                      Num(m.temporal_mse), Num(m.duration), Num(m.diagnostics.total_ms), CheckCell(c)});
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
  auto prof = PointSpeedProfile(*ex->model, *ex->param, 0, ex->targets[0].point, shown->trajectory, 400);
  if (!prof.ok()) return prof.status();
  std::vector<double> scaled = prof->executed;
  for (double& v : scaled) v *= shown->metrics.duration / shown->metrics.sketch_duration;
  speed.title = "tool speed at the sketch's tempo";
  speed.x_label = "path parameter s";
  speed.y_label = "speed (m/s)";
  speed.series.push_back(Line(prof->s, prof->desired, kPlotBlack, "sketch", 2.0));
  speed.series.push_back(Line(prof->s, scaled, PlotColor(1), "robot x t_f / T_f", 1.5));
  SM_RETURN_IF_ERROR(Figure("hello_tx90l", {path, speed}, 2, 700, 420));
  Emit(StrFormat("![Hello: path and speed](results/hello_tx90l.png)\n\n"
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

}  // namespace sketchmimic::paper
