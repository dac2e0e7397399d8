// CollisionWorld: the robot's links and the scene's obstacles as collision
// objects, the pairs that are checked, and their signed distances and
// gradients at a configuration. Built once per robot and scene, constant
// after, shared between threads; queries take the caller's RobotData (after
// ForwardKinematics).
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "collision/fcl_distance.hpp"
#include "collision/proxy.hpp"
#include "collision/shapes.hpp"
#include "core/status.hpp"
#include "robot/robot_data.hpp"
#include "robot/stance.hpp"

namespace sketchmimic {

struct CollisionOptions {
  bool self = true;         ///< Check link against link (but the disabled pairs).
  bool obstacles = true;    ///< Check links against the obstacles.
  double margin = 0.01;     ///< Metres every checked pair keeps apart.
  /// Contacts the scene allows (a gripped tool touching its work, two hands
  /// holding one club): links or obstacles by name, reason "scene". They are
  /// not checked, with or without the robot's NAME.collision.json.
  std::vector<DisabledPair> allowed;
};

/// How CollisionWorld::Distance measures a pair: apart, by our GJK
/// (collision/gjk.hpp, certified by its duality gap: FCL 0.7's GJK reports
/// some hull / hull distances up to 18 mm long on the G1, with its own
/// closest points inside the hulls); in overlap or within 1 um, by FCL's
/// contact query (MPR depth and normal).
enum class DistanceQuery {
  kExact,   ///< Stage 1, the seeds, the certificate and `check`.
  kReport,  ///< As kExact, overlaps refined (RefineOverlap): the depth a report gives.
};

/// Signed distance of one checked pair at a configuration.
struct PairDistance {
  int pair = -1;
  double distance = 0.0;
  Eigen::Vector3d point_a = Eigen::Vector3d::Zero();  ///< World frame, on object a.
  Eigen::Vector3d point_b = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  ///< d(distance)/d(point a).
};

/// Every shape's world pose at one configuration, and the world centres of
/// the proxy spheres of the robot's shapes (CollisionWorld::ShapePoses).
struct PosedShapes {
  std::vector<Transform> shapes;
  std::vector<Eigen::Vector3d> spheres;
};

class CollisionWorld {
 public:
  struct Object {
    std::string name;       ///< Link or obstacle name.
    int link = -1;          ///< Robot link, or -1 for an obstacle.
    int body = 0;           ///< Robot body it moves with (0: fixed to the world).
    std::vector<CollisionShape> shapes;                       ///< In the link frame (robot) or world.
    std::vector<std::shared_ptr<const FclGeometry>> fcl;      ///< Null for planes.
    /// An obstacle with a margin of its own: that margin less the world's.
    /// Its pairs' distances are reported less this, so that every check
    /// against the world's margin holds each pair to its own (PairMargin).
    double extra_margin = 0.0;
  };
  struct Pair {
    int a = 0, b = 0;       ///< Objects; a is always a robot link.
  };

  CollisionWorld() = default;  ///< Nothing to check.

  /// Robot objects from `links` (see RobotCollisionShapes), obstacles from
  /// `obstacles`; pairs: every two links on different bodies that `disabled`
  /// does not list and that are not within the margin at each of 200 random
  /// configurations (always_near: links built closer together than the
  /// margin) (when options.self), and every link, moving or fixed, against
  /// every obstacle (when options.obstacles), but the contacts
  /// options.allowed names and the links a support obstacle holds: links
  /// fixed to the world within the margin of it, links within the margin in
  /// every sampled configuration (mounted on it), and links resting on it in
  /// the neutral pose (within the margin, no deeper). An obstacle is never skipped for
  /// being near in every pose: a robot inside a box collides. `disabled` is
  /// checked against the robot (CheckCollisionPairs); an allowed contact
  /// naming no link or obstacle, or naming one thing twice, and an obstacle
  /// with the name of a link, are errors.
  static Expected<CollisionWorld> Create(const RobotModel& model, const std::vector<LinkShapes>& links,
                                         const ObstacleSet& obstacles, const CollisionPairs& disabled,
                                         const CollisionOptions& options);

  bool empty() const { return pairs_.empty(); }
  /// The robot's stance on the floor when the settings name one (the soles
  /// are found with the shapes the world is built from); the solver and the
  /// replay plan with WithStance(model, stance()). Null otherwise.
  const std::shared_ptr<const Stance>& stance() const { return stance_; }
  void set_stance(std::shared_ptr<const Stance> stance) { stance_ = std::move(stance); }
  /// Link pairs left out because they are within the margin at every sampled
  /// configuration: "pelvis / right_hip_roll_link".
  const std::vector<std::string>& always_near() const { return always_near_; }
  /// Link / obstacle pairs closer than the margin in every one of 200 random
  /// configurations (a robot inside a box, a pillar through its base):
  /// checked, and no motion can keep them clear.
  const std::vector<std::string>& always_colliding() const { return always_colliding_; }
  /// kInfeasible naming always_colliding()'s pairs (three, and how many more)
  /// and what to do about it; Ok when there are none.
  Status AlwaysCollidingStatus() const;
  /// Every pair of objects that is not checked, and why: "same body",
  /// NAME.collision.json's reasons ("adjacent", "default", "always",
  /// "never", "user"), "scene" (an allowed contact), "support" (a link
  /// resting on a support obstacle), "always near" (see always_near).
  const std::vector<DisabledPair>& skipped() const { return skipped_; }
  const CollisionOptions& options() const { return options_; }
  const std::vector<Object>& objects() const { return objects_; }
  const std::vector<Pair>& pairs() const { return pairs_; }
  /// "link2 / floor".
  std::string PairName(int pair) const;
  /// The margin the pair keeps: the world's, or its obstacle's own. The
  /// distances below are the pair's true distance less PairMargin(pair) -
  /// options().margin, so that one comparison with options().margin holds
  /// every pair to its own margin.
  double PairMargin(int pair) const { return options_.margin + ExtraMargin(pair); }

