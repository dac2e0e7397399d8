// How a standing robot's contact wrench can be carried by its soles (issue
// 29): one set of sole forces that sums to the wrench, each inside its
// friction cone when the motion balances. It makes two checks exact that
// the total wrench alone leaves open:
//   - the moment about the floor's normal (the feet's yaw), which the ZMP
//     rows and the friction pyramid on the total force do not limit;
//   - the legs' torques, which carry the body to the floor: the root-held
//     inverse dynamics gives them for legs hanging in the air.
//
// The split (all sole points x_i on the floor, coordinates from O):
//   - normal shares lambda_i >= 0, sum 1, sum lambda_i x_i = p (the ZMP);
//   - each point's tangential force per unit of its normal force is the
//     total's, f_t / f_n, plus a rotation gamma perp(x_i - p) about the ZMP
//     that adds no net force (sum lambda_i (x_i - p) = 0) and supplies the
//     yaw the total's tangential force does not:
//       tau_res = m.n - p x f_t,   gamma = tau_res / (f_n sum lambda_i |x_i - p|^2)
//   - point i then holds when |f_t / f_n + gamma perp(x_i - p)| <= mu.
// These forces are one distribution that works, not the only one. Where
// their shear is what binds (and above 0.9 of the cones), the exact question is asked instead: the least
// friction r mu for which any forces at the points, each inside the
// inscribed 16-edge pyramid of its cone, sum to the wrench (non-negative
// least squares over the edge wrenches, bisected on r); the forces are then
// that fit's. The normal shares are least-norm (semi-smooth Newton on the
// KKT point lambda = max(0, X'y)), so the load spreads over the points
// rather than sitting on three of them; the points are the soles' floor
// projections (they are within 2 mm of it).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "robot/stance.hpp"

namespace sketchmimic {

/// One distribution of a contact wrench over the sole points.
struct ContactSplit {
  std::vector<double> share;           ///< lambda_i: each point's share of the normal force (sum 1).
  std::vector<Eigen::Vector3d> force;  ///< Each point's force on the robot (world).
  double zmp_gauge = 0.0;      ///< max_i e_i.p / d_i in the shrunk polygon (1 on its edge).
  double friction_use = 0.0;   ///< The friction the forces need, as a multiple of mu (1 on the cone).
  double yaw = 0.0;            ///< tau_res: the yaw moment the rotation supplies (N m).
  /// The balance ratio: max(zmp_gauge, friction_use); infinite when the
  /// force pulls or a loaded point cannot take the yaw.
  double ratio = 0.0;
};

/// The split of `wrench` (about O) over stance.points; returns its ratio.
/// When the ZMP lies outside the soles the shares are the nearest that
/// exist (the ratio is then above 1 from the gauge anyway).
double SplitContactWrench(const Stance& stance, const ContactWrench& wrench, ContactSplit& split);

/// The joint torques with the soles carrying `split`: tau -= J_i^T force_i
/// for every sole point i over the joints between the root and its link (the
/// legs), at the standing pose. `tau` is the root-held inverse dynamics'.
void AddSoleForces(const Stance& stance, const ContactSplit& split, Eigen::Ref<Eigen::VectorXd> tau);

}  // namespace sketchmimic
