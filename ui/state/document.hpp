// The editor's document: what the user made (robot, mimicked points and their
// strokes, weights, drawing plane), with undo/redo of every edit. Plain data;
// the UI edits a copy in place and commits it after each completed edit.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "io/scene_io.hpp"
#include "robot/robot_model.hpp"
#include "sketch/align.hpp"
#include "sketch/target.hpp"
#include "solve/settings.hpp"
#include "timing/time_optimizer.hpp"

namespace sketchmimic::ui {

enum class DrawingPlane { kFacingCamera, kXY, kXZ, kYZ };
const char* DrawingPlaneName(DrawingPlane plane);
/// The plane a scene file names ("camera", "xy", "xz", "yz"), or kFacingCamera.
DrawingPlane DrawingPlaneFromKey(const std::string& key);
const char* DrawingPlaneKey(DrawingPlane plane);

struct Document {
  std::string robot_path;
  std::string limits_path;                ///< Empty: the robot's sidecar.
  std::vector<MimicTarget> points;        ///< Strokes may be empty (picked, not drawn yet).
  int active_point = -1;                  ///< Point the next stroke belongs to.
  SolveSettings settings;  ///< Weights, control points, limits, tempo, alignment, method.
  DrawingPlane plane = DrawingPlane::kFacingCamera;
  /// Collision checks (self, the floor, the margin, the user's obstacles,
  /// allowed contacts). A new document checks self-collision and the floor.
  CollisionSettings collision;
  /// Music on the timeline: the file (file_resolved, absolute or as opened),
  /// where it starts, and the beat grid. Not solved: an edit only redraws.
  SceneAudio audio;
  /// The timeline's frame rate (24, 25, 30 or 60): frame steps, frame numbers, video.
  int frame_rate = 30;
  /// Named times on the robot's clock (M at the playhead), by time.
  std::vector<TimelineMarker> markers;

  /// Pose pins (solve/pins.hpp); a pin's target is its point's index in
  /// `points`. A new stroke for a point drops its pins (SetStroke).
  std::vector<PosePin> pins;
  /// Takes (document_takes.cpp): other strokes kept for a point, by point and
  /// in their order; the point's own stroke and pins are its active take.
  std::vector<StrokeTake> takes;

  /// Points with a usable stroke (at least 2 samples).
  int DrawnPoints() const;
  /// The pins as the solver takes them: on the drawn points (renumbered as
  /// DrawnTargets), samples within their strokes.
  std::vector<PosePin> DrawnPins() const;
  /// A new stroke for point i: its pins go (their samples were of the old one).
  void SetStroke(int i, Sketch stroke);
  /// Removes point i with its pins (later points' pins renumbered).
  void ErasePoint(int i);
  /// Drops pins whose point or sample no longer exists.
  void DropStalePins();
  /// The points with their drawn strokes on the shared timeline (`align`).
  std::vector<MimicTarget> AlignedPoints() const;
  /// The drawn points, aligned, as the solver takes them.
  std::vector<MimicTarget> DrawnTargets() const;
  /// What the alignment does to strokes of different lengths (a sentence
  /// naming the points by link); empty when the strokes share their span.
  std::string AlignmentNote(const RobotModel* model) const;
  /// Same robot, limits (and limit settings) and points: a solve of one is a solve of the other.
  bool SameTargets(const Document& other) const;
  /// Same solver weights, control points and pins (a pin that changes only
  /// through its stroke or point is a change of SameTargets).
  bool SameWeights(const Document& other) const;
  // [SECTION] Takes (document_takes.cpp)
  /// Indices in `takes` of point i's takes, in order (empty: it has one stroke).
  std::vector<int> TakesOf(int i) const;
  /// Index in `takes` of point i's active take, or -1 when it has no list.
  int ActiveTake(int i) const;
  /// Keeps point i's stroke and pins as a take and starts a new active take
  /// with a copy of them (a redraw or an edit then changes the new one only).
  /// False when the point has no drawn stroke or already has kMaxTakes.
  bool NewTake(int i);
  /// Makes take k its point's active one: the point's stroke and pins go
  /// into the take they were (dropped when the stroke was cleared), take k's
  /// come out. False if k is active or unknown.
  bool UseTake(int k);
  /// Removes take k; an active one hands over to the next take of its point
  /// (else the one before). False if k is unknown.
  bool DeleteTake(int k);
  bool operator==(const Document& other) const = default;
};

/// Takes a point keeps at most.
inline constexpr int kMaxTakes = 32;


/// Linear undo history of document snapshots.
class UndoStack {
 public:
  void Reset(const Document& doc);
  /// Records doc as the new current state (drops the redo branch) if it differs.
  bool Commit(const Document& doc);
  bool CanUndo() const { return index_ > 0; }
  bool CanRedo() const { return index_ + 1 < history_.size(); }
  const Document& Undo();
  const Document& Redo();
  const Document& current() const { return history_[index_]; }

 private:
  std::vector<Document> history_;
  size_t index_ = 0;
};

}  // namespace sketchmimic::ui
