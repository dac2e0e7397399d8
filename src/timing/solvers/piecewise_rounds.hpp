// Rounds of the paper's piecewise-linear time scaling on the rows of
// constraints/piecewise_rows.hpp, by each strategy:
//  * beta = 0: reachability (greedy: within 1 % of the optimum, see reachability.hpp);
//  * beta > 0: the banded barrier method (optim/barrier_solver.hpp);
//  * either weights: Ipopt in the paper's variables (the cross-check).
// A round returns the scaled squared speeds y at nodes 1..K-1 and updates the
// warm start that the next round (after refinement) or re-tune starts from.
#pragma once

#include <Eigen/Core>
#include <string>

#include "core/progress.hpp"
#include "core/status.hpp"
#include "optim/nlp.hpp"
#include "timing/constraints/piecewise_rows.hpp"
#include "timing/solvers/reachability.hpp"
#include "timing/solvers/round_solver.hpp"
#include "timing/timing_problem.hpp"

namespace sketchmimic {

/// What a solve leaves for the next one to start from.
struct TimingWarmStart {
  bool valid = false;         ///< A previous solution is held.
  bool ipopt_temporal = false;///< It came from Ipopt with beta > 0 (point.x holds the node times too).
  NlpPoint point;             ///< x: scaled speeds v = sqrt(y) at nodes 1..K-1 (then times); Ipopt's duals.
  Eigen::VectorXd barrier_z;  ///< The barrier method's multipliers ...
  size_t barrier_rows = 0;    ///< ... over this many rows.
};

Expected<TimingRound> SolveTimeOptimalRound(const PiecewiseRows& rows, Reachability& reach,
                                            const RoundSettings& settings, TimingWarmStart& warm,
                                            const ProgressCallback& progress, const StopToken& stop);

Expected<TimingRound> SolveBarrierRound(const PiecewiseRows& rows, Reachability& reach, const SketchTiming& timing,
                                        const RoundSettings& settings, TimingWarmStart& warm,
                                        const ProgressCallback& progress, const StopToken& stop);

Expected<TimingRound> SolveIpoptRound(const PiecewiseRows& rows, Reachability& reach, const SketchTiming& timing,
                                      const RoundSettings& settings, TimingWarmStart& warm,
                                      const ProgressCallback& progress, const StopToken& stop);

/// The paper's initial guess (the sketch's own speed, sd_i = 1 / t_x'(s_i)),
/// slowed uniformly if the robot cannot keep the sketch's tempo, then pulled
/// into the feasible set by a forward pass.
Eigen::VectorXd SketchTimingGuess(const PiecewiseRows& rows, Reachability& reach, const SketchTiming& timing);

/// The rounds on `rows` (which, with `reach` over them and `timing`, must
/// outlive it), each by the strategy its weights and the options pick.
class PiecewiseRounds : public RoundSolver {
 public:
  PiecewiseRounds(PiecewiseRows& rows, Reachability& reach, const SketchTiming& timing,
                  TimeOptimalSolver time_optimal, TemporalSolver temporal)
      : rows_(rows), reach_(reach), timing_(timing), time_optimal_(time_optimal), temporal_(temporal) {}

  Expected<TimingRound> Solve(const RoundSettings& settings, const ProgressCallback& progress,
                              const StopToken& stop) override;
  PathConstraints& constraints() override { return rows_; }
  int num_constraints() const override { return static_cast<int>(rows_.rows().size()); }
  TimeScaling Scaling(const Eigen::VectorXd& y) const override { return ScalingFromScaledSpeeds(y, rows_.t_ref()); }
  void ResetWarmStart() override { warm_.valid = false; }

 private:
  PiecewiseRows& rows_;
  Reachability& reach_;
  const SketchTiming& timing_;
  TimeOptimalSolver time_optimal_;
  TemporalSolver temporal_;
  TimingWarmStart warm_;
};

}  // namespace sketchmimic
