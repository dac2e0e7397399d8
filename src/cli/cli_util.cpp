#include "cli/cli_util.hpp"

#include <CLI/CLI.hpp>

#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "core/file_util.hpp"
#include "core/text.hpp"
#include "io/collision_io.hpp"
#include "io/collision_pairs_io.hpp"
#include "io/limits_io.hpp"
#include "io/obstacles_io.hpp"
#include "io/robot_loader.hpp"
#include "solve/certificate.hpp"
#include "solve/collision_check.hpp"
#include "io/trajectory_io.hpp"

namespace sketchmimic::cli {

namespace {

// The flag that changes a setting the core's message names.
std::string FlagHint(const Status& status) {
  const std::string& m = status.message();
  if (m.find("has no acceleration limits") != std::string::npos) return " (or give a limits file with --limits)";
  if (m.find("(the max duration setting)") != std::string::npos) return " (--max-duration)";
  if (m.rfind("sample rate ", 0) == 0) return " (--rate)";
  if (m.rfind("collides in every pose of the robot", 0) == 0) return " (--allow-contact LINK,OBSTACLE)";
  if (status.code() == StatusCode::kInfeasible && m.find("; not exported") != std::string::npos) {
    return " (pass --allow-infeasible to write it anyway)";
  }
  return "";
}

}  // namespace

int ReportError(const Status& status) {
  std::string message = status.message() + FlagHint(status);
  for (char& c : message) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  std::cerr << "sketchmimic: " << message << "\n";
  switch (status.code()) {
    case StatusCode::kOk: return kExitOk;
    case StatusCode::kInvalidInput:
    case StatusCode::kNotFound:
    case StatusCode::kIoError:
    case StatusCode::kUnsupported: return kExitBadInput;
    default: return kExitFailure;
  }
}

Expected<std::shared_ptr<const RobotModel>> LoadRobotFor(const std::string& urdf, const std::string& limits) {
  RobotLoadOptions options;
  options.limits_path = limits;
  auto model = LoadRobot(urdf, options);
  if (model.ok()) PrintWarnings((*model)->warnings());
  return model;
}

Expected<RobotPoint> ParsePoint(const RobotModel& model, const std::string& text) {
  const size_t at = text.find('@');
  const std::string link_name = text.substr(0, at);
  const auto link = model.FindLink(link_name);
  if (!link) {
    std::string names;
    for (size_t i = 0; i < model.links().size() && i < 12; ++i) names += (i ? ", " : "") + model.links()[i].name;
    return InvalidInput("--point: robot '" + model.name() + "' has no link '" + Ellipsize(link_name) + "' (links: " + names +
                        (model.links().size() > 12 ? ", ..." : "") + ")");
  }
  RobotPoint point{*link, Eigen::Vector3d::Zero()};
  if (at != std::string::npos) {
    double x, y, z;
    char extra;
    if (std::sscanf(text.c_str() + at + 1, "%lf,%lf,%lf%c", &x, &y, &z, &extra) != 3 || !std::isfinite(x) ||
        !std::isfinite(y) || !std::isfinite(z)) {
      return InvalidInput("--point '" + Ellipsize(text) + "': expected LINK@x,y,z with three finite numbers (metres)");
    }
    point.offset = Eigen::Vector3d(x, y, z);
    // Offsets reach the kinematics like sketch positions do: within 10 km.
    if (point.offset.cwiseAbs().maxCoeff() > 1e4) {
      return InvalidInput("--point '" + Ellipsize(text) + "': the offset is out of range (|x|, |y|, |z| <= 10000 m)");
    }
  }
  return point;
}

Expected<Eigen::VectorXd> ParseHold(const RobotModel& model, const std::string& text) {
  Eigen::VectorXd hold = model.NeutralConfiguration();
  if (text.empty()) return hold;
  std::stringstream ss(text);
  std::string item;
  int i = 0;
  while (std::getline(ss, item, ',')) {
    if (i >= model.nq()) return InvalidInput("--hold has more than " + std::to_string(model.nq()) + " values");
    const size_t first = item.find_first_not_of(" \t"), last = item.find_last_not_of(" \t");
    const std::string value = first == std::string::npos ? std::string() : item.substr(first, last - first + 1);
    char* end = nullptr;
    hold[i] = std::strtod(value.c_str(), &end);
    if (value.empty() || end != value.c_str() + value.size() || !std::isfinite(hold[i])) {
      return InvalidInput("--hold value " + std::to_string(i + 1) + " '" + Ellipsize(item, 40) +
                          "' is not a number (radians or metres, one per joint)");
    }
    if (std::abs(hold[i]) > 1e4) {
      return InvalidInput("--hold value " + std::to_string(i + 1) + " '" + Ellipsize(item, 40) +
                          "' is out of range (|v| <= 10000)");
    }
    ++i;
  }
  if (!text.empty() && text.back() == ',') return InvalidInput("--hold ends with a comma");
  if (i != model.nq()) return InvalidInput("--hold needs " + std::to_string(model.nq()) + " values, got " + std::to_string(i));
  return hold;
}

ProgressCallback TerminalProgress(bool enabled) {
  // SKETCHMIMIC_TRACE=1: the solvers' trace lines (rounds, terms, iterations) on stderr instead;
  // SKETCHMIMIC_TRACE=2: every iteration too.
  if (const char* trace = std::getenv("SKETCHMIMIC_TRACE"); trace && (trace == std::string("1") || trace == std::string("2"))) {
    const bool iterations = trace == std::string("2");
    return [iterations](const ProgressReport& r) {
      if (!r.detail.empty()) {
        std::fprintf(stderr, "%s: %s\n", SolveStageName(r.stage), r.detail.c_str());
      } else if (iterations) {
        std::fprintf(stderr, "%s: iteration %d objective %.10g infeasibility %.3g\n", SolveStageName(r.stage),
                     r.iteration, r.objective, r.infeasibility);
      }
    };
  }
  if (!enabled || !::isatty(2)) return {};
  return [](const ProgressReport& r) {
    std::fprintf(stderr, "\r%-14s iteration %4d  objective %-12.6g infeasibility %-10.3g", SolveStageName(r.stage),
                 r.iteration, r.objective, r.infeasibility);
    std::fflush(stderr);
  };
}

Expected<std::shared_ptr<const RobotModel>> CheckedPlanningModel(std::shared_ptr<const RobotModel> model,
                                                                 const SolveSettings& settings) {
  if (!(settings.limit_scale > 0.0 && settings.limit_scale <= 1.0)) {
    return InvalidInput("--limit-scale must be in (0, 1], got " + FormatNumber(settings.limit_scale));
  }
  return PlanningModel(std::move(model), settings);
}

void EndProgress(bool enabled) {
  if (enabled && ::isatty(2)) std::fprintf(stderr, "\r%80s\r", "");
}

void PrintWarnings(const std::vector<std::string>& warnings) {
  for (const std::string& w : warnings) std::fprintf(stderr, "sketchmimic: warning: %s\n", w.c_str());
}

void PrintSummary(const RobotModel& model, const SolveMetrics& m) {
  std::printf("geometric MSE %.6g m^2, relative temporal MSE %.6g s^2\n", m.geometric_mse, m.temporal_mse);
  std::printf("duration %.4f s (sketch %.4f s), %s\n", m.duration, m.sketch_duration, Verdict(m).c_str());
  if (m.limit_scale < 1.0) {
    std::printf("worst ratios (to the full limits; planned within %.3g of them): %s\n", m.limit_scale,
                DescribeRatios(model, m.ratios, m.torque_checked).c_str());
  } else {
    std::printf("worst ratios: %s\n", DescribeRatios(model, m.ratios, m.torque_checked).c_str());
  }
  // A motion within every ratio at its samples can still break a limit between them.
  if (const std::string d = DescribeAgreement(model, m.agreement, CertificateOptions{}.tolerance); !d.empty()) {
    std::printf("between the samples: %s\n", d.c_str());
  }
  std::printf("binding limits (share of the time): %s\n", DescribeBinding(model, m.binding).c_str());
  if (m.outer_iterations > 0 || m.decoupled_objective > 0.0) {
    std::printf("objective J %.6g (beta %g, gamma %g): %.6g from the decoupled solve after %d outer steps\n", m.objective,
                m.objective_beta, m.objective_gamma, m.decoupled_objective, m.outer_iterations);
  }
  if (m.jerk_limited && m.jerk_free_duration > 0.0) {
    std::printf("jerk-limited; the jerk-free time-optimal duration on this path is %.4f s (a lower bound: this "
                "result takes %.3f x)\n",
                m.jerk_free_duration, m.duration / m.jerk_free_duration);
  }
  for (size_t p = 0; p < m.pins.size(); ++p) {
    const PinOutcome& o = m.pins[p];
    std::printf("pin %zu: %s sample %d asked %.4f s, passed at %.4f s (%s)\n", p + 1, o.point.c_str(), o.pin.shown_sample(),
                o.pin.time, o.achieved, o.met() ? "met" : "MISSED");
  }
  if (m.clearance.checked) {
    std::printf("%s; stage 1: %d penalty rounds, %d collision refinements\n", DescribeClearance(m.clearance).c_str(),
                m.diagnostics.collision_rounds, m.diagnostics.collision_refinements);
  }
  if (m.balance_checked) {
    std::printf("stage 1: the resting centre of mass keeps %.1f mm inside the support polygon shrunk by its margin "
                "(%d balance rounds)\n",
                1e3 * m.diagnostics.stage1_com_margin, m.diagnostics.balance_rounds);
  }
  std::printf("solve %.1f ms (geometric %.1f ms, %d it, %d control points; timing %.1f ms, %d it, %d refinements)\n",
              m.diagnostics.total_ms, m.diagnostics.geometric_ms, m.diagnostics.geometric_iterations, m.control_points,
              m.diagnostics.timing_ms, m.diagnostics.timing_iterations, m.diagnostics.timing_refinements);
}

Status CheckOutputs(const std::vector<NamedFile>& outputs, const std::vector<NamedFile>& inputs) {
  for (size_t i = 0; i < outputs.size(); ++i) {
    const NamedFile& out = outputs[i];
    if (out.path.empty()) continue;
    const std::string folder = DirectoryOf(out.path);
    std::error_code ec;
    if (!std::filesystem::is_directory(folder, ec)) {
      return NotFound(out.option + " " + Ellipsize(out.path, 200) + ": folder " + Ellipsize(folder, 200) +
                      " does not exist");
    }
    if (std::filesystem::is_directory(out.path, ec)) {
      return InvalidInput(out.option + " " + Ellipsize(out.path, 200) + ": is a directory (give a file name)");
    }
    for (const NamedFile& in : inputs) {
      if (!in.path.empty() && SameFile(out.path, in.path)) {
        return InvalidInput(out.option + " " + Ellipsize(out.path, 200) + " is the " + in.option +
                            " file: refusing to overwrite an input (write to another file)");
      }
    }
    for (size_t j = 0; j < i; ++j) {
      if (!outputs[j].path.empty() && SameFile(out.path, outputs[j].path) &&
          !std::filesystem::is_character_file(out.path, ec)) {
        return InvalidInput(out.option + " and " + outputs[j].option + " name the same file " +
                            Ellipsize(out.path, 200));
      }
    }
  }
  return Status::Ok();
}

std::vector<NamedFile> RobotInputs(const std::string& urdf, const std::string& limits) {
  return {{"--robot", urdf},
          {"--limits", limits},
          {"robot's limits", SidecarLimitsPath(urdf)},
          {"robot's collision pairs", CollisionPairsPathFor(urdf)}};
}

int WriteExport(const Expected<SampledTrajectory>& samples, const std::string& path, const std::string& format_name) {
  auto format = ParseTrajectoryFormat(format_name);
  if (!format.ok()) return ReportError(format.status());
  if (!samples.ok()) return ReportError(samples.status());
  const Status status = WriteTrajectory(path, *samples, *format);
  return status.ok() ? kExitOk : ReportError(status);
}

void AddCollisionOptions(CLI::App* command, CollisionArgs& args) {
  command->add_option("--obstacles", args.obstacles, "Obstacles JSON (planes, boxes, spheres, cylinders, meshes)");
  command->add_flag("--floor", args.settings.floor,
                    "The floor the editor puts under the robot: perpendicular to gravity, through the lowest point of "
                    "its base (or of its neutral pose); it stands on it");
  command->add_option("--collision-margin", args.settings.margin, "Distance every checked pair keeps (m)")->capture_default_str();
  command->add_flag("--no-collision", args.no_collision, "Check no collisions at all");
  command->add_flag_function(
      "--no-self-collision", [&args](std::int64_t) { args.settings.self = false; }, "Do not check links against each other");
  command->add_option("--allow-contact", args.allow,
                      "A,B: links or obstacles that may touch (a tool on its work, two hands on one club); repeatable");
}

void AddStanceOptions(CLI::App* command, StanceArgs& args, bool balance_flag) {
  command->add_option("--stance", args.links,
                      "LINK[,LINK]: the robot stands on these links' soles on the floor, its root link free "
                      "(a humanoid's feet)")
      ->delimiter(',');
  command->add_option("--friction", args.settings.friction, "Friction coefficient of the soles on the floor")
      ->capture_default_str();
  command->add_option("--zmp-margin", args.settings.margin,
                      "The ZMP keeps this far inside the support polygon (m)")
      ->capture_default_str();
  if (balance_flag) {
    command->add_flag_function(
        "--no-balance", [&args](std::int64_t) { args.settings.balance = false; },
        "Standing, but without the ZMP and friction rows in the time scaling");
  }
}

Expected<std::shared_ptr<const RobotModel>> StanceModelFor(std::shared_ptr<const RobotModel> model,
                                                           const StanceArgs& args) {
  StanceSettings s = args.settings;
  s.links = args.links;
  if (!s.enabled()) {
    if (!(s == StanceSettings{})) return InvalidInput("--friction, --zmp-margin and --no-balance need --stance");
    return model;
  }
  SM_RETURN_IF_ERROR(ValidateStanceSettings(s));
  return StandingModel(std::move(model), s);
}

Expected<std::shared_ptr<const CollisionWorld>> CollisionWorldFor(const RobotModel& model, const CollisionArgs& args,
                                                                  std::vector<std::string>* warnings) {
  CollisionSettings settings = args.settings;
  if (!(settings.margin >= 0.0 && settings.margin <= 1.0)) {
    return InvalidInput("--collision-margin must be in [0, 1] m, got " + FormatNumber(settings.margin));
  }
  if (args.no_collision) return std::shared_ptr<const CollisionWorld>();
  if (!args.obstacles.empty()) {
    auto read = ReadObstaclesFile(args.obstacles);
    if (!read.ok()) return read.status();
    settings.obstacles = std::move(read->obstacles);
  }
  for (const std::string& pair : args.allow) {
    const size_t comma = pair.find(',');
    if (comma == std::string::npos || comma == 0 || comma + 1 == pair.size() ||
        pair.find(',', comma + 1) != std::string::npos) {
      return InvalidInput("--allow-contact takes two names separated by a comma (LINK,LINK or LINK,OBSTACLE), got '" +
                          Ellipsize(pair) + "'");
    }
    settings.allowed.push_back({pair.substr(0, comma), pair.substr(comma + 1), "scene"});
  }
  return LoadCollisionWorld(model, settings, warnings, args.obstacles);
}

}  // namespace sketchmimic::cli
