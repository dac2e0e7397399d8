// The dense collision check: signed distances of every checked pair at each
// sample of a motion (e.g. every millisecond), skipping a pair at a sample
// only when it provably cannot be closer than both the margin and the closest
// pair found so far (conservative advancement: since its last exact distance
// no point of either object moved farther than sum_j |dq_j| r_j, r_j bounding
// the object's distance from joint j). The minimum and every violation are exact.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "collision/collision_world.hpp"

namespace sketchmimic {

struct ClearanceReport {
  bool checked = false;          ///< A collision world with pairs was given.
  double margin = 0.0;
  double min_distance = std::numeric_limits<double>::infinity();  ///< Signed (m); negative: penetration depth.
  int min_sample = -1;           ///< Sample index of the minimum.
  double min_time = 0.0;         ///< Its time (s), when times were given.
  std::string min_pair;          ///< "link2 / floor": the pair nearest its margin.
  double min_pair_margin = 0.0;  ///< That pair's margin (an obstacle may have its own; else `margin`).
  std::vector<int> violations;   ///< Samples where some pair is closer than the margin (minus tolerance).
  int samples = 0;
  long distance_queries = 0;     ///< Exact pair distances computed.

  /// Every sample kept the margin (within tolerance).
  bool clear() const { return violations.empty(); }
};

/// Metres a pair's measured distance can change beyond how far its links
/// moved: GJK's distances between hulls carry errors of ~0.1 mm (seen on the
/// G1's wrist links), so distance bounds carried from one configuration to
/// the next allow for this much more.
inline constexpr double kDistanceBoundSlack = 1e-3;

/// The closest pair at each configuration.
struct ClosestAlong {
  std::vector<double> distance;  ///< Signed (m); +inf where nothing is checked.
  std::vector<int> pair;         ///< CollisionWorld pair index; -1 where none.
};
/// Exact at every sample; a pair is skipped at a sample only where its bound
/// proves it farther than the closest pair found there.
ClosestAlong ClosestPairAlong(const RobotModel& model, const CollisionWorld& world, const std::vector<Eigen::VectorXd>& q);

/// Per object of the world, per dof j: a bound on how far any point of the
/// object moves per unit of |dq_j| (its reach from joint j; 0 for obstacles).
std::vector<Eigen::VectorXd> ObjectReaches(const RobotModel& model, const CollisionWorld& world);
/// Per pair of the world: the sum of its two objects' reaches, so that
/// reach . |dq| bounds how much its distance can change.
std::vector<Eigen::VectorXd> PairReaches(const RobotModel& model, const CollisionWorld& world);

/// How far each pair's objects can have moved between two configurations:
/// reach[o] . |dq| per object (ObjectReaches; one matrix-vector product over
/// the objects), then per pair the sum of its two objects'. The same bound as
/// PairReaches(p) . |dq|, at a tenth of the work on the G1 (412 pairs of 40
/// objects, 29 dofs).
class MotionBound {
 public:
  MotionBound(const RobotModel& model, const CollisionWorld& world);
  /// Per object: how far it can have moved (m) for |dq| (moved: objects).
  void Objects(const Eigen::VectorXd& abs_dq, Eigen::VectorXd& moved) const { moved.noalias() = reach_ * abs_dq; }
  /// Pair p's bound from Objects' result.
  double Pair(int p, const Eigen::VectorXd& moved) const {
    return moved[pairs_[static_cast<size_t>(p)].first] + moved[pairs_[static_cast<size_t>(p)].second];
  }
  /// Distance lower bounds carried from `from` to `to`: each pair may have
  /// come closer by as much as its objects can have moved. `moved` is the
  /// caller's scratch (one per thread).
  void Lower(const Eigen::VectorXd& from, const Eigen::VectorXd& to, std::vector<double>& lower,
             Eigen::VectorXd& moved) const {
    Objects((to - from).cwiseAbs(), moved);
    for (size_t p = 0; p < lower.size(); ++p) lower[p] -= Pair(static_cast<int>(p), moved);
  }

 private:
  Eigen::MatrixXd reach_;  // objects x dofs
  std::vector<std::pair<int, int>> pairs_;
};

/// Checks `q` (one configuration per sample) against the world: tolerance is
/// how far below the margin still counts as keeping it. `times` may be empty.
ClearanceReport CheckClearance(const RobotModel& model, const CollisionWorld& world,
                               const std::vector<Eigen::VectorXd>& q, const std::vector<double>& times,
                               double tolerance = 1e-4);

}  // namespace sketchmimic
