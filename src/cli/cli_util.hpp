// What the subcommands share: exit codes and one-line errors, loading the
// robot, reading points and configurations from arguments, progress on the
// terminal, summaries, and writing an export.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "collision/collision_world.hpp"
#include "core/progress.hpp"
#include "core/status.hpp"
#include "robot/kinematics.hpp"
#include "robot/robot_model.hpp"
#include "robot/stance.hpp"
#include "solve/settings.hpp"
#include "solve/export.hpp"
#include "solve/metrics.hpp"

namespace CLI {
class App;
}

namespace sketchmimic::cli {

/// Exit codes of the tool.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;   ///< Solver failure, cancel, or an infeasible trajectory (check).
inline constexpr int kExitBadInput = 2;  ///< Bad input or usage.

/// Prints "sketchmimic: <message>" on one line to stderr (with the flag that
/// changes it, where the core names a setting) and returns the exit code for
/// the status: 2 for input problems, 1 for solver problems.
int ReportError(const Status& status);

/// Loads the robot and prints its warnings (no inertials, missing meshes...) on stderr.
Expected<std::shared_ptr<const RobotModel>> LoadRobotFor(const std::string& urdf, const std::string& limits);

/// Collision settings shared by solve and check: the core's CollisionSettings,
/// with the floor opt-in (a scene's is on by default), and what only the
/// command line has: a file to read the obstacles from, a switch for none at
/// all, and the allowed contacts as typed.
struct CollisionArgs {
  CollisionArgs() { settings.floor = false; }
  CollisionSettings settings;     ///< --floor, --collision-margin, --no-self-collision
  std::string obstacles;          ///< --obstacles FILE.json (read into settings.obstacles)
  bool no_collision = false;      ///< --no-collision: nothing is checked
  std::vector<std::string> allow; ///< --allow-contact A,B (repeatable; into settings.allowed)
};
/// Adds --obstacles, --floor, --collision-margin, --no-collision, --no-self-collision and --allow-contact.
void AddCollisionOptions(CLI::App* command, CollisionArgs& args);
/// The collision world the arguments ask for (null: nothing to check);
/// loading remarks are added to `warnings` (printed with the result's).
Expected<std::shared_ptr<const CollisionWorld>> CollisionWorldFor(const RobotModel& model, const CollisionArgs& args,
                                                                  std::vector<std::string>* warnings);

/// --stance LINK[,LINK...] (repeatable), --friction, --zmp-margin and, with
/// `balance_flag`, --no-balance: the robot stands on those links.
struct StanceArgs {
  std::vector<std::string> links;
  StanceSettings settings;
};
void AddStanceOptions(CLI::App* command, StanceArgs& args, bool balance_flag);
/// The model standing on the links named (the model itself when none is).
Expected<std::shared_ptr<const RobotModel>> StanceModelFor(std::shared_ptr<const RobotModel> model,
                                                           const StanceArgs& args);

/// The model a command plans with (solve/settings.hpp's PlanningModel: without
/// jerk limits for --no-jerk or a method that cannot hold them, every limit
/// times --limit-scale), refusing a --limit-scale outside (0, 1].
Expected<std::shared_ptr<const RobotModel>> CheckedPlanningModel(std::shared_ptr<const RobotModel> model,
                                                                 const SolveSettings& settings);

/// Parses "LINK" or "LINK@x,y,z" into a point of the robot.
Expected<RobotPoint> ParsePoint(const RobotModel& model, const std::string& text);

/// Parses "--hold" (comma-separated, one value per joint); the neutral pose when empty.
Expected<Eigen::VectorXd> ParseHold(const RobotModel& model, const std::string& text);

/// Progress on stderr when it is a terminal and `enabled`; EndProgress clears the line.
ProgressCallback TerminalProgress(bool enabled);
void EndProgress(bool enabled);

void PrintWarnings(const std::vector<std::string>& warnings);
void PrintSummary(const RobotModel& model, const SolveMetrics& metrics);

/// A file a command reads or writes, with the option that names it.
struct NamedFile {
  std::string option;  ///< "--out", "--sketch"...
  std::string path;
};
/// Checked before anything is solved or written: every output's folder
/// exists, no output is a directory or one of the inputs (through links too)
/// or another output. Empty paths are skipped. The message names both options.
Status CheckOutputs(const std::vector<NamedFile>& outputs, const std::vector<NamedFile>& inputs);
/// The robot's own files beside its URDF (its limits sidecar and
/// NAME.collision.json), as inputs for CheckOutputs.
std::vector<NamedFile> RobotInputs(const std::string& urdf, const std::string& limits);

/// Writes samples produced by the export pipeline in `format_name` (csv, json, ros).
int WriteExport(const Expected<SampledTrajectory>& samples, const std::string& path, const std::string& format_name);

}  // namespace sketchmimic::cli
