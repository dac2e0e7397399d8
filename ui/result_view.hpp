// What the editor shows of a solve result, sampled once on the worker thread
// when the result arrives (forward kinematics, Jacobians and inverse dynamics
// over up to 20,000 samples per point), so that the UI thread only draws.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "collision/collision_world.hpp"
#include "robot/robot_model.hpp"
#include "sketch/target.hpp"
#include "solve/sketch_solver.hpp"
#include "timing/binding.hpp"

namespace sketchmimic::ui {

struct ResultView {
  SolveResult result;
  uint64_t revision = 0;
  std::vector<std::vector<Eigen::Vector3f>> tip_paths;   ///< Executed path of each point (200 Hz).
  std::vector<std::vector<float>> tip_speeds;            ///< Its speed (m/s).
  std::vector<std::vector<LimitKind>> tip_binding;       ///< The limit that binds at each of its samples.
  // Sampled for plots (100 Hz).
  std::vector<float> t;
  std::vector<std::vector<float>> q, qd, qdd, tau;       ///< [joint][sample]
  std::vector<std::vector<float>> qddd;                  ///< [joint][sample]; empty unless jerk-limited.
  // The binding limit and the velocity-limit curve at every timing-grid node
  // (timing/binding.hpp), for the phase plane and the binding colouring.
  std::vector<BindingPoint> binding;
  // The sketch's clock at each plot sample (t_x(s(t)), seconds) and its length.
  std::vector<float> sketch_time;
  float sketch_duration = 0.0f;
  // Tip speed along the normalized path s of the active point (paper Fig. 6).
  std::vector<float> s, speed_desired, speed_executed;
  // The closest checked pair at each plot sample (when collisions were
  // checked): its signed distance (mm) and name, and the margin (mm).
  std::vector<float> clearance_mm;
  std::vector<int> clearance_pair;             ///< Index into clearance_names; -1: none.
  std::vector<std::string> clearance_names;    ///< "link2 / floor"
  float margin_mm = 0.0f;
  // Poses of the links over the motion (21 samples), for framing the view.
  std::vector<Eigen::Vector3d> link_positions;
};

/// Samples a result for display. `points` are all the document's points (the
/// executed path of each is drawn, drawn or not); `active` is the point whose
/// speed profile is plotted (the first drawn one if it has no stroke);
/// `collision` (may be null) is the world the solve kept clear of.
std::shared_ptr<const ResultView> BuildResultView(const RobotModel& model, const std::vector<MimicTarget>& points,
                                                  int active, SolveResult result, uint64_t revision,
                                                  const CollisionWorld* collision = nullptr);

}  // namespace sketchmimic::ui
