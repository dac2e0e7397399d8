// What a user chooses for a solve, in one type: the CLI's arguments, a scene
// file and the editor's document each hold a SolveSettings and a
// CollisionSettings (the CLI's floor is opt-in), with the defaults written here once, one
// validation and one conversion to what the solver takes. A new knob is a
// field here, a line in the scene parser (io/scene_io.cpp), a CLI option and
// a widget.
#pragma once

#include <memory>
#include <vector>

#include "collision/shapes.hpp"
#include "robot/stance.hpp"
#include "core/status.hpp"
#include "robot/robot_model.hpp"
#include "sketch/align.hpp"
#include "solve/sketch_solver.hpp"
#include "timing/time_optimizer.hpp"

namespace sketchmimic {

struct SolveSettings {
  double alpha = 1e-8;       ///< Stage 1's smoothing weight (the paper's α).
  double beta = 1.0;         ///< Stage 2's weight of the sketch's relative timing (β).
  double gamma = 0.01;       ///< Stage 2's weight of the total time (γ).
  int control_points = 0;    ///< 0: automatic, from the strokes' turning (geometric/resolution.hpp).
  double limit_scale = 1.0;  ///< Plan with this fraction of every limit (a safety margin), in (0, 1].
  bool jerk_limits = true;   ///< Hold the robot's jerk limits (where it has any).
  /// relative: the paper's (the sketch's relative timing, as fast as beta and
  /// gamma trade it); sketch: the sketch's own pace, slower only where a limit forces it.
  Tempo tempo = Tempo::kRelative;
  /// Strokes of different lengths on the shared timeline (never silently cut).
  StrokeAlignment align = StrokeAlignment::kHold;
  /// The time-aware path stage ("decoupled+"): stage 1 sees what the timing
  /// costs (SketchSolver::SolveTimeAware); lower J, a few times the compute.
  bool time_aware = false;

  bool operator==(const SolveSettings& other) const = default;
};

/// What is checked for collisions.
struct CollisionSettings {
  bool self = true;                 ///< Links against each other.
  bool floor = true;                ///< The plane through the robot's base, perpendicular to gravity.
  double margin = 0.01;             ///< Metres every checked pair keeps.
  std::vector<Obstacle> obstacles;  ///< Placed by the user.
  /// Contacts allowed ("allow": [["a", "b"], ...] in a scene): links or
  /// obstacles by name, e.g. a pen and the board it writes on.
  std::vector<DisabledPair> allowed;
  /// Standing on the floor (a scene's "stance": {"links": [...], "friction",
  /// "zmp_margin", "balance"}): the links whose soles carry the robot.
  StanceSettings stance;
  bool operator==(const CollisionSettings& other) const = default;
};

/// The settings' own checks (weights, control points, the limit scale),
/// naming the setting: what the solver would refuse, refused before it runs.
Status ValidateSettings(const SolveSettings& settings);

/// The solver's options for the settings: alpha and the control points for
/// stage 1, beta, gamma and the tempo for stage 2, on top of `base` (the
/// options no setting names: segments, torque limits, the collision world...).
SolveOptions ApplySettings(const SolveSettings& settings, SolveOptions base = {});

/// The robot a solve plans with: without its jerk limits when they are off,
/// every velocity, acceleration, jerk and torque limit times the limit scale
/// when it is below 1 (the robot itself when neither; a scale outside (0, 1]
/// is left to ValidateSettings and changes nothing here).
std::shared_ptr<const RobotModel> PlanningModel(std::shared_ptr<const RobotModel> robot, const SolveSettings& settings);

}  // namespace sketchmimic
