// The editor's document: what the user made (robot, mimicked points and their
// strokes, weights), with undo/redo of every edit. Plain data; the UI edits it
// in place and calls Commit() after each completed edit.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "sketch/sketch.hpp"

namespace sketchmimic::ui {

enum class DrawingPlane { kFacingCamera, kXY, kXZ, kYZ };
const char* DrawingPlaneName(DrawingPlane plane);

struct MimicPoint {
  int link = 0;
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  ///< In the link frame.
  double weight = 1.0;
  Sketch stroke;                                      ///< Empty until drawn.
};

struct Document {
  std::string robot_path;
  std::string limits_path;                ///< Empty: the robot's sidecar.
  std::vector<MimicPoint> points;
  int active_point = -1;                  ///< Point the next stroke belongs to.
  double alpha = 1e-8, beta = 1.0, gamma = 0.01;
  int control_points = 16;
  DrawingPlane plane = DrawingPlane::kFacingCamera;

  /// Points with a usable stroke (at least 2 samples).
  int DrawnPoints() const;
  bool operator==(const Document& other) const;
};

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
