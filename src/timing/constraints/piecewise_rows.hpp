// The limit rows of the time-scaling problem on a fixed path (paper eq. 8).
//
// Variables are the scaled squared path speeds y_i = sd_i^2 t_ref^2 at the
// nodes s_i = i/K, i = 1..K-1 (y_0 = y_K = 0: rest at both ends). Within a
// segment the squared speed is linear in s and the path acceleration constant,
// so at a constraint point (segment i, position lambda in it) every velocity,
// acceleration and torque limit is one linear row in (y_{i-1}, y_i):
//   qd^2   = q'^2 x                          (x = sd^2)
//   qdd    = q'' x + q' u,   u = (x_i - x_{i-1}) / (2 ds)
//   tau    = a u + b x + c   (a, b, c of eq. 7, from PathDynamics)
// Rows that cannot bind inside the nodes' velocity box are not stored.
#pragma once

#include <memory>
#include <vector>

#include "core/status.hpp"
#include "optim/barrier_solver.hpp"
#include "robot/robot_data.hpp"
#include "robot/robot_model.hpp"
#include "spline/bspline.hpp"
#include "timing/constraints/path_constraints.hpp"

namespace sketchmimic {

class PiecewiseRows : public PathConstraints {
 public:
  /// Rows at both ends and the middle of every one of K segments (velocity
  /// rows also at the quarter points). t_ref is the time unit of y: the
  /// sketch's duration, or 0 to derive one from the velocity limits.
  /// Fails (kInfeasible) where the robot cannot hold the path even at rest.
  /// `speed_cap` (tempo "sketch"): an upper bound on x = sd^2 (1/s^2) at the
  /// K + 1 nodes, linear in between, held like a velocity limit (empty: none).
  static Expected<PiecewiseRows> Create(std::shared_ptr<const RobotModel> model, const JointPath& path, int segments,
                                        double t_ref, bool torque, std::vector<double> speed_cap = {});

  /// Adds every limit row at (segment 1..K, lambda in [0, 1]) once.
  Status AddPoint(int segment, double lambda, RobotData& data) override;
  /// Adds the velocity-only row at (segment, lambda) unless the node box implies it.
  void AddVelocityRow(int segment, double lambda);

  /// Variable index of node 1..K-1, -1 for the nodes at rest.
  int VarOfNode(int node) const { return (node >= 1 && node <= k_ - 1) ? node - 1 : -1; }
  /// The rows: c_prev y_prev + c_next y_next in [lower, upper].
  const std::vector<BarrierRow>& rows() const { return rows_; }
  /// Velocity bound on y at nodes 0..K (inf where the path does not move).
  const std::vector<double>& node_upper() const { return node_upper_; }

 private:
  PiecewiseRows() = default;
  double VelocityBoundX(const Eigen::VectorXd& dq) const;
  /// VelocityBoundX and the speed cap at s.
  double SpeedBoundX(const Eigen::VectorXd& dq, double s) const;
  Status BuildRows(const PathPoint& p);
  Status Setup(RobotData& data);

  std::vector<double> node_upper_;
  std::vector<BarrierRow> rows_;
};

}  // namespace sketchmimic
