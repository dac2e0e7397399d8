// Rounds of the jerk-limited (smooth) time scaling on the terms of
// constraints/smooth_terms.hpp: the segment-structured interior-point method
// (optim/segment_barrier.hpp) for any weights, a cold one started from the
// same problem on coarser grids (solvers/coarse_start.hpp), or Ipopt on the
// same problem for beta = 0 (the cross-check).
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "core/progress.hpp"
#include "core/status.hpp"
#include "timing/constraints/smooth_terms.hpp"
#include "timing/solvers/piecewise_rounds.hpp"
#include "timing/solvers/round_solver.hpp"
#include "timing/timing_problem.hpp"

namespace sketchmimic {

/// What a jerk-limited solve leaves for the next one.
struct SmoothWarmStart {
  bool valid = false;
  Eigen::VectorXd v;  ///< Scaled free parameters of the profile.
  Eigen::VectorXd z;  ///< The interior-point method's multipliers (one per term when it ended).
};

/// A start for a first solve from a piecewise-linear profile (scaled squared
/// speeds at nodes 1..K-1 on the same grid and time unit): the smooth profile
/// through its segment midpoints (a round shrinks it until it holds every term).
Eigen::VectorXd SmoothStartFromNodes(const SmoothTerms& rows, const Eigen::VectorXd& node_y);

/// v scaled down (towards rest, where every term holds) until every term is
/// strictly positive, as little as it can. kInfeasible if even rest fails.
Expected<Eigen::VectorXd> ShrinkToInterior(const SmoothTerms& rows, Eigen::VectorXd v);

/// A round by the interior-point method; `cold_start` is used when `warm` is
/// not valid. Terms far from their limits are left inactive (rows.Activate)
/// until a solution comes near them: the result holds every term.
Expected<TimingRound> SolveSmoothRound(SmoothTerms& rows, const SketchTiming& timing,
                                       const RoundSettings& settings, const Eigen::VectorXd& cold_start,
                                       SmoothWarmStart& warm, const ProgressCallback& progress,
                                       const StopToken& stop);

/// The same round (beta = 0 only) by Ipopt with exact Hessians: the jerk
/// limits as the smooth constraints J / sqrt(x) -+ L(v) >= 0.
Expected<TimingRound> SolveSmoothIpoptRound(SmoothTerms& rows, const RoundSettings& settings,
                                            const Eigen::VectorXd& cold_start, SmoothWarmStart& warm,
                                            const ProgressCallback& progress, const StopToken& stop);

/// The rounds on `terms`. A cold round starts from the jerk-free optimum
/// (beta = 0) or the sketch's tempo (beta > 0) on `rows`, the piecewise-linear
/// rows of the same grid, made smooth; `rows`, `reach` over them and `timing`
/// must outlive it.
class SmoothRounds : public RoundSolver {
 public:
  struct Choice {
    bool ipopt_time_optimal = false;  ///< beta = 0 by Ipopt (the cross-check).
    bool ipopt_temporal = false;      ///< beta > 0 by Ipopt (refused: it solves beta = 0 only).
    bool coarse_start = true;         ///< A cold interior-point round starts from coarser grids.
  };
  SmoothRounds(SmoothTerms terms, const PiecewiseRows& rows, Reachability& reach, const SketchTiming& timing,
               Choice choice)
      : terms_(std::move(terms)), rows_(rows), reach_(reach), timing_(timing), choice_(choice) {}

  Expected<TimingRound> Solve(const RoundSettings& settings, const ProgressCallback& progress,
                              const StopToken& stop) override;
  PathConstraints& constraints() override { return terms_; }
  int num_constraints() const override { return terms_.num_terms(); }
  TimeScaling Scaling(const Eigen::VectorXd& y) const override { return TimeScaling(terms_.Profile(y)); }
  void ResetWarmStart() override { warm_ = SmoothWarmStart(); }

  /// The jerk-free optimum on the rows' grid (scaled squared speeds), once a round has run.
  const Eigen::VectorXd& fastest() const { return fastest_; }
  /// Whether the last round left a solution (and its multipliers).
  bool solved() const { return warm_.valid; }
  /// The multiplier-weighted derivative of the active terms in the path's
  /// control points at the last solution (SmoothTerms::WeightedTermPathGradient).
  Expected<Eigen::MatrixXd> WeightedTermPathGradient() { return terms_.WeightedTermPathGradient(warm_.v, warm_.z); }

 private:
  SmoothTerms terms_;
  const PiecewiseRows& rows_;
  Reachability& reach_;
  const SketchTiming& timing_;
  Choice choice_;
  SmoothWarmStart warm_;
  Eigen::VectorXd fastest_;  // the jerk-free optimum (the rows never change here: computed once)
};

}  // namespace sketchmimic
