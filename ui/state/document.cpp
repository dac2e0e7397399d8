#include "state/document.hpp"

#include <algorithm>

#include "solve/pins.hpp"

namespace sketchmimic::ui {

const char* DrawingPlaneName(DrawingPlane plane) {
  switch (plane) {
    case DrawingPlane::kFacingCamera: return "facing the camera";
    case DrawingPlane::kXY: return "XY (horizontal)";
    case DrawingPlane::kXZ: return "XZ";
    case DrawingPlane::kYZ: return "YZ";
  }
  return "?";
}

const char* DrawingPlaneKey(DrawingPlane plane) {
  switch (plane) {
    case DrawingPlane::kFacingCamera: return "camera";
    case DrawingPlane::kXY: return "xy";
    case DrawingPlane::kXZ: return "xz";
    case DrawingPlane::kYZ: return "yz";
  }
  return "camera";
}

DrawingPlane DrawingPlaneFromKey(const std::string& key) {
  if (key == "xy") return DrawingPlane::kXY;
  if (key == "xz") return DrawingPlane::kXZ;
  if (key == "yz") return DrawingPlane::kYZ;
  return DrawingPlane::kFacingCamera;
}

int Document::DrawnPoints() const {
  int n = 0;
  for (const MimicTarget& p : points) n += p.drawn();
  return n;
}

std::vector<MimicTarget> Document::AlignedPoints() const { return AlignStrokes(points, settings.align); }

std::vector<MimicTarget> Document::DrawnTargets() const {
  std::vector<MimicTarget> targets;
  for (MimicTarget& p : AlignedPoints()) {
    if (p.drawn()) targets.push_back(std::move(p));
  }
  return targets;
}

std::string Document::AlignmentNote(const RobotModel* model) const {
  std::vector<std::string> labels;
  for (const MimicTarget& p : points) {
    const bool named = model && p.point.link >= 0 && p.point.link < static_cast<int>(model->links().size());
    labels.push_back(named ? model->links()[p.point.link].name : "point " + std::to_string(labels.size() + 1));
  }
  return DescribeAlignment(points, labels, settings.align);
}

bool Document::SameTargets(const Document& o) const {
  return robot_path == o.robot_path && limits_path == o.limits_path && points == o.points &&
         settings.limit_scale == o.settings.limit_scale && settings.jerk_limits == o.settings.jerk_limits &&
         collision == o.collision && settings.align == o.settings.align;
}

bool Document::SameWeights(const Document& o) const {
  const SolveSettings& a = settings;
  const SolveSettings& b = o.settings;
  return a.alpha == b.alpha && a.beta == b.beta && a.gamma == b.gamma && a.control_points == b.control_points &&
         a.tempo == b.tempo && a.time_aware == b.time_aware && pins == o.pins;
}

std::vector<PosePin> Document::DrawnPins() const {
  std::vector<int> drawn_index(points.size(), -1);
  int n = 0;
  for (size_t i = 0; i < points.size(); ++i) {
    if (points[i].drawn()) drawn_index[i] = n++;
  }
  const std::vector<MimicTarget> aligned = AlignedPoints();
  std::vector<PosePin> out;
  for (const PosePin& pin : pins) {
    if (pin.target < 0 || pin.target >= static_cast<int>(points.size()) || drawn_index[pin.target] < 0) continue;
    // On the aligned strokes the solver takes (a pin trimmed away is left out).
    auto mapped = AlignPins(points, aligned, {pin}, settings.align);
    if (!mapped.ok()) continue;
    PosePin p = mapped->front();
    p.target = drawn_index[pin.target];
    out.push_back(p);
  }
  return out;
}

void Document::SetStroke(int i, Sketch stroke) {
  if (i < 0 || i >= static_cast<int>(points.size())) return;
  points[i].stroke = std::move(stroke);
  pins.erase(std::remove_if(pins.begin(), pins.end(), [i](const PosePin& p) { return p.target == i; }), pins.end());
}

void Document::ErasePoint(int i) {
  if (i < 0 || i >= static_cast<int>(points.size())) return;
  points.erase(points.begin() + i);
  pins.erase(std::remove_if(pins.begin(), pins.end(), [i](const PosePin& p) { return p.target == i; }), pins.end());
  for (PosePin& p : pins) {
    if (p.target > i) --p.target;
  }
  takes.erase(std::remove_if(takes.begin(), takes.end(), [i](const StrokeTake& t) { return t.point == i; }), takes.end());
  for (StrokeTake& t : takes) {
    if (t.point > i) --t.point;
    for (PosePin& p : t.pins) p.target = t.point;
  }
}

void Document::DropStalePins() {
  pins.erase(std::remove_if(pins.begin(), pins.end(),
                            [this](const PosePin& p) {
                              return p.target < 0 || p.target >= static_cast<int>(points.size()) || p.sample < 0 ||
                                     p.sample >= static_cast<int>(points[p.target].stroke.size());
                            }),
             pins.end());
}

void UndoStack::Reset(const Document& doc) {
  history_ = {doc};
  index_ = 0;
}

bool UndoStack::Commit(const Document& doc) {
  if (!history_.empty() && history_[index_] == doc) return false;
  history_.resize(index_ + 1);
  history_.push_back(doc);
  index_ = history_.size() - 1;
  constexpr size_t kMaxHistory = 200;
  if (history_.size() > kMaxHistory) {
    history_.erase(history_.begin());
    --index_;
  }
  return true;
}

const Document& UndoStack::Undo() {
  if (CanUndo()) --index_;
  return history_[index_];
}

const Document& UndoStack::Redo() {
  if (CanRedo()) ++index_;
  return history_[index_];
}

}  // namespace sketchmimic::ui
