#include "state/display_pose.hpp"

#include <algorithm>

#include "robot/kinematics.hpp"

namespace sketchmimic::ui {

const RobotData& DisplayPose::Pose(std::shared_ptr<const RobotModel> model, const ResultView* view, double time,
                                   const Eigen::VectorXd& q) {
  if (model_ != model || !data_) {
    model_ = std::move(model);
    data_.emplace(*model_);
    valid_ = false;
  }
  if (view && !view->poses.empty() && view->poses.bodies == data_->num_bodies) {
    view->poses.At(time, *data_);  // a few dozen interpolations: cheaper than knowing it is the same
    view_ = view;
    time_ = time;
    valid_ = true;
    return *data_;
  }
  const Eigen::VectorXd shown = q.size() == model_->nq() ? q : model_->NeutralConfiguration();
  if (!(valid_ && view_ == nullptr && q_.size() == shown.size() && q_ == shown)) {
    PoseBodies(*model_, *data_, shown);  // sized from the model above
    ++kinematics_runs_;
    view_ = nullptr;
    q_ = shown;
    valid_ = true;
    touching_valid_ = false;
  }
  return *data_;
}

const std::vector<int>& DisplayPose::Touching(const std::shared_ptr<const CollisionWorld>& world) {
  static const std::vector<int> kNone;
  if (!valid_ || !world || world->empty()) return kNone;
  if (view_) {
    const std::vector<float>& t = view_->t;
    if (view_->touching.size() != t.size() || t.empty()) return kNone;
    const size_t hi = std::min<size_t>(std::lower_bound(t.begin(), t.end(), time_) - t.begin(), t.size() - 1);
    const size_t k = hi > 0 && time_ - t[hi - 1] < t[hi] - time_ ? hi - 1 : hi;
    return view_->touching[k];
  }
  if (!(touching_valid_ && touching_world_ == world)) {
    touching_ = TouchingLinks(*world, *model_, *data_);
    ++distance_runs_;
    touching_world_ = world;
    touching_valid_ = true;
  }
  return touching_;
}

}  // namespace sketchmimic::ui
