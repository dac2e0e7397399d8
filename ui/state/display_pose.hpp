// The robot's pose the editor shows, without forward kinematics per frame
// (MuJoCo simulate's rule: no physics on the render thread). A result's pose
// at the playback time comes from its pose track and the links it has near a
// collision from its plot samples, both computed on the worker
// (result_view.hpp); a pose set by hand (the joint sliders, no result) is
// computed once when it changes, and so are its links near a collision.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <vector>

#include "collision/collision_world.hpp"
#include "state/result_view.hpp"
#include "robot/robot_data.hpp"
#include "robot/robot_model.hpp"

namespace sketchmimic::ui {

class DisplayPose {
 public:
  /// The pose at `time` of `view`'s motion, or without a view (or a track)
  /// the configuration `q` of `model` (neutral when q has the wrong size).
  const RobotData& Pose(std::shared_ptr<const RobotModel> model, const ResultView* view, double time,
                        const Eigen::VectorXd& q);
  /// The links closer than `world`'s margin in the pose Pose returned last:
  /// the view's at the plot sample nearest its time, or for a hand-set pose
  /// computed once per pose and world.
  const std::vector<int>& Touching(const std::shared_ptr<const CollisionWorld>& world);
  /// Forward kinematics and distance queries run so far (for tests: none per
  /// frame while a result plays).
  int kinematics_runs() const { return kinematics_runs_; }
  int distance_runs() const { return distance_runs_; }

 private:
  // Held, so that a robot loaded later is never taken for this one.
  std::shared_ptr<const RobotModel> model_;
  std::optional<RobotData> data_;
  // What the pose is of: a view (not kept: its track is read every call) and
  // a time, or a hand-set configuration.
  const ResultView* view_ = nullptr;
  double time_ = 0.0;
  Eigen::VectorXd q_;
  bool valid_ = false;
  // The touching links of a hand-set pose, and the world they are for.
  std::shared_ptr<const CollisionWorld> touching_world_;
  bool touching_valid_ = false;
  std::vector<int> touching_;
  int kinematics_runs_ = 0, distance_runs_ = 0;
};

}  // namespace sketchmimic::ui
