// The reachable workspace of one point on a robot, as the editor shows it
// while a stroke is drawn: sampled configurations within the joint limits
// give, for each direction from the point's first moving joint (the
// centre), the farthest the point gets. The shell is star-shaped about the
// centre (holes and inner limits are not modelled): a point farther out than
// the shell along its direction is out of reach for certain, one inside may
// still be (e.g. too close to the base).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "robot/kinematics.hpp"
#include "robot/robot_model.hpp"

namespace sketchmimic {

class ReachShell {
 public:
  /// `samples` configurations (uniform within the limits, some joints at a
  /// limit or at 0 to reach the extremes), seeded for repeatable shells.
  static ReachShell Sample(const RobotModel& model, const RobotPoint& point, int samples = 20000, uint32_t seed = 1);

  const Eigen::Vector3d& centre() const { return centre_; }
  /// The largest sampled distance from the centre (the shell's extent).
  double max_radius() const { return max_radius_; }
  /// The shell's radius along a direction (the largest of its direction bin
  /// and the neighbouring bins; 0 where no sample went).
  double RadiusAlong(const Eigen::Vector3d& direction) const;
  /// Within the shell, with `tolerance` metres to spare.
  bool Contains(const Eigen::Vector3d& p, double tolerance = 0.01) const;
  /// The outer boundary of the shell's cut by a plane, as a closed loop of
  /// `n` points around the centre's projection (fewer where the plane
  /// misses the shell along a direction; empty if it misses it entirely).
  std::vector<Eigen::Vector3d> PlaneCut(const Eigen::Vector3d& plane_point, const Eigen::Vector3d& normal,
                                        int n = 180) const;

 private:
  static constexpr int kAzimuth = 72, kHeight = 36;  // 5 degrees; equal-area bins in z = sin(elevation)
  int Bin(const Eigen::Vector3d& unit, int* a, int* h) const;
  Eigen::Vector3d centre_ = Eigen::Vector3d::Zero();
  double max_radius_ = 0.0;
  std::vector<double> radius_ = std::vector<double>(kAzimuth * kHeight, 0.0);
};

}  // namespace sketchmimic
