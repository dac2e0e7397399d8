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

std::vector<MimicTarget> Document::AlignedPoints() const { return AlignStrokes(points, align); }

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
  return DescribeAlignment(points, labels, align);
}

std::shared_ptr<const RobotModel> PlanningModel(const std::shared_ptr<const RobotModel>& robot, const Document& doc) {
  std::shared_ptr<const RobotModel> model = robot;
  if (model && !doc.jerk_limits && model->has_jerk_limits()) {
    model = std::make_shared<const RobotModel>(WithoutJerkLimits(*model));
  }
  if (model && doc.limit_scale > 0.0 && doc.limit_scale < 1.0) {
    model = std::make_shared<const RobotModel>(ScaleLimits(*model, doc.limit_scale));
  }
  return model;
}

bool Document::SameTargets(const Document& o) const {
  return robot_path == o.robot_path && limits_path == o.limits_path && points == o.points &&
         limit_scale == o.limit_scale && jerk_limits == o.jerk_limits && collision == o.collision && align == o.align;
}

bool Document::SameWeights(const Document& o) const {
  return alpha == o.alpha && beta == o.beta && gamma == o.gamma && control_points == o.control_points &&
         tempo == o.tempo && time_aware == o.time_aware;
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
