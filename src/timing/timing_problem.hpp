// What every stage-2 strategy shares: the sketch's timing along the path,
// and how a solve ended.
#pragma once

#include <vector>

namespace sketchmimic {

/// Sketch timing along the path's parameter: normalized times t_x(s_i) / T_f
/// at the nodes and the sketch's speed there (for the initial guess).
struct SketchTiming {
  double duration = 0.0;             ///< T_f of the sketch (s); 0 when there is no sketch.
  std::vector<double> normalized;    ///< t_x(s_i) / T_f at i = 0..K (empty: no temporal term).
  std::vector<double> initial_speed; ///< sd guess 1 / t_x'(s_i) at the nodes (empty: uniform).
};

/// How the last solve of a time scaling ended (failures are error statuses).
enum class TimingStatus {
  kTimeOptimal,   ///< beta = 0 by reachability: the exact optimum of the discretized problem.
  kConverged,     ///< An iterative solver (barrier, or Ipopt at its tolerance) converged.
  kNotConverged,  ///< It stopped at its iteration limit; the profile is feasible but may not be optimal.
};
const char* TimingStatusName(TimingStatus status);

}  // namespace sketchmimic
