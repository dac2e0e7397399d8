// docs/standing.md and docs/results/standing.png (issue 29): the golf swing
// on the free-standing G1 (assets/scenes/g1_golf_standing.scene.json),
// solved with its balance rows and without (--no-balance); each certified,
// its planned ZMP drawn in the support polygon, and replayed in MuJoCo on a
// free base with its soles on the floor.
#include <Eigen/Geometry>
#include <chrono>
#include <cmath>
#include <filesystem>

#include "core/file_util.hpp"
#include "core/text.hpp"
#include "io/collision_io.hpp"
#include "io/scene_io.hpp"
#include "paper/paper.hpp"
#include "robot/stance.hpp"
#include "sim/simulate.hpp"

namespace sketchmimic::paper {

namespace fs = std::filesystem;

namespace {

struct StandingRun {
  std::string name;
  SolveResult result;
  double solve_ms = 0.0;
  std::vector<double> t, zmp_x, zmp_y, margin_mm;  // planned, at 100 Hz
  SimulateReport sim;
  std::vector<double> sim_t, tilt_deg;             // MuJoCo's base, at 100 Hz
};

Status Run(const SceneFile& scene, std::shared_ptr<const RobotModel> model,
           std::shared_ptr<const CollisionWorld> world, StandingRun& run) {
  SolveOptions o = ApplySettings(scene.settings);
  o.geometric.collision = world;
  const auto t0 = std::chrono::steady_clock::now();
  auto solver = SketchSolver::Create(model, scene.points);
  if (!solver.ok()) return solver.status();
  auto solved = (*solver)->Solve(o);
  if (!solved.ok()) return solved.status();
  run.solve_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  run.result = std::move(*solved);
  auto samples = SampleTrajectory(*model, run.result.trajectory, 1000.0);
  if (!samples.ok()) return samples.status();
  // The ZMP the plan needs (root held), judged on the standing model even when the rows were off.
  const Stance& st = *model->stance();
  RobotData data(*model);
  for (int k = 0; k < samples->samples(); k += 10) {
    ContactWrench w;
    SM_RETURN_IF_ERROR(StanceWrench(*model, data, samples->q.row(k).transpose(), samples->qd.row(k).transpose(),
                                    samples->qdd.row(k).transpose(), w));
    const Eigen::Vector2d p = Zmp(st, w);
    const Eigen::Vector3d world_p = FloorPoint(st, p);
    run.t.push_back(samples->t[k]);
    run.zmp_x.push_back(world_p.x());
    run.zmp_y.push_back(world_p.y());
    run.margin_mm.push_back(1000.0 * ShrunkMargin(st, p));
  }
  std::vector<SimulatedPoint> points;
  for (const MimicTarget& t : scene.points) points.push_back({model->links()[t.point.link].name, t.point, &t.stroke});
  SimulateOptions so;
  so.keep_samples = true;
  auto sim = SimulateTrajectory(*model, *world, *samples, points, so);
  if (!sim.ok()) return sim.status();
  run.sim = std::move(*sim);
  const int every = std::max(1, static_cast<int>(std::lround(0.01 / run.sim.timestep)));
  for (int k = 0; k < run.sim.base.rows(); k += every) {
    const Eigen::Quaterniond q(run.sim.base(k, 3), run.sim.base(k, 4), run.sim.base(k, 5), run.sim.base(k, 6));
    run.sim_t.push_back(run.sim.simulated.t[k]);
    run.tilt_deg.push_back(Eigen::AngleAxisd(q.normalized()).angle() * 180.0 / M_PI);
  }
  return Status::Ok();
}

std::string Verdict(const StandingRun& r) {
  if (r.sim.tracked) return "tracked, upright";
  return std::string(r.sim.stance.upright ? "upright, " : "**fell**, ") + "NOT tracked: " + r.sim.first_failure;
}

}  // namespace

Status WriteStandingPage(const std::string& root, const std::string& out_dir) {
  const std::string scene_path = (fs::path(root) / "assets/scenes/g1_golf_standing.scene.json").string();
  auto scene = ReadSceneFile(scene_path);
  if (!scene.ok()) return scene.status();
  if (!scene->collision || !scene->collision->stance.enabled()) return InvalidInput(scene_path + ": no stance");
  std::vector<StandingRun> runs(2);
  for (int balance = 1; balance >= 0; --balance) {
    CollisionSettings c = *scene->collision;
    c.stance.balance = balance == 1;
    auto world = LoadCollisionWorld(*scene->model, c, nullptr, scene_path);
    if (!world.ok()) return world.status();
    auto model = std::make_shared<const RobotModel>(WithStance(*scene->model, (*world)->stance()));
    StandingRun& run = runs[1 - balance];
    run.name = balance ? "balance rows on (the default)" : "`--no-balance`";
    SM_RETURN_IF_ERROR(Run(*scene, model, *world, run));
  }
  const Stance& st = *(*LoadCollisionWorld(*scene->model, *scene->collision, nullptr, scene_path))->stance();

  // The figure: the ZMP on the floor, its margin over time, MuJoCo's base tilt.
  std::vector<PlotAxes> panels(3);
  const auto outline = [&](const std::vector<Eigen::Vector2d>& poly, Rgb color, const std::string& label) {
    std::vector<double> x, y;
    for (size_t i = 0; i <= poly.size(); ++i) {
      const Eigen::Vector3d p = FloorPoint(st, poly[i % poly.size()]);
      x.push_back(p.x());
      y.push_back(p.y());
    }
    return Line(x, y, color, label, 1.5);
  };
  panels[0].title = "ZMP on the floor (planned)";
  panels[0].x_label = "x (m)";
  panels[0].y_label = "y (m)";
  panels[0].equal_aspect = true;
  panels[0].series.push_back(outline(st.polygon, Rgb{128, 128, 128}, "support polygon"));
  panels[0].series.push_back(outline(st.shrunk, Rgb{40, 40, 40}, "shrunk by 2 cm"));
  panels[1].title = "ZMP margin inside the shrunk polygon";
  panels[1].x_label = "t (s)";
  panels[1].y_label = "mm (< 0: outside)";
  panels[2].title = "MuJoCo replay: base tilt";
  panels[2].x_label = "t (s)";
  panels[2].y_label = "deg";
  for (size_t i = 0; i < runs.size(); ++i) {
    const Rgb color = PlotColor(static_cast<int>(i));
    const std::string label = i == 0 ? "balance" : "--no-balance";
    panels[0].series.push_back(Line(runs[i].zmp_x, runs[i].zmp_y, color, label));
    panels[1].series.push_back(Line(runs[i].t, runs[i].margin_mm, color, label));
    panels[2].series.push_back(Line(runs[i].sim_t, runs[i].tilt_deg, color, label));
  }
  panels[1].y_range = std::make_pair(-150.0, 100.0);
  const std::string figure = (fs::path(out_dir) / "results" / "standing.png").string();
  SM_RETURN_IF_ERROR(WritePlotPng(figure, RenderPlotGrid(panels, 3, 520, 420)));

  Table t;
  t.header = {"stage 2", "t_f (s)", "solve (ms)", "balance ratio", "torque ratio", "certificate",
              "MuJoCo: base drift (mm)", "max slip (mm)", "max lift (mm)", "verdict"};
  for (const StandingRun& r : runs) {
    const SolveMetrics& m = r.result.metrics;
    double slip = 0.0, lift = 0.0;
    for (const FootTracking& f : r.sim.stance.feet) {
      slip = std::max(slip, f.max_slip);
      lift = std::max(lift, f.max_lift);
    }
    t.rows.push_back({r.name, StrFormat("%.3f", r.result.trajectory.duration()), StrFormat("%.0f", r.solve_ms),
                      StrFormat("%.4f", m.ratios[LimitKind::kBalance].ratio),
                      StrFormat("%.4f", m.ratios[LimitKind::kTorque].ratio),
                      m.feasible && m.collision_free() ? "feasible, collision-free" : "**NOT feasible**",
                      StrFormat("%.1f", 1000.0 * r.sim.stance.max_base_drift), StrFormat("%.2f", 1000.0 * slip),
                      StrFormat("%.2f", 1000.0 * lift), Verdict(r)});
  }
  const std::string page =
      "# A free-standing G1: the golf swing on its feet\n\n"
      "*Written by `sketchmimic-paper --only-standing` (also part of `scripts/paper-results`).*\n\n"
      "The CMU golf swing's hands and head (the `g1_golf` scene's strokes and weights) on the Unitree G1 standing "
      "on its two feet (`assets/scenes/g1_golf_standing.scene.json`: `collision.stance` names "
      "`left_ankle_roll_link` and `right_ankle_roll_link`, friction 0.7, ZMP margin 2 cm). Stage 1 holds the "
      "legs, so the feet keep their poses; stage 2 holds the ZMP inside the support polygon shrunk by the margin "
      "and the contact force inside its friction cone (docs/optimizer.md, *Standing: balance*). The second row "
      "solves the same scene with those rows off (`solve --stance ... --no-balance`): stage 2 then times the "
      "swing as for the bolted pelvis, and the certificate, which checks balance either way, says it does not "
      "balance. Both are replayed by `sketchmimic simulate` on a free base with the soles on the floor "
      "(docs/cli.md, *Standing*): 0.5 ms steps, the actuators' own PD, a 1 s hold. The certificate's balance "
      "ratio and torque ratio come from the contact wrench split over the sole points (docs/optimizer.md, *The "
      "soles' forces*): the ratio is the largest use of a loaded point's friction cone (or the ZMP's gauge), the feet's yaw moment "
      "included, and the torques are the legs' carrying the body, not the root-held ones.\n\n" +
      t.Markdown() +
      "\n![The planned ZMP in the support polygon, its margin over time, and the base's tilt in MuJoCo, with "
      "and without the balance rows](results/standing.png)\n\n"
      "With the rows the swing takes longer (the ZMP binds the margin at the downswing and the follow-through: "
      "balance is the binding kind " +
      StrFormat("%.0f", 100.0 * runs[0].result.metrics.binding.share[static_cast<int>(LimitKind::kBalance)]) +
      " % of the time) and stands; without them the ZMP leaves the polygon (down to " +
      StrFormat("%.0f", *std::min_element(runs[1].margin_mm.begin(), runs[1].margin_mm.end())) +
      " mm outside), a foot lifts and the robot falls. Solve times are cold, single runs on this machine.\n";
  return WriteFileAtomic((fs::path(out_dir) / "standing.md").string(), page);
}

}  // namespace sketchmimic::paper