  /// Distances of every pair that may be closer than `within` (pairs whose
  /// bounding spheres are farther apart are skipped). Requires
  /// ForwardKinematics(model, data, q) first.
  void Distances(const RobotModel& model, const RobotData& data, double within, std::vector<PairDistance>* out) const;
  /// The closest pair (pair -1 and +infinity when there are no pairs).
  PairDistance Closest(const RobotModel& model, const RobotData& data) const;
  /// Signed distance of one pair.
  PairDistance Distance(const RobotModel& model, const RobotData& data, int pair) const;
  /// World pose of every shape and its proxy spheres (after
  /// ForwardKinematics), for Distance and LowerBound below: computing them
  /// once serves every pair at that configuration.
  void ShapePoses(const RobotModel& model, const RobotData& data, PosedShapes* poses) const;
  /// With kReport, an overlap's depth is the shortest separating
  /// translation along a few directions (RefineOverlap: for reports; the
  /// optimizer keeps FCL's contact depth and normal, which it converges on).
  PairDistance Distance(const PosedShapes& poses, int pair, DistanceQuery query = DistanceQuery::kExact) const;
  /// A lower bound on the pair's distance from its proxies (closed form, no
  /// FCL): the farthest of the bounding spheres' and the proxy spheres'
  /// bounds, per shape pair, the least over shape pairs (against an obstacle
  /// its exact point bound, collision/proxy.hpp). It stops at the first
  /// bound at or below `within`, so a result above `within` is a bound on the
  /// whole pair and one at or below it only says the pair may be that near.
  double LowerBound(const PosedShapes& poses, int pair, double within) const {
    const double extra = ExtraMargin(pair);
    return BoundWithin(poses, pair, within + extra) - extra;
  }
  /// False when the pair's proxies are farther apart than `within` (then its
  /// distance is too).
  bool MayBeWithin(const PosedShapes& poses, int pair, double within) const {
    return LowerBound(poses, pair, within) <= within;
  }
  /// Proxy of each shape (ShapeProxy), objects in order, shapes in order.
  const std::vector<ShapeProxy>& proxies() const { return proxy_; }
  /// d(distance)/dq (1 x nq) of a pair distance computed at the same
  /// configuration: normal . (J_a(point_a) - J_b(point_b)).
  void Gradient(const RobotModel& model, const RobotData& data, const PairDistance& d,
                Eigen::Ref<Eigen::RowVectorXd> gradient) const;

 private:
  std::shared_ptr<const Stance> stance_;
  /// How much more than the world's margin the pair keeps (its obstacle's Object::extra_margin).
  double ExtraMargin(int pair) const { return objects_[pairs_[pair].b].extra_margin; }
  /// LowerBound of the pair's true distance.
  double BoundWithin(const PosedShapes& poses, int pair, double within) const;
  void Index();
  void DropAlwaysNear(const RobotModel& model);
  Status DropSupported(const RobotModel& model);

  CollisionOptions options_;
  std::vector<Object> objects_;
  std::vector<Pair> pairs_;
  std::vector<std::string> always_near_;
  std::vector<std::string> always_colliding_;
  std::vector<DisabledPair> skipped_;
  std::vector<bool> support_;       ///< Per object: an obstacle the robot stands on (Obstacle::support).
  std::vector<int> shape_offset_;   ///< First shape of each object in a pose list (and the total at the end).
  std::vector<double> bound_;       ///< Bounding radius per shape, same order.
  std::vector<ShapeProxy> proxy_;   ///< Per shape, same order.
  std::vector<int> sphere_offset_;  ///< First proxy sphere of each shape in PosedShapes::spheres (robot shapes only; total at the end).
};

/// The floor: a support plane named "floor" perpendicular to gravity (free above; +z
/// without gravity) under the robot: through the lowest point of the
/// collision shapes fixed to the world (the base an arm stands on) or of the
/// robot in its neutral pose, whichever is lower (a humanoid fixed at its
/// pelvis stands on its feet), or through the root frame's origin when the
/// robot has no shapes.
Obstacle FloorObstacle(const RobotModel& model, const std::vector<LinkShapes>& links);

/// Checks that the pairs were made for `model` (when they name a robot) and
/// name only its links; the message names the file and the link.
Status CheckCollisionPairs(const CollisionPairs& pairs, const RobotModel& model);

/// NAME.collision.json's content: adjacent pairs (links on the same body or
/// on a body and its nearest ancestor with geometry), pairs in collision at
/// the neutral configuration ("default"), and, over `samples` random
/// configurations within the joint limits (seeded), pairs in collision in at
/// least 95 % of them ("always") or never ("never"). `user` pairs are kept.
Expected<CollisionPairs> ComputeCollisionPairs(const RobotModel& model, const std::vector<LinkShapes>& links,
                                               int samples, unsigned seed, const std::vector<DisabledPair>& user);

}  // namespace sketchmimic
