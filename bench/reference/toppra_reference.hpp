// An independent time-optimal path parameterization for tests: TOPP-RA's
// reachability analysis (Pham & Pham 2018) on its own grid, with constraints
// only at the grid points, 2-variable LPs solved by vertex enumeration.
// Shares no code with src/timing/.
#pragma once

#include "robot/robot_model.hpp"
#include "spline/bspline.hpp"

namespace sketchmimic::testing {

struct ToppraResult {
  bool feasible = false;
  double duration = 0.0;
  std::vector<double> x;  ///< Squared path speed at the grid points.
};

ToppraResult ToppraTimeOptimal(const RobotModel& model, const JointPath& path, int grid_points, bool torque);

}  // namespace sketchmimic::testing
