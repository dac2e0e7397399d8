// Scene files (NAME.scene.json): everything the editor shows, so a session
// can be saved, shared and reopened — robot, mimicked points with their
// sketches and weights, solver weights, camera, and optionally the result.
//
// {"format": "sketchmimic-scene", "version": 1,
//  "robot": "relative/or/absolute.urdf", "limits": "optional.json",
//  "points": [{"link": "tip", "offset": [x, y, z], "weight": 1,
//              "sketch": [[t, x, y, z], ...],
//              "pins": [{"sample": i, "time": seconds}, ...],   (solve/pins.hpp)
//              "takes": [{"name": "take 1", "sketch": [...], "pins": [...]},
//                        {"name": "take 2", "active": true}, ...]}],   (StrokeTake)
//  "solver": {"alpha": 1e-8, "beta": 1, "gamma": 0.01, "control_points": 16 (0: automatic),
//             "limit_scale": 1, "jerk_limits": true, "tempo": "relative" | "sketch",
//             "align": "hold" | "stretch" | "trim" (sketch/align.hpp),
//             "method": "decoupled" | "decoupled+" (the time-aware path stage)},
//  "camera": {"target": [x, y, z], "distance": d, "yaw": a, "pitch": b, "orthographic": false},
//  "drawing_plane": "camera" | "xy" | "xz" | "yz",
//  "collision": {"self": true, "floor": true, "margin": 0.01,
//                "obstacles": [<obstacle>, ...]},   (io/obstacles_io.hpp)
//  "audio": {"file": "music.wav", "offset": 0, "bpm": 120, "beat_phase": 0},  (io/audio.hpp)
//  "timeline": {"frame_rate": 30, "markers": [{"time": 1.5, "name": "hit"}]},
//  "joints": [q0, ...],
//  "result": {"path": <path JSON>, "scaling": [x_0, ..., x_K],
//             "kind": "smooth", "profile": [c_1, ..., c_K]}}
// ("kind" and "profile" only for a jerk-limited result: the coefficients of
// its C1 squared-speed profile, timing/scaling/smooth_profile.hpp; "scaling" then
// holds its node values, for reading only).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "collision/shapes.hpp"
#include "core/status.hpp"
#include "io/audio.hpp"
#include "robot/robot_model.hpp"
#include "sketch/align.hpp"
#include "sketch/target.hpp"
#include "solve/settings.hpp"
#include "timing/time_optimizer.hpp"
#include "timing/scaling/time_scaling.hpp"

namespace sketchmimic {

struct SceneCamera {
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  double distance = 5.0, yaw = -1.5707963267948966, pitch = 0.25;
  bool orthographic = false;  ///< Parallel projection ("orthographic": true).
};

/// The music on the timeline: a file, where it starts, and its beat grid.
struct SceneAudio {
  std::string file;           ///< As written in the file ("" for a beat grid without music).
  std::string file_resolved;  ///< Resolved against the scene file's folder.
  /// Timeline seconds at which the file's first sample plays (negative: its
  /// first -offset seconds are skipped).
  double offset = 0.0;
  BeatGrid beats;             ///< "bpm" (0: none) and "beat_phase" (a beat's time on the timeline).
  bool operator==(const SceneAudio& other) const = default;
};

/// A named time on the robot's clock ("timeline": {"markers": [...]}).
struct TimelineMarker {
  double time = 0.0;
  std::string name;
  bool operator==(const TimelineMarker& other) const = default;
};

/// One of several strokes kept for a point (the editor's takes). The point's
/// own stroke and pins are its active take, listed here only by name and
/// place ("active": true, no stroke, no pins); the others hold theirs.
struct StrokeTake {
  int point = 0;              ///< Index of the point in `points`.
  std::string name;           ///< Unique among the point's takes ("take 2").
  bool active = false;
  Sketch stroke;              ///< Empty for the active take.
  std::vector<PosePin> pins;  ///< Samples of `stroke`; target is `point` (none for the active take).
  bool operator==(const StrokeTake& other) const = default;
};

/// The longest take name kept (characters).
inline constexpr size_t kMaxTakeName = 60;

/// The longest marker name kept (characters).
inline constexpr size_t kMaxMarkerName = 120;

struct SceneResult {
  std::vector<std::string> joints;
  std::vector<double> knots;
  std::vector<std::vector<double>> control_points;
  std::vector<double> scaling;  ///< Squared path speeds at the nodes.
  std::vector<double> profile;  ///< A smooth (jerk-limited) scaling's coefficients; empty for piecewise linear.
};

/// The time scaling a scene result describes (smooth when it has a profile).
TimeScaling SceneScaling(const SceneResult& result);
/// The trajectory a scene result describes, for `model` (kInvalidInput when
/// its joints, knots or control points do not fit the model).
Expected<Trajectory> SceneTrajectory(const SceneResult& result, const RobotModel& model);

struct SceneFile {
  std::string robot;              ///< As written in the file.
  std::string robot_resolved;     ///< Resolved against the scene file's folder.
  std::string limits, limits_resolved;
  /// The robot, loaded from robot_resolved (and limits_resolved) when the scene
  /// is read; needed to write points (their links are written by name).
  std::shared_ptr<const RobotModel> model;
  /// Mimicked points (links resolved against `model`); a stroke may be empty
  /// (a point picked but not yet drawn).
  std::vector<MimicTarget> points;
  /// Pose pins; a pin's target is its point's index in `points`.
  std::vector<PosePin> pins;
  /// Takes, by point and in their order; a point with any has one active.
  std::vector<StrokeTake> takes;
  SolveSettings settings;  ///< "solver" ("method": "decoupled+" is settings.time_aware).
  std::optional<SceneCamera> camera;
  /// The editor's drawing plane ("camera", "xy", "xz" or "yz"); absent in older files.
  std::optional<std::string> drawing_plane;
  std::optional<CollisionSettings> collision;  ///< Absent in older files: nothing is checked.
  std::optional<SceneAudio> audio;  ///< Music on the timeline; absent: none.
  /// The timeline's frame rate ("timeline": {"frame_rate": 24, 25, 30 or 60}); absent: 30.
  std::optional<int> frame_rate;
  std::vector<TimelineMarker> markers;  ///< "timeline": {"markers": [{"time": s, "name": "..."}]}
  std::vector<double> joints;     ///< Pose for the joint sliders (may be empty).
  std::optional<SceneResult> result;
};

/// The result part of a scene for a solved trajectory.
SceneResult MakeSceneResult(const std::vector<std::string>& joint_names, const Trajectory& trajectory);

/// Parses scene JSON; relative robot/limits paths resolve against base_dir,
/// the robot is loaded and every point's link resolved against it. Errors
/// name the source and the field (or the robot file and its problem).
Expected<SceneFile> ParseSceneJson(const std::string& text, const std::string& source, const std::string& base_dir);
Expected<SceneFile> ReadSceneFile(const std::string& path);
/// The file's text; fails when points are given without the model that names their links.
Expected<std::string> FormatSceneJson(const SceneFile& scene);
/// Writes atomically.
Status WriteSceneFile(const std::string& path, const SceneFile& scene);

}  // namespace sketchmimic
