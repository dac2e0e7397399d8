// `sketchmimic simulate`: a trajectory file replayed in MuJoCo with a tracking
// controller at 1 kHz (sim/simulate.hpp). Exit 0 when it is tracked within
// the thresholds, 1 when not (saying what failed first), 2 for bad input.
#include <cmath>
#include <cstdio>

#include "cli/cli_util.hpp"
#include "cli/commands.hpp"
#include "core/text.hpp"
#include "io/scene_replay.hpp"
#include "io/sim_report_io.hpp"
#include "io/sketch_io.hpp"
#include "io/trajectory_io.hpp"
#include "sim/simulate.hpp"

namespace sketchmimic::cli {

namespace {

struct SimulateArgs {
  std::string robot, limits, traj, scene, hold, out, report, controller = "pd";
  std::vector<std::string> points, sketches;
  SimulateOptions options;
  CollisionArgs collision;
  StanceArgs stance;
};

// What is replayed: from --robot and --traj (this), or a scene's stored result
// (io/scene_replay's LoadSceneReplay).
Status LoadFiles(const SimulateArgs& a, SceneReplay& r) {
  if (a.robot.empty() || a.traj.empty()) return InvalidInput("give --robot and --traj, or --scene");
  auto loaded = LoadRobotFor(a.robot, a.limits);
  if (!loaded.ok()) return loaded.status();
  r.model = *loaded;
  auto hold = ParseHold(*r.model, a.hold);
  if (!hold.ok()) return hold.status();
  auto world = CollisionWorldFor(*r.model, a.collision, &r.warnings);
  if (!world.ok()) return world.status();
  r.world = *world;
  auto planned = ReadTrajectoryFile(a.traj, *r.model, *hold);
  if (!planned.ok()) return planned.status();
  r.planned = std::move(planned).value();
  for (const std::string& s : a.sketches) {
    auto stroke = ReadSketchCsv(s);
    if (!stroke.ok()) return stroke.status();
    r.strokes.push_back(std::move(stroke).value());
  }
  for (const std::string& p : a.points) {
    auto point = ParsePoint(*r.model, p);
    if (!point.ok()) return point.status();
    r.point_names.push_back(p);
    r.points.push_back(*point);
  }
  return Status::Ok();
}

// A scene's result, sampled at 1 kHz, with its points, strokes and collision setup.
Status LoadScene(const SimulateArgs& a, SceneReplay& r) {
  if (!a.robot.empty() || !a.traj.empty() || !a.points.empty() || !a.sketches.empty() || !a.hold.empty() ||
      !a.collision.obstacles.empty()) {
    return InvalidInput("--scene brings its robot, trajectory, points and collision setup: give it without --robot, "
                        "--traj, --hold, --point, --sketch or --obstacles");
  }
  auto scene = LoadSceneReplay(a.scene, !a.collision.no_collision);
  if (!scene.ok()) return scene.status();
  r = std::move(scene).value();
  return Status::Ok();
}

void PrintReport(const SimulateReport& r) {
  std::printf("MuJoCo 2.2.2, %s controller (kp %s /s^2, kd %s /s, times the joints' inertia), %g kHz: %.4f s and a "
              "%.2f s hold\n",
              r.controller.c_str(), FormatNumber(r.kp).c_str(), FormatNumber(r.kd).c_str(), 0.001 / r.timestep,
              r.duration, r.hold);
  std::printf("%-28s %12s %12s %10s %11s %12s\n", "joint", "max error", "rms error", "saturated", "speed/limit",
              "after hold");
  for (const JointTracking& j : r.joints) {
    std::printf("%-28s %12.3g %12.3g %9.1f%% %11.3f %12.3g\n", j.joint.c_str(), j.max_error, j.rms_error,
                100.0 * j.saturated_share, j.max_speed_ratio, j.settle_error);
  }
  for (const PointDrift& p : r.points) {
    std::printf("point %s: drifted up to %.3g mm from its planned path (at %.3f s), rms %.3g mm", p.name.c_str(),
                1000.0 * p.max_drift, p.max_drift_time, 1000.0 * p.rms_drift);
    if (p.has_stroke) {
      std::printf("; farthest from its stroke %.3g mm planned, %.3g mm simulated", 1000.0 * p.stroke_planned,
                  1000.0 * p.stroke_simulated);
    }
    std::printf("\n");
  }
  if (r.contacts.empty()) {
    std::printf("no contact among the %d checked pairs\n", r.checked_pairs);
  } else {
    for (const SimContact& c : r.contacts) {
      std::printf("contact %s: %.3f-%.3f s, %.3g mm deep at most (at %.3f s)\n", c.pair.c_str(), c.first_time,
                  c.last_time, 1000.0 * c.max_depth, c.max_depth_time);
    }
  }
  if (r.standing) {
    const StanceTracking& s = r.stance;
    std::printf("standing (friction %s): base drifted up to %.3g cm (at %.3f s), tilted up to %.3g deg (at %.3f s)\n",
                FormatNumber(s.friction).c_str(), 100.0 * s.max_base_drift, s.max_base_drift_time,
                s.max_tilt * 180.0 / M_PI, s.max_tilt_time);
    for (const FootTracking& f : s.feet) {
      std::printf("foot %s: slipped up to %.3g mm (at %.3f s), lifted up to %.3g mm (at %.3f s)\n", f.link.c_str(),
                  1000.0 * f.max_slip, f.max_slip_time, 1000.0 * f.max_lift, f.max_lift_time);
    }
    std::printf("%s %.2f s after the motion (tilted %.3g deg, %.3g cm lower)\n", s.upright ? "upright" : "FALLEN",
                r.hold, s.final_tilt * 180.0 / M_PI, 100.0 * s.final_drop);
  }
  if (r.static_pairs > 0) {
    std::printf("not simulated: %d checked pairs fixed to the world on both sides (check reports them)\n",
                r.static_pairs);
  }
  if (r.tracked) {
    std::printf("tracked (within %s rad, %s mm, %s rad after the hold, contacts %s mm, speeds %s %% over their limits)\n",
                FormatNumber(r.thresholds.max_error).c_str(), FormatNumber(1000.0 * r.thresholds.max_drift).c_str(),
                FormatNumber(r.thresholds.max_settle).c_str(), FormatNumber(1000.0 * r.thresholds.max_depth).c_str(),
                FormatNumber(100.0 * r.thresholds.max_overspeed).c_str());
  } else {
    std::printf("NOT tracked: %s\n", r.first_failure.c_str());
    for (size_t k = 1; k < r.failures.size(); ++k) std::printf("  then: %s\n", r.failures[k].c_str());
  }
}

int RunSimulate(SimulateArgs& a) {
  auto controller = ParseTrackingController(a.controller);
  if (!controller.ok()) return ReportError(controller.status());
  a.options.controller = *controller;
  if (const Status s = ValidateSimulateOptions(a.options); !s.ok()) return ReportError(s);
  if (!a.sketches.empty() && a.sketches.size() != a.points.size()) {
    return ReportError(InvalidInput("give one --sketch per --point or none (got " + std::to_string(a.points.size()) +
                                    " points and " + std::to_string(a.sketches.size()) + " sketches)"));
  }
  std::vector<NamedFile> inputs = RobotInputs(a.robot, a.limits);
  inputs.push_back({"--traj", a.traj});
  inputs.push_back({"--scene", a.scene});
  inputs.push_back({"--obstacles", a.collision.obstacles});
  for (const std::string& s : a.sketches) inputs.push_back({"--sketch", s});
  if (const Status s = CheckOutputs({{"--out", a.out}, {"--report", a.report}}, inputs); !s.ok()) {
    return ReportError(s);
  }
  // --out's format by its extension, as ReadTrajectoryFile reads them back.
  const TrajectoryFormat format = EndsWith(a.out, ".json")                               ? TrajectoryFormat::kJson
                                  : EndsWith(a.out, ".yaml") || EndsWith(a.out, ".yml") ? TrajectoryFormat::kRos
                                                                                          : TrajectoryFormat::kCsv;
  SceneReplay replay;
  const Status loaded = a.scene.empty() ? LoadFiles(a, replay) : LoadScene(a, replay);
  if (!loaded.ok()) return ReportError(loaded);
  if (!a.stance.links.empty() || !(a.stance.settings == StanceSettings{})) {
    auto standing = StanceModelFor(replay.model, a.stance);
    if (!standing.ok()) return ReportError(standing.status());
    replay.model = *standing;
  }
  const std::string source = a.scene.empty() ? a.traj : a.scene + " (its result at 1 kHz)";
  const RobotModel& m = *replay.model;
  const std::vector<SimulatedPoint> points = replay.SimulatedPoints();
  PrintWarnings(replay.warnings);
  a.options.keep_samples = !a.out.empty();
  const CollisionWorld empty;
  auto report = SimulateTrajectory(m, replay.world ? *replay.world : empty, replay.planned, points, a.options);
  if (!report.ok()) return ReportError(report.status());
  std::printf("%s: %d samples over %.4f s\n", source.c_str(), replay.planned.samples(), report->duration);
  PrintReport(*report);
  if (!a.report.empty()) {
    if (const Status s = WriteSimulateReportJson(a.report, *report); !s.ok()) return ReportError(s);
  }
  if (!a.out.empty()) {
    SampledTrajectory& simulated = report->simulated;
    if (report->standing) simulated.base = report->base;  // where the pelvis went on the free base
    if (const Status s = WriteTrajectory(a.out, simulated, format); !s.ok()) return ReportError(s);
  }
  return report->tracked ? kExitOk : kExitFailure;
}

}  // namespace

void RegisterSimulateCommand(CLI::App& app, int& exit_code) {
  static SimulateArgs sim;
  CLI::App* c = app.add_subcommand(
      "simulate", "Replay a trajectory in MuJoCo with a tracking controller (exit 0 tracked, 1 not)");
  c->add_option("--robot", sim.robot, "Robot URDF (or --scene)");
  c->add_option("--limits", sim.limits, "Limits JSON");
  c->add_option("--traj", sim.traj, "Trajectory file: CSV, JSON or ROS (1 or 2) YAML (or --scene)");
  c->add_option("--scene", sim.scene, "A scene (.scene.json) whose stored result is replayed, with its points and collisions");
  c->add_option("--hold", sim.hold, "Configuration for joints the file leaves out");
  c->add_option("--controller", sim.controller, "pd (inverse-dynamics feedforward + PD) or computed-torque")
      ->capture_default_str();
  c->add_option("--timestep", sim.options.timestep, "MuJoCo's time step (s; 0: 1 ms, 0.5 ms standing)")->capture_default_str();
  c->add_option("--kp", sim.options.kp, "Position gain (1/s^2, times the joints' inertia)")->capture_default_str();
  c->add_option("--kd", sim.options.kd, "Velocity gain (1/s, times the joints' inertia)")->capture_default_str();
  c->add_option("--settle-time", sim.options.hold, "Seconds the last pose is held after the motion")
      ->capture_default_str();
  c->add_option("--max-error", sim.options.max_error, "Largest joint tracking error (rad or m)")->capture_default_str();
  c->add_option("--max-drift", sim.options.max_drift, "Largest drift of a --point from its planned path (m)")
      ->capture_default_str();
  c->add_option("--max-settle", sim.options.max_settle, "Largest joint error after the hold (rad or m)")
      ->capture_default_str();
  c->add_option("--max-depth", sim.options.max_depth, "Deepest contact allowed (m)")->capture_default_str();
  c->add_option("--max-overspeed", sim.options.max_overspeed, "Share a joint may run over its velocity limit")
      ->capture_default_str();
  c->add_option("--point", sim.points, "A mimicked point (LINK or LINK@x,y,z) whose drift is reported (repeatable)");
  c->add_option("--sketch", sim.sketches, "Its stroke (CSV), one per --point: the drift from the stroke is reported");
  c->add_option("--out", sim.out, "Write the simulated trajectory (CSV, or JSON/ROS YAML by extension)");
  c->add_option("--report", sim.report, "Write a JSON report of the replay");
  AddCollisionOptions(c, sim.collision);
  AddStanceOptions(c, sim.stance, /*balance_flag=*/false);
  c->add_option("--max-base-drift", sim.options.max_base_drift, "Standing: largest drift of the base (m)")
      ->capture_default_str();
  c->add_option("--max-slip", sim.options.max_slip, "Standing: largest slip of a sole along the floor (m)")
      ->capture_default_str();
  c->add_option("--max-lift", sim.options.max_lift, "Standing: largest lift of a sole off the floor (m)")
      ->capture_default_str();
  c->callback([&exit_code] { exit_code = RunSimulate(sim); });
}

}  // namespace sketchmimic::cli
