// `sketchmimic check`: a trajectory file (CSV, JSON or ROS YAML) against every limit (exit 0 feasible, 1 not).
#include <cstdio>

#include "cli/cli_util.hpp"
#include "cli/commands.hpp"
#include "solve/collision_check.hpp"
#include "io/trajectory_io.hpp"

namespace sketchmimic::cli {

namespace {

struct CheckArgs {
  std::string robot, limits, traj, hold;
  double tolerance = 1e-3;
  bool no_torque = false, no_jerk = false, self_collision = false;
  CollisionArgs collision;
};

// Collisions at every row of the file (with --obstacles or --self-collision).
// Returns whether every row keeps the margin.
Expected<bool> CheckCollisions(const RobotModel& m, const SampledTrajectory& tr, const CheckArgs& a) {
  CollisionArgs args = a.collision;
  if (args.obstacles.empty() && !a.self_collision) args.no_collision = true;
  if (args.obstacles.empty()) args.no_self_collision = false;
  std::vector<std::string> warnings;
  auto world = CollisionWorldFor(m, args, &warnings);
  if (!world.ok()) return world.status();
  PrintWarnings(warnings);
  if (!*world || (*world)->empty()) return true;
  std::vector<Eigen::VectorXd> q;
  for (int k = 0; k < tr.samples(); ++k) q.push_back(tr.q.row(k).transpose());
  const ClearanceReport report = CheckClearance(m, **world, q, tr.t);
  std::printf("%s\n", DescribeClearance(report, "at every sample").c_str());
  return report.clear();
}

int RunCheck(const CheckArgs& a) {
  auto loaded = LoadRobotFor(a.robot, a.limits);
  if (!loaded.ok()) return ReportError(loaded.status());
  auto model = PlanningModel(*loaded, a.no_jerk, 1.0);
  if (!model.ok()) return ReportError(model.status());
  const RobotModel& m = **model;
  if (const Status s = CheckPlannable(m); !s.ok()) return ReportError(s);
  auto hold = ParseHold(m, a.hold);
  if (!hold.ok()) return ReportError(hold.status());
  auto tr = ReadTrajectoryFile(a.traj, m, *hold);
  if (!tr.ok()) return ReportError(tr.status());
  const bool torque = !a.no_torque && m.has_inertials();
  const LimitRatios ratios = CheckSampledTrajectory(m, *tr, torque);
  const int rows = tr->samples();
  const bool feasible = ratios.Max() <= 1.0 + a.tolerance && ratios.position_excess <= 1e-9;
  std::printf("%s: %d samples over %.4f s\n", a.traj.c_str(), rows, tr->t.back() - tr->t.front());
  std::printf("worst ratios: %s\n", DescribeRatios(m, ratios, torque).c_str());
  if (m.has_jerk_limits()) {
    const EndAcceleration end = EndAccelerations(m, *tr);
    if (end.ratio > 1e-6) {
      std::printf("%s with acceleration %.4g of its limit on %s: with jerk limits a motion %s at zero acceleration\n",
                  end.at_start ? "starts" : "ends", end.ratio, m.DofName(end.joint).c_str(),
                  end.at_start ? "starts" : "ends");
    }
  }
  auto clear = CheckCollisions(m, *tr, a);
  if (!clear.ok()) return ReportError(clear.status());
  std::printf("%s\n", feasible && *clear ? "feasible" : (feasible ? "NOT collision-free" : "NOT feasible"));
  return feasible && *clear ? kExitOk : kExitFailure;
}

}  // namespace

void RegisterCheckCommand(CLI::App& app, int& exit_code) {
  static CheckArgs check;
  CLI::App* c = app.add_subcommand("check", "Check a trajectory (CSV, JSON or ROS YAML) against every limit (exit 0 feasible, 1 not)");
  c->add_option("--robot", check.robot, "Robot URDF")->required();
  c->add_option("--limits", check.limits, "Limits JSON");
  c->add_option("--traj", check.traj, "Trajectory file: CSV, JSON or ROS (1 or 2) YAML")->required();
  c->add_option("--hold", check.hold, "Configuration for joints the file leaves out");
  c->add_option("--tolerance", check.tolerance, "Accepted relative excess over a limit")->capture_default_str();
  c->add_flag("--no-torque", check.no_torque, "Ignore torque limits");
  c->add_flag("--no-jerk", check.no_jerk, "Ignore jerk limits");
  AddCollisionOptions(c, check.collision);
  c->add_flag("--self-collision", check.self_collision,
              "Check links against each other (on with --obstacles unless --no-self-collision)");
  c->callback([&exit_code] { exit_code = RunCheck(check); });
}

}  // namespace sketchmimic::cli
