// A MuJoCo model (MJCF text) built from our robot model and collision world:
// the same bodies, joints and inertias the planner uses, the URDF's joint
// damping and friction, one torque motor per joint whose range is the
// effort limit, and as collision geometry the very shapes our collision
// model checks (hulls as meshes, primitives as themselves, the obstacles and
// the floor in the world), colliding in exactly the pairs it checks: a
// contact MuJoCo reports is one our model does not allow.
#pragma once

#include <string>
#include <vector>

#include "collision/collision_world.hpp"
#include "core/status.hpp"
#include "robot/robot_model.hpp"

namespace sketchmimic {

struct MjcfOptions {
  double timestep = 0.001;  ///< Seconds per step (1 kHz).
  /// MuJoCo reports a pair's contact once it is closer than this (m); 0:
  /// only when they touch. The simulator keeps 0 (a margin would push pairs
  /// apart early); the distance cross-check sets one to read distances.
  double contact_margin = 0.0;
  /// The root link on a free joint (kFloatingBase: MuJoCo's qpos position
  /// and quaternion w x y z, qvel world linear and local angular velocity),
  /// not fixed to the world (issue 29).
  bool floating_base = false;
  /// Standing (model.stance(); needs floating_base): a sphere of
  /// kSoleRadius on each sole contact, resting on the stance's floor (a
  /// plane "stance_floor"), with the stance's friction; the checked pairs of
  /// a stance link and the floor are left to them.
  bool stance = false;
  /// Per degree of freedom (empty: plain torque motors): each actuator is a
  /// PD, force = ctrl - kp q - kd qd clipped at the effort limit, and the
  /// integrator is implicit in velocity, so that a stiff joint that moves
  /// little (an ankle whose foot lifts) stays stable; ctrl is then the
  /// feedforward plus kp q_ref + kd qd_ref.
  std::vector<double> kp, kd;
};

inline constexpr double kSoleRadius = 0.002;

inline constexpr const char* kFloatingBase = "floating_base";

/// What the MJCF's geoms are, for reading MuJoCo's contacts back.
struct MjcfGeom {
  int object = -1;  ///< CollisionWorld object.
  int shape = 0;    ///< Its shape.
};

struct Mjcf {
  std::string xml;
  std::vector<MjcfGeom> geoms;  ///< Geom id k is geoms[k] (named "g<k>"): every geom is a collision shape.
  /// MuJoCo's geom pair (smaller id first) -> the world's checked pair.
  std::vector<std::pair<std::pair<int, int>, int>> pairs;
  int static_pairs = 0;         ///< Checked pairs that cannot move (a link fixed to the world and an obstacle): left out.
  int sole_pairs = 0;           ///< Checked pairs of a stance link and the floor, left to the soles.
};

/// MuJoCo's geom ids to the world's checked pairs.
class MjcfPairs {
 public:
  /// `geom_names` by MuJoCo geom id (MujocoInfo::geoms).
  MjcfPairs(const Mjcf& mjcf, const std::vector<std::string>& geom_names);
  /// The checked pair of two MuJoCo geoms (-1: none).
  int Pair(int geom1, int geom2) const;

 private:
  const Mjcf& mjcf_;
  std::vector<int> index_;  // MuJoCo geom id -> Mjcf::geoms index (-1: not ours)
};

/// The MJCF for `model` (with `world`'s shapes, which may be empty). Joints
/// are named as the model's degrees of freedom, motors "<joint>". The model
/// needs inertials (kInvalidInput naming the robot otherwise).
Expected<Mjcf> BuildMjcf(const RobotModel& model, const CollisionWorld& world, const MjcfOptions& options);

}  // namespace sketchmimic
