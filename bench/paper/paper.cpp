#include "paper/paper.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>

#include "core/file_util.hpp"
#include "core/text.hpp"
#include "io/collision_io.hpp"
#include "io/robot_loader.hpp"
#include "io/scene_io.hpp"
#include "io/sketch_io.hpp"
#include "io/trajectory_io.hpp"

extern char** environ;

namespace sketchmimic::paper {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

// Runs a program with its own argument vector, output discarded; its exit code (-1 if it could not run).
int RunQuietly(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) return -1;
  int status = 0;
  if (waitpid(pid, &status, 0) < 0) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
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
  return StrFormat("%s, %ld cores", model.c_str(), ::sysconf(_SC_NPROCESSORS_ONLN));
}

}  // namespace

int ReportError(const Status& status) {
  std::cerr << "sketchmimic-paper: " << status.message() << "\n";
  switch (status.code()) {
    case StatusCode::kInvalidInput:
    case StatusCode::kNotFound:
    case StatusCode::kIoError:
    case StatusCode::kUnsupported: return kExitBadInput;
    default: return kExitFailure;
  }
}

std::string Num(double v) {
  if (!std::isfinite(v)) return "n/a";
  if (v == 0.0) return "0";
  const double a = std::abs(v);
  if (a < 1e-3 || a >= 1e5) return StrFormat("%.3e", v);
  if (a < 1) return StrFormat("%.4f", v);
  if (a < 100) return StrFormat("%.3f", v);
  return StrFormat("%.1f", v);
}
std::string Sci(double v) { return v == 0.0 ? "0" : StrFormat("%.0e", v); }


std::string Table::Markdown() const {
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

PlotSeries Line(std::vector<double> x, std::vector<double> y, Rgb color, std::string label, double width) {
  PlotSeries s;
  s.x = std::move(x);
  s.y = std::move(y);
  s.color = color;
  s.label = std::move(label);
  s.width = width;
  return s;
}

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

std::string Paper::Root(const std::string& rel) const { return (fs::path(a_.root) / rel).string(); }

void Paper::Emit(const std::string& text) {
  md_ << text;
  std::cout << text << std::flush;
}

std::string Paper::CheckCell(const Checked& c) const {
  return c.pass ? StrFormat("pass (%.3f)", c.ratios.Max()) : StrFormat("**FAIL** (%.3f)", c.ratios.Max());
}

Expected<Paper::Example> Paper::Load(const std::string& robot,
                                     const std::vector<std::pair<std::string, std::string>>& points) {
  Example ex;
  ex.robot_rel = robot;
  auto model = LoadRobot(Root(robot));
  if (!model.ok()) return model.status();
  ex.robot_model = *model;
  ex.model = (*model)->has_jerk_limits() ? std::make_shared<const RobotModel>(WithoutJerkLimits(**model)) : *model;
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
    ex.targets.push_back(MimicTarget{rp, std::move(sketch).value(), 1.0});
  }
  auto param = ParameterizeTargets(ex.targets);
  if (!param.ok()) return param.status();
  ex.param = std::make_shared<const SketchParameterization>(std::move(param).value());
  return ex;
}

Expected<SolveResult> Paper::DecoupledOn(std::shared_ptr<const RobotModel> model, const Example& ex, double alpha,
                                         double beta, double gamma, int cps,
                                         std::shared_ptr<const CollisionWorld> collision) {
  auto solver = SketchSolver::Create(std::move(model), ex.targets);
  if (!solver.ok()) return solver.status();
  SolveOptions o = ApplySettings(SolveSettings{alpha, beta, gamma, cps});
  o.geometric.collision = std::move(collision);
  return (*solver)->Solve(o);
}

