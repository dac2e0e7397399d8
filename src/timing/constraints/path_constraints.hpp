// What both discretizations of stage 2's limits share: the piecewise-linear
// rows on the nodes' squared speeds (constraints/piecewise_rows.hpp) and the
// terms on the smooth profile's parameters (constraints/smooth_terms.hpp).
// Both place constraint points (segment m = 1..K, position lambda in it) on
// the same uniform grid of the path's parameter, take the path's derivatives
// and torque coefficients there, and scale speeds by the same time unit; the
// refinement of the dense check adds points to either the same way.
#pragma once

#include <Eigen/Core>
#include <map>
#include <memory>
#include <utility>
#include <vector>

#include "core/status.hpp"
#include "robot/robot_data.hpp"
#include "robot/robot_model.hpp"
#include "spline/bspline.hpp"

namespace sketchmimic {

/// A node-sampled speed cap (tempo "sketch": K + 1 values of x = sd^2) at
/// u = s / ds in [0, K], linear between nodes; infinity when empty.
double SpeedCapAt(const std::vector<double>& cap, double u);

class PathConstraints {
 public:
  int segments() const { return k_; }
  double ds() const { return h_; }
  /// The time unit of the scaled variables (y = x t_ref^2), in s.
  double t_ref() const { return t_ref_; }
  /// Constraint points placed so far.
  int num_points() const { return static_cast<int>(point_keys_.size()); }
  const std::shared_ptr<const RobotModel>& model() const { return model_; }
  const JointPath& path() const { return path_; }
  bool torque() const { return torque_; }
  const std::vector<double>& speed_cap() const { return speed_cap_; }
  /// Adds every limit at (segment 1..K, lambda in [0, 1]) once.
  virtual Status AddPoint(int segment, double lambda, RobotData& data) = 0;

 protected:
  PathConstraints() = default;
  PathConstraints(const PathConstraints&) = default;
  PathConstraints(PathConstraints&&) = default;
  PathConstraints& operator=(const PathConstraints&) = default;
  PathConstraints& operator=(PathConstraints&&) = default;
  virtual ~PathConstraints() = default;

  /// The path's derivatives at a constraint point, and its torque
  /// coefficients tau = a sdd + b sd^2 + c (eq. 7; zero without torque limits);
  /// for a standing robot with balance on, its balance rows (robot/stance.hpp's
  /// BalanceRows of the contact wrench) row = ba sdd + bb sd^2 + bc <= 0, the
  /// same way (empty otherwise).
  struct PathPoint {
    int segment = 1;
    double lambda = 0.0;
    Eigen::VectorXd q, dq, ddq, dddq, a, b, c;
    Eigen::VectorXd ba, bb, bc;
  };
  /// Stage 2 holds the stance's balance rows (torques limited, the robot
  /// standing, balance not turned off).
  bool balance() const;

  /// Sets the grid, the path and the time unit; kInternal if the speed cap
  /// has not one value per node.
  Status Init(std::shared_ptr<const RobotModel> model, const JointPath& path, int segments, double t_ref,
              bool torque, std::vector<double> speed_cap);
  /// The path parameter of (segment, lambda), at most 1.
  double ParamOf(int segment, double lambda) const { return std::min(1.0, (segment - 1 + lambda) * h_); }
  /// q, q', q'' (and q''' when `third`) at the point, and with `data` the
  /// torque coefficients (PathDynamics) when torques are limited.
  Status EvaluatePoint(PathPoint& p, bool third, RobotData* data) const;
  /// The key of a point in point_keys_.
  static std::pair<int, long> PointKey(int segment, double lambda);
  /// kInfeasible: the joint cannot hold the path at s even at rest.
  Status CannotHoldAtRest(int joint, double s, const char* what) const;
  /// kInfeasible: balance row `row` fails at s even at rest (the centre of
  /// mass outside the shrunk support polygon, or friction).
  Status CannotStandAtRest(int row, double s) const;

  std::shared_ptr<const RobotModel> model_;
  JointPath path_;
  int k_ = 0;
  double h_ = 0.0;       ///< ds = 1 / K.
  double t_ref_ = 1.0;   ///< y = x t_ref^2.
  bool torque_ = false;
  std::vector<double> speed_cap_;  ///< x (1/s^2) at the nodes (tempo "sketch"); empty: none.
  /// The points placed, each with a flag of the discretization's own meaning.
  std::map<std::pair<int, long>, bool> point_keys_;
};

}  // namespace sketchmimic
