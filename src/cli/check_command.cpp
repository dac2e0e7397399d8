// `sketchmimic check`: a trajectory file (CSV, JSON or ROS YAML) against every
// limit and the collision world (exit 0 feasible and collision-free, 1 not).
// It runs the certificate every solve's own verdict runs (solve/certificate),
// and by default checks what `solve` keeps by default: the robot's links
// against each other (with its NAME.collision.json), and the obstacles (and
// floor) it is given. Its summary says what it did not check.
#include <cmath>
#include <cstdio>
#include <map>

#include "cli/cli_util.hpp"
#include "cli/commands.hpp"
#include "core/text.hpp"
#include "io/trajectory_io.hpp"
#include "solve/certificate.hpp"
#include "solve/collision_check.hpp"

namespace sketchmimic::cli {

namespace {

struct CheckArgs {
  std::string robot, limits, traj, hold;
  double tolerance = 1e-3;
  bool no_torque = false, no_jerk = false, self_collision = false;
  CollisionArgs collision;
  StanceArgs stance;
};

// "12 link pairs (adjacent 8, never 4)" for the pairs a world skips by `reasons`.
std::string CountSkipped(const CollisionWorld& world, const std::vector<std::string>& reasons) {
  std::map<std::string, int> count;
  int total = 0;
  for (const DisabledPair& p : world.skipped()) {
    for (const std::string& r : reasons) {
      if (p.reason == r) {
        ++count[r];
        ++total;
      }
    }
  }
  if (total == 0) return {};
  std::string parts;
  for (const auto& [reason, n] : count) parts += (parts.empty() ? "" : ", ") + reason + " " + std::to_string(n);
  return std::to_string(total) + " pairs (" + parts + ")";
}

// What the check left out, one clause each.
std::vector<std::string> NotChecked(const RobotModel& m, const CheckArgs& a, const Certificate& c,
                                    const CollisionWorld* world) {
  std::vector<std::string> out;
  if (!c.limits.torque_checked) {
    out.push_back(a.no_torque ? "torques (--no-torque)" : "torques (the robot has no inertials)");
  }
  if (!c.limits.jerk_checked) out.push_back(a.no_jerk ? "jerk (--no-jerk)" : "jerk (the robot has no jerk limits)");
  if (a.collision.no_collision) {
    out.push_back("collisions (--no-collision)");
    return out;
  }
  if (!a.collision.settings.self) out.push_back("links against each other (--no-self-collision)");
  if (a.collision.obstacles.empty() && !a.collision.settings.floor) {
    out.push_back("obstacles and floor (none given: --obstacles, --floor)");
  }
  if (world) {
    const std::string self = CountSkipped(*world, {"adjacent", "default", "always", "never", "user", "always near"});
    if (!self.empty()) {
      out.push_back("link pairs the robot's build keeps close or apart: " + self +
                    (m.source_path().empty() ? "" : " (see `sketchmimic robot collision-pairs`)"));
    }
    const std::string allowed = CountSkipped(*world, {"scene", "support"});
    if (!allowed.empty()) out.push_back("allowed contacts: " + allowed);
  }
  return out;
}

int RunCheck(const CheckArgs& a) {
  if (!(a.tolerance >= 0.0 && a.tolerance <= 1.0)) {
    return ReportError(InvalidInput("--tolerance must be a number in [0, 1] (a share of each limit), got " +
                                    FormatNumber(a.tolerance)));
  }
  auto robot = LoadRobotFor(a.robot, a.limits);
  if (!robot.ok()) return ReportError(robot.status());
  auto loaded = StanceModelFor(*robot, a.stance);
  if (!loaded.ok()) return ReportError(loaded.status());
  SolveSettings planning;
  planning.jerk_limits = !a.no_jerk;
  auto model = CheckedPlanningModel(*loaded, planning);
  if (!model.ok()) return ReportError(model.status());
  const RobotModel& m = **model;
  if (const Status s = CheckPlannable(m); !s.ok()) return ReportError(s);
  auto hold = ParseHold(m, a.hold);
  if (!hold.ok()) return ReportError(hold.status());
  std::vector<std::string> warnings;
  auto world = CollisionWorldFor(m, a.collision, &warnings);
  if (!world.ok()) return ReportError(world.status());
  auto tr = ReadTrajectoryFile(a.traj, m, *hold);
  if (!tr.ok()) return ReportError(tr.status());
  PrintWarnings(warnings);
  CertificateOptions options;
  options.tolerance = a.tolerance;
  options.torque = !a.no_torque;
  options.world = *world && !(*world)->empty() ? *world : nullptr;
  const Certificate c = CertifySamples(m, *tr, options);
  std::printf("%s: %d samples over %.4f s\n", a.traj.c_str(), c.limits.samples,
              c.limits.duration);
  if (!c.limits.derived.empty()) {
    std::string derived;
    for (const std::string& d : c.limits.derived) derived += (derived.empty() ? "" : " and ") + d;
    std::printf("the file gives no %s: derived from its positions at its own times\n", derived.c_str());
  }
  std::printf("worst ratios: %s\n", DescribeRatios(m, c.limits.ratios, c.limits.torque_checked).c_str());
  const std::string disagreement = DescribeAgreement(m, c.limits.agreement, a.tolerance);
  if (!disagreement.empty()) std::printf("%s\n", disagreement.c_str());
  if (m.has_jerk_limits()) {
    const EndAcceleration end = EndAccelerations(m, *tr);
    if (end.ratio > 1e-6) {
      std::printf("%s with acceleration %.4g of its limit on %s: with jerk limits a motion %s at zero acceleration\n",
                  end.at_start ? "starts" : "ends", end.ratio, m.DofName(end.joint).c_str(),
                  end.at_start ? "starts" : "ends");
    }
  }
  if (c.clearance.checked) std::printf("%s\n", DescribeClearance(c.clearance, "at every sample and 1 kHz between").c_str());
  const std::vector<std::string> unchecked = NotChecked(m, a, c, options.world.get());
  for (const std::string& u : unchecked) std::printf("not checked: %s\n", u.c_str());
  const bool feasible = c.feasible(), clear = c.collision_free();
  std::printf("%s\n", feasible && clear ? "feasible" : (feasible ? "NOT collision-free" : "NOT feasible"));
  return feasible && clear ? kExitOk : kExitFailure;
}

}  // namespace

void RegisterCheckCommand(CLI::App& app, int& exit_code) {
  static CheckArgs check;
  CLI::App* c = app.add_subcommand(
      "check", "Check a trajectory (CSV, JSON or ROS YAML) against every limit and collisions (exit 0 feasible, 1 not)");
  c->add_option("--robot", check.robot, "Robot URDF")->required();
  c->add_option("--limits", check.limits, "Limits JSON");
  c->add_option("--traj", check.traj, "Trajectory file: CSV, JSON or ROS (1 or 2) YAML")->required();
  c->add_option("--hold", check.hold, "Configuration for joints the file leaves out");
  c->add_option("--tolerance", check.tolerance, "Accepted relative excess over a limit, in [0, 1]")
      ->capture_default_str();
  c->add_flag("--no-torque", check.no_torque, "Ignore torque limits");
  c->add_flag("--no-jerk", check.no_jerk, "Ignore jerk limits");
  AddCollisionOptions(c, check.collision);
  AddStanceOptions(c, check.stance, /*balance_flag=*/false);
  c->add_flag("--self-collision", check.self_collision,
              "Check links against each other (the default, as in solve; kept for old scripts)");
  c->callback([&exit_code] { exit_code = RunCheck(check); });
}

}  // namespace sketchmimic::cli