Expected<SolveResult> Paper::Decoupled(const Example& ex, double alpha, double beta, double gamma, int cps,
                                       int segments) {
  auto solver = SketchSolver::Create(ex.model, ex.targets);
  if (!solver.ok()) return solver.status();
  SolveOptions o = ApplySettings(SolveSettings{alpha, beta, gamma, cps});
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
  const SampleCheck checked = CheckSamples(*ex.model, *back, true);
  c.ratios = checked.ratios;
  c.pass = checked.Feasible(1e-3);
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

namespace {

Obstacle BoxObstacle(const std::string& name, const Eigen::Vector3d& size, const Eigen::Vector3d& centre) {
  Obstacle box;
  box.name = name;
  box.shape.kind = CollisionShape::Kind::kBox;
  box.shape.box_size = size;
  box.shape.frame_from_shape.translation = centre;
  return box;
}

// What each example scene keeps clear of (issue 12), and how it reads in the table.
std::pair<CollisionSettings, std::string> ExampleCollision(const std::string& name) {
  CollisionSettings c;  // self-collision, the floor, 10 mm
  std::string setup = "self, floor";
  if (name == "planar4_hammer") {
    // The hammer strikes below the arm's base (the tip at z = -0.35 m in the
    // collision-blind result): the arm stands on a pedestal over the ground,
    // and the anvil stands on the ground with its face 15 mm under the tip
    // sphere (radius 0.07 m) at the strike.
    c.floor = false;
    Obstacle ground;
    ground.name = "ground";
    ground.shape.kind = CollisionShape::Kind::kPlane;
    ground.shape.normal = Eigen::Vector3d::UnitZ();
    ground.shape.offset = -0.935;
    c.obstacles.push_back(ground);
    c.obstacles.push_back(BoxObstacle("anvil", {0.5, 0.5, 0.5}, {4.28, 0.0, -0.685}));
    setup = "self, ground at z = -0.94 m, anvil box (face 15 mm under the strike)";
  } else if (name == "tx90l_hello") {
    // A 2 cm board whose face is the writing plane x = 0.60 m: the flange
    // (link_6, which carries tool0) writes on it; every other link keeps clear.
    c.obstacles.push_back(BoxObstacle("board", {0.02, 1.2, 0.6}, {0.61, 0.0, 0.9}));
    c.allowed.push_back({"link_6", "board", "scene"});
    setup = "self, floor, board (face at x = 0.60 m; link_6 may touch it)";
  } else if (name == "g1_golf") {
    // Both hands hold one club: the hands and wrists touch each other.
    for (const auto& [a, b] : std::vector<std::pair<const char*, const char*>>{
             {"left_rubber_hand", "right_rubber_hand"},
             {"left_rubber_hand", "right_wrist_yaw_link"},
             {"left_rubber_hand", "right_wrist_pitch_link"},
             {"left_wrist_yaw_link", "right_rubber_hand"},
             {"left_wrist_pitch_link", "right_rubber_hand"}}) {
      c.allowed.push_back({a, b, "scene"});
    }
    setup = "self (hands on the club may touch), floor under the feet";
  }
  return {c, setup};
}

}  // namespace

Status Paper::WriteScene(const std::string& name, const Example& ex, const SolveResult& r, double alpha, double beta,
                         double gamma, int cps) {
  // The scene holds what the editor computes for it: the robot as shipped,
  // with its jerk limits. Its figures go to the jerk-limited section.
  auto jerk = DecoupledOn(ex.robot_model, ex, alpha, beta, gamma, cps);
  if (!jerk.ok()) return jerk.status();
  JerkRow row;
  row.name = name;
  row.beta = beta;
  row.duration = r.metrics.duration;
  row.ms = r.metrics.diagnostics.total_ms;
  row.jerk_duration = jerk->metrics.duration;
  row.jerk_free_optimum = jerk->metrics.jerk_free_duration;
  row.jerk_ratio = jerk->metrics.ratios[LimitKind::kJerk].ratio;
  row.jerk_ms = jerk->metrics.diagnostics.total_ms;
  Example shipped = ex;
  shipped.model = ex.robot_model;
  row.check = CheckCell(Check(shipped, jerk->trajectory, name + "_jerk"));
  // T_jerk / T*: the jerk-limited time-optimal motion (beta = 0) on the same kind of path.
  auto fastest = DecoupledOn(ex.robot_model, ex, alpha, 0.0, gamma, cps);
  if (!fastest.ok()) return fastest.status();
  row.jerk_optimum = fastest->metrics.duration;
  row.check += " / " + CheckCell(Check(shipped, fastest->trajectory, name + "_jerk_fastest"));
  jerk_rows_.push_back(row);
  // The scene keeps what its collision setup asks for: the result below
  // stays clear of the floor, its obstacles and itself.
  const auto [setup, setup_text] = ExampleCollision(name);
  std::vector<std::string> warnings;
  auto shapes = LoadRobotCollisionShapes(*ex.robot_model, &warnings);
  if (!shapes.ok()) return shapes.status();
  auto pairs = LoadCollisionPairsFor(*ex.robot_model, *shapes, &warnings);
  if (!pairs.ok()) return pairs.status();
  auto world = SceneCollisionWorld(*ex.robot_model, *shapes, *pairs, setup);
  if (!world.ok()) return world.status();
  auto clear = DecoupledOn(ex.robot_model, ex, alpha, beta, gamma, cps, *world);
  if (!clear.ok()) return clear.status();
  CollisionRow crow;
  crow.name = name;
  crow.setup = setup_text;
  crow.pairs = static_cast<int>((*world)->pairs().size());
  crow.mse = jerk->metrics.geometric_mse;
  crow.duration = jerk->metrics.duration;
  crow.ms = jerk->metrics.diagnostics.total_ms;
  {
    auto sampled = SampleTrajectory(*ex.robot_model, jerk->trajectory, 1000.0);
    if (!sampled.ok()) return sampled.status();
    std::vector<Eigen::VectorXd> q;
    for (int k = 0; k < sampled->samples(); ++k) q.push_back(sampled->q.row(k).transpose());
    const ClearanceReport before = CheckClearance(*ex.robot_model, **world, q, sampled->t);
    crow.before_free = before.clear();
    crow.before_min = before.min_distance;
  }
  crow.clear_mse = clear->metrics.geometric_mse;
  crow.clear_duration = clear->metrics.duration;
  crow.clear_ms = clear->metrics.diagnostics.total_ms;
  crow.min_distance = clear->metrics.clearance.min_distance;
  crow.min_pair = clear->metrics.clearance.min_pair;
  crow.refinements = clear->metrics.diagnostics.collision_refinements;
  crow.collision_free = clear->metrics.collision_free();
  crow.check = CheckCell(Check(shipped, clear->trajectory, name + "_clear"));
  collision_rows_.push_back(crow);
  if (a_.scenes_dir.empty()) return Status::Ok();
  const fs::path path = fs::path(a_.scenes_dir) / (name + ".scene.json");
  SceneFile scene;
  scene.model = ex.model;
  // Keep a camera someone chose in the editor.
  if (fs::exists(path)) {
    auto old = ReadSceneFile(path.string());
    if (old.ok()) scene.camera = old->camera;
  }
  std::error_code ec;
  const fs::path base = fs::absolute(path.parent_path(), ec);
  scene.robot = fs::relative(fs::absolute(Root(ex.robot_rel), ec), base, ec).string();
  scene.points = ex.targets;
  scene.settings = SolveSettings{alpha, beta, gamma, cps};
  scene.joints.assign(ex.model->nq(), 0.0);
  scene.collision = setup;
  scene.result = MakeSceneResult(ex.model->DofNames(), clear->trajectory);
  SM_RETURN_IF_ERROR(WriteSceneFile(path.string(), scene));
  return Status::Ok();
}

void Paper::Render(const std::string& scene_name, double time) {
  if (a_.no_render || a_.scenes_dir.empty() || a_.editor.empty() || !fs::exists(a_.editor)) return;
  const std::string scene = (fs::path(a_.scenes_dir) / (scene_name + ".scene.json")).string();
  const std::string png = (fs::path(fig_dir_) / ("scene_" + scene_name + ".png")).string();
  // The editor is run directly (no shell, no quoting): its own argument vector.
  const std::vector<std::string> args = {a_.editor, "--headless", "--scene", scene, "--time", StrFormat("%.3f", time),
                                         "--size", "1280x800", "--screenshot", png};
  if (RunQuietly(args) == 0) {
    rendered_.push_back(scene_name);
  } else {
    std::cerr << "sketchmimic-paper: rendering " << scene << " with the editor failed (skipped)\n";
  }
}

Status Paper::JerkSection() {
  if (jerk_rows_.empty()) return Status::Ok();
  Emit("## Jerk-limited timing (this tool's default)\n\n"
       "The paper's scaling has constant acceleration per segment: its acceleration jumps, so its jerk is unbounded "
       "(every result above is checked without jerk limits, as in the paper). With the shipped robots' jerk limits "
       "(robots/README.md: each joint ramps to its acceleration limit in 0.1 s) stage 2 makes the acceleration "
       "continuous and zero at both ends (docs/optimizer.md). Each example scene, same weights, both ways. T* is the "
       "jerk-free time-optimal duration on the jerk-limited result's path (a lower bound), T_jerk the jerk-limited "
       "time-optimal one (β = 0, same α, γ and control points); their ratio is what the jerk limits cost at full "
       "speed. The checks (of the example's β, then of β = 0) include jerk.\n\n");
  Table t{{"example", "β", "t_f without jerk limits (s)", "t_f jerk-limited (s)", "worst jerk ratio", "T* (s)",
           "T_jerk (s)", "T_jerk / T*", "solve without / with jerk (ms)", "1 kHz check (jerk-limited)"}, {}};
  for (const JerkRow& r : jerk_rows_) {
    t.rows.push_back({r.name, Num(r.beta), Num(r.duration), Num(r.jerk_duration), StrFormat("%.4f", r.jerk_ratio),
                      Num(r.jerk_free_optimum), Num(r.jerk_optimum),
                      StrFormat("%.3f", r.jerk_free_optimum > 0.0 ? r.jerk_optimum / r.jerk_free_optimum : 0.0),
                      StrFormat("%.1f / %.1f", r.ms, r.jerk_ms), r.check});
  }
  Emit(t.Markdown() + "\n");
  return Status::Ok();
}

Status Paper::CollisionSection() {
  if (collision_rows_.empty()) return Status::Ok();
  Emit("## Collision-free examples (self-collision, floor, obstacles)\n\n"
       "Each example scene as shipped in `assets/scenes/` keeps every checked pair of links, and every link and "
       "obstacle, at least 10 mm apart (docs/optimizer.md, \"Stage 1 with collisions\"), checked at every "
       "millisecond of the result. The scene's collision setup is stored in it and the editor's Collisions panel "
       "shows it. Same weights and jerk limits as the section above, without and with the collision checks. "
       "\"Before\" is the collision-blind result checked against the same world.\n\n");
  Table t{{"example", "checked", "before: closest (mm)", "geometric MSE without / with (m²)", "t_f without / with (s)",
           "solve without / with (ms)", "closest pair (mm)", "collision refinements", "1 kHz check (limits, collisions)"},
          {}};
  for (const CollisionRow& r : collision_rows_) {
    t.rows.push_back({r.name, StrFormat("%s; %d pairs", r.setup.c_str(), r.pairs),
                      StrFormat("%.1f%s", 1e3 * r.before_min, r.before_free ? "" : " (collides)"),
                      Num(r.mse) + " / " + Num(r.clear_mse), Num(r.duration) + " / " + Num(r.clear_duration),
                      StrFormat("%.1f / %.1f", r.ms, r.clear_ms),
                      StrFormat("%.1f (%s)", 1e3 * r.min_distance, r.min_pair.c_str()), StrFormat("%d", r.refinements),
                      r.check + (r.collision_free ? ", collision-free" : ", COLLIDES")});
  }
  Emit(t.Markdown() + "\n");
  return Status::Ok();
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
       "Generated by `sketchmimic-paper` (via `scripts/paper-results`) on " + date + ", on " +
       MachineDescription() + (a_.quick ? ", **quick mode (short baseline budgets; not the published figures)**" : "") +
       ". Every number on this page is printed by that command as it runs; rerun it to reproduce them. "
       "Compute times are single runs on a shared, noisy machine: compare them as ratios within one run. "
       "Every trajectory was written at 1 kHz, read back, and checked like `sketchmimic check` does "
       "(\"1 kHz check\": pass, with the worst ratio of velocity, acceleration or torque to its limit).\n\n");
  Emit("Paper figures refer to `../shared/paper.md` (Interactive Generation of Dynamically Feasible Robot "
       "Trajectories from Sketches Using Temporal Mimicking).\n\n");
  for (const auto& step : std::vector<std::function<Status()>>{[this] { return TableOne(); }, [this] { return FigureFive(); },
                                                               [this] { return FigureSix(); },
                                                               [this] { return FigureSeven(); }, [this] { return Hello(); },
                                                               [this] { return JerkSection(); },
                                                               [this] { return CollisionSection(); },
                                                               [this] { return TrackingSection(); },
                                                               [this] { return WriteStandingPage(a_.root, a_.out_dir); }}) {
    const Status s = step();
    if (!s.ok()) return ReportError(s);
  }
  if (!rendered_.empty()) {
    Emit("## The examples in the editor\n\nEach example above is saved as a scene in `assets/scenes/` (the editor's "
         "*Examples* menu opens them, result included). Rendered by `sketchmimic-editor --headless`:\n\n");
    for (const auto& name : rendered_) Emit("![" + name + "](results/scene_" + name + ".png)\n\n");
  }
  const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  Emit(StrFormat("---\n%d trajectories checked at 1 kHz, %d passed. The whole page took %.0f s to regenerate.\n", checked_,
           passed_, seconds));
  const Status s = WriteFileAtomic((fs::path(a_.out_dir) / "results.md").string(), md_.str());
  if (a_.keep_trajectories.empty()) fs::remove_all(traj_dir_, ec);
  if (!s.ok()) return ReportError(s);
  std::cerr << "wrote " << (fs::path(a_.out_dir) / "results.md").string() << "\n";
  return passed_ == checked_ ? kExitOk : kExitFailure;
}

}  // namespace sketchmimic::paper
