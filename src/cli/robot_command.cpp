// `sketchmimic robot info ROBOT.urdf [--limits L.json]`: what the tool
// understood of a robot: its joints and limits, links and total mass.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <string>

#include "cli/cli_util.hpp"
#include "cli/commands.hpp"
#include "collision/collision_world.hpp"
#include "io/collision_io.hpp"
#include "io/collision_pairs_io.hpp"
#include "collision/proxy.hpp"
#include "core/file_util.hpp"
#include "io/robot_loader.hpp"

namespace sketchmimic::cli {

namespace {

std::string Num(double value, const char* format = "%.4g") {
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), format, value);
  return buffer;
}

// The collision shapes and their proxies (collision/proxy.hpp): how many,
// and how far the proxies reach beyond the shapes (what the screen costs).
void PrintCollisionShapes(const RobotModel& model) {
  std::vector<std::string> warnings;
  auto shapes = LoadRobotCollisionShapes(model, &warnings);
  if (!shapes.ok()) {
    std::printf("\ncollision    not loaded: %s\n", shapes.status().message().c_str());
    return;
  }
  int count = 0, spheres = 0, meshes = 0;
  double worst = 0.0;
  std::string worst_link = "none";
  std::vector<double> overshoots;
  for (const LinkShapes& link : *shapes) {
    for (const CollisionShape& shape : link.shapes) {
      const ShapeProxy proxy = MakeShapeProxy(shape);
      const double overshoot = ProxyOvershoot(shape, proxy);
      ++count;
      meshes += shape.kind == CollisionShape::Kind::kConvex;
      spheres += static_cast<int>(proxy.spheres.size());
      overshoots.push_back(overshoot);
      if (overshoot > worst) {
        worst = overshoot;
        worst_link = model.links()[link.link].name;
      }
    }
  }
  std::sort(overshoots.begin(), overshoots.end());
  std::printf("\ncollision    %d shapes on %zu links (%d mesh hulls); proxies: %d spheres\n", count, shapes->size(),
              meshes, spheres);
  if (!overshoots.empty()) {
    std::printf("proxy reach  beyond the shapes: median %.1f mm, worst %.1f mm (%s); they only screen pairs,\n"
                "             every distance used is the exact shape's\n",
                1e3 * overshoots[overshoots.size() / 2], 1e3 * worst, worst_link.c_str());
  }
  for (const std::string& w : warnings) std::printf("warning: %s\n", w.c_str());
}

int RunRobotInfo(const std::string& urdf, const std::string& limits) {
  RobotLoadOptions options;
  options.limits_path = limits;
  auto loaded = LoadRobot(urdf, options);
  if (!loaded.ok()) return ReportError(loaded.status());
  const RobotModel& model = **loaded;
  std::printf("robot        %s\n", model.name().c_str());
  std::printf("file         %s\n", model.source_path().c_str());
  std::printf("limits file  %s\n", model.limits_path().empty() ? "(none)" : model.limits_path().c_str());
  std::printf("links        %zu, joints %zu, degrees of freedom %d\n", model.links().size(), model.joints().size(),
              model.nq());
  std::printf("total mass   %s kg\n", Num(model.TotalMass(), "%.3f").c_str());
  std::printf("gravity      [%s, %s, %s] m/s^2\n", Num(model.gravity().x()).c_str(), Num(model.gravity().y()).c_str(),
              Num(model.gravity().z()).c_str());
  std::printf("torque limits %s\n", model.has_inertials() ? "enforced (robot has inertials)" : "unavailable (no inertials)");
  std::printf("\n%-26s %-10s %10s %10s %10s %10s %10s\n", "joint", "type", "lower", "upper", "velocity",
              "accel", "effort");
  for (int i = 0; i < model.nq(); ++i) {
    const DofLimits& l = model.limits()[i];
    const Joint& joint = model.joints()[model.bodies()[i + 1].joint];
    std::printf("%-26s %-10s %10s %10s %10s %10s %10s\n", joint.name.c_str(), JointTypeName(joint.type),
                Num(l.lower).c_str(), Num(l.upper).c_str(), Num(l.velocity).c_str(),
                std::isfinite(l.acceleration) ? Num(l.acceleration).c_str() : "missing",
                model.has_inertials() ? Num(l.effort).c_str() : "n/a");
  }
  std::printf("\nunits: rad or m; velocity per s, acceleration per s^2; effort N*m or N\n");
  for (const std::string& w : model.warnings()) std::printf("warning: %s\n", w.c_str());
  PrintCollisionShapes(model);
  return kExitOk;
}

