// What the editor shows of a solve result, sampled once on the worker thread
// when the result arrives (forward kinematics, Jacobians and inverse dynamics
// over up to 20,000 samples per point, the robot's pose over the motion and
// the links near a collision), so that the UI thread only draws.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "collision/collision_world.hpp"
#include "robot/robot_data.hpp"
#include "robot/robot_model.hpp"
#include "robot/stance.hpp"
#include "sketch/target.hpp"
#include "solve/sketch_solver.hpp"
#include "timing/binding.hpp"

namespace sketchmimic::ui {

/// The robot's body poses over the motion, so that playback, the onion skin
/// and picking show the pose at any time without forward kinematics: at the
/// executed paths' samples (200 Hz; every few of them past 6,000), the pose
/// between two samples interpolated: off forward kinematics by at most
/// a dt^2 / 8 (measured: 0.07 mm and 0.04 mrad on planar4's loops, 0.014 mm
/// and 0.10 mrad on the TX90L's hello).
struct PoseTrack {
  std::vector<double> t;                     ///< Sample times (s), increasing, from 0 to the duration.
  int bodies = 0;
  std::vector<Eigen::Quaterniond> rotation;  ///< World rotation of body b at sample k: [k * bodies + b].
  std::vector<Eigen::Vector3d> translation;  ///< Its position.
  bool empty() const { return t.empty(); }
  /// data.world_from_body at time t (clamped to the motion); the rest of
  /// `data` is left as it was.
  void At(double time, RobotData& data) const;
};

/// The links of the pairs closer than the world's margin at the pose in
/// `data` (after ForwardKinematics or PoseTrack::At), each once.
std::vector<int> TouchingLinks(const CollisionWorld& world, const RobotModel& model, const RobotData& data);

struct ResultView;
/// The sketch's clock (t_x(s(t)), seconds) at robot time t, interpolated
/// between the view's plot samples (0 without them).
double SketchTimeAt(const ResultView& view, double t);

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
  // The links within the margin at each plot sample (empty where none are).
  std::vector<std::vector<int>> touching;
  // Standing (the model had a stance, robot/stance.hpp): its support polygon,
  // and at each plot sample the centre of mass, the ZMP on the floor (NaN
  // where the plan pulls the feet up), the ZMP's and the resting centre of
  // mass's distance inside the polygon shrunk by the margin (mm; < 0
  // outside) and the balance ratio (1 at the limit).
  std::shared_ptr<const Stance> stance;
  std::vector<Eigen::Vector3f> com, zmp;
  std::vector<float> zmp_margin_mm, com_margin_mm, balance_ratio;
  PoseTrack poses;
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
