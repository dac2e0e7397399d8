#include "document.hpp"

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

int Document::DrawnPoints() const {
  int n = 0;
  for (const MimicPoint& p : points) n += p.stroke.size() >= 2;
  return n;
}

bool Document::operator==(const Document& o) const {
  if (robot_path != o.robot_path || limits_path != o.limits_path || active_point != o.active_point ||
      alpha != o.alpha || beta != o.beta || gamma != o.gamma || control_points != o.control_points ||
      plane != o.plane || points.size() != o.points.size()) {
    return false;
  }
  for (size_t i = 0; i < points.size(); ++i) {
    const MimicPoint &a = points[i], &b = o.points[i];
    if (a.link != b.link || a.offset != b.offset || a.weight != b.weight || a.stroke.t != b.stroke.t ||
        a.stroke.x != b.stroke.x) {
      return false;
    }
  }
  return true;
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