// `sketchmimic robot collision-pairs ROBOT.urdf`: NAME.collision.json by
// sampling the joint space; the "user" pairs of an existing file are kept.
int RunCollisionPairs(const std::string& urdf, int samples, unsigned seed, const std::string& out) {
  if (samples < 0 || samples > 10000000) {
    return ReportError(InvalidInput("--samples must be in [0, 10000000], got " + std::to_string(samples)));
  }
  auto loaded = LoadRobot(urdf, RobotLoadOptions{});
  if (!loaded.ok()) return ReportError(loaded.status());
  const RobotModel& model = **loaded;
  std::vector<std::string> warnings;
  auto shapes = LoadRobotCollisionShapes(model, &warnings);
  if (!shapes.ok()) return ReportError(shapes.status());
  PrintWarnings(warnings);
  const std::string path = out.empty() ? CollisionPairsPathFor(model.source_path()) : out;
  std::vector<DisabledPair> user;
  if (FileExists(path)) {
    auto existing = ReadCollisionPairsFile(path);
    if (!existing.ok()) return ReportError(existing.status());
    for (const DisabledPair& p : existing->disabled) {
      if (p.reason == "user") user.push_back(p);
    }
  }
  auto pairs = ComputeCollisionPairs(model, *shapes, samples, seed, user);
  if (!pairs.ok()) return ReportError(pairs.status());
  if (const Status s = CheckOutputs({{"--out", path}}, {{"--robot", urdf}}); !s.ok()) return ReportError(s);
  const Status written = WriteCollisionPairsFile(*pairs, path);
  if (!written.ok()) return ReportError(written);
  std::map<std::string, int> count;
  for (const DisabledPair& p : pairs->disabled) ++count[p.reason];
  const size_t links = shapes->size();
  std::printf("%s: %zu of %zu link pairs not checked (", path.c_str(), pairs->disabled.size(), links * (links - 1) / 2);
  bool first = true;
  for (const auto& [reason, n] : count) {
    std::printf("%s%s %d", first ? "" : ", ", reason.c_str(), n);
    first = false;
  }
  std::printf(") from %d samples\n", samples);
  return kExitOk;
}

}  // namespace

void RegisterRobotCommands(CLI::App& app, int& exit_code) {
  CLI::App* robot = app.add_subcommand("robot", "Inspect a robot model");
  robot->require_subcommand(1);
  CLI::App* info = robot->add_subcommand("info", "Print joints, limits and total mass of a URDF robot");
  // Option storage lives as long as the app (parsing happens in main).
  static std::string urdf, limits;
  info->add_option("urdf", urdf, "Robot URDF file")->required();
  info->add_option("--limits", limits, "Limits JSON (default: NAME.limits.json next to the URDF)");
  info->callback([&exit_code] { exit_code = RunRobotInfo(urdf, limits); });
  CLI::App* pairs = robot->add_subcommand(
      "collision-pairs", "Write NAME.collision.json: link pairs never checked (adjacent, always or never in collision)");
  static std::string pairs_urdf, pairs_out;
  static int samples = 20000;
  static unsigned seed = 1;
  pairs->add_option("urdf", pairs_urdf, "Robot URDF file")->required();
  pairs->add_option("--samples", samples, "Random configurations to sample")->capture_default_str();
  pairs->add_option("--seed", seed, "Random seed")->capture_default_str();
  pairs->add_option("--out", pairs_out, "Output file (default: NAME.collision.json next to the URDF)");
  pairs->callback([&exit_code] { exit_code = RunCollisionPairs(pairs_urdf, samples, seed, pairs_out); });
}

}  // namespace sketchmimic::cli
