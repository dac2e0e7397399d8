// One problem through every solver behind the round interface
// (timing/solvers/round_solver.hpp): the piecewise-linear rounds by
// reachability and by Ipopt, the smooth (jerk-limited) rounds by the interior
// point (from coarser grids and from its own start) and by Ipopt. Each family's
// solvers agree on the optimum (reachability's greedy profile within 1 % of
// it); a point added through constraints() is in the next round's problem,
// and a warm or reset round gives the optimum back.
#include "timing/solvers/round_solver.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "solve/sketch_solver.hpp"
#include "support/examples.hpp"
#include "support/test_support.hpp"
#include "timing/solvers/piecewise_rounds.hpp"
#include "timing/solvers/smooth_rounds.hpp"

namespace sketchmimic {
namespace {

constexpr int kSegments = 160;

struct Problem {
  std::shared_ptr<const RobotModel> model;
  JointPath path;
  std::unique_ptr<PiecewiseRows> rows;
  std::unique_ptr<Reachability> reach;
  SketchTiming timing;  // none: beta = 0
};

Problem MakeProblem(const testing::Example& ex = testing::Planar4Loops()) {
  Problem p;
  p.model = ex.model;
  GeometricOptions options;
  options.control_points = 16;
  auto fitted = FitPath(*p.model, ex.targets, *ex.param, options);
  EXPECT_TRUE(fitted.ok()) << fitted.status().message();
  if (!fitted.ok()) return p;
  p.path = fitted->path;
  auto rows = PiecewiseRows::Create(p.model, p.path, kSegments, 0.0, true);
  EXPECT_TRUE(rows.ok()) << rows.status().message();
  if (!rows.ok()) return p;
  p.rows = std::make_unique<PiecewiseRows>(std::move(rows).value());
  p.reach = std::make_unique<Reachability>(*p.rows);
  return p;
}

std::unique_ptr<RoundSolver> Smooth(Problem& p, SmoothRounds::Choice choice) {
  auto terms = SmoothTerms::Create(p.model, p.path, kSegments, p.rows->t_ref(), true);
  EXPECT_TRUE(terms.ok()) << terms.status().message();
  if (!terms.ok()) return nullptr;
  return std::make_unique<SmoothRounds>(std::move(terms).value(), *p.rows, *p.reach, p.timing, choice);
}

double Duration(RoundSolver& solver, const std::string& name) {
  RoundSettings settings;
  auto round = solver.Solve(settings, {}, {});
  EXPECT_TRUE(round.ok()) << name << ": " << round.status().message();
  return round.ok() ? solver.Scaling(round->y).duration() : 0.0;
}

void ExpectTheSameOptimum(const testing::Example& ex) {
  Problem p = MakeProblem(ex);
  ASSERT_TRUE(p.reach);
  ASSERT_TRUE(p.model->has_jerk_limits()) << "planar4 needs jerk limits for the smooth rounds to hold";
  PiecewiseRounds reachability(*p.rows, *p.reach, p.timing, TimeOptimalSolver::kReachability,
                               TemporalSolver::kBarrier);
  PiecewiseRounds ipopt(*p.rows, *p.reach, p.timing, TimeOptimalSolver::kIpopt, TemporalSolver::kIpopt);
  // Reachability's forward pass takes every node as fast as the previous one
  // and the controllable sets allow. That is the optimum only where the rows
  // have the lattice property (the largest of two feasible profiles is
  // feasible); a row inside a segment bounds both of its nodes' speeds from
  // above at once ((1 - lambda) y_prev + lambda y_next <= 1: (1, 0) and
  // (0, 1) hold, (1, 1) does not), so the greedy profile can be slower than
  // the optimum that Ipopt finds: 0.60 % on planar4, 0.056 % on the TX90L.
  const double greedy = Duration(reachability, "reachability");
  const double fastest = Duration(ipopt, "Ipopt");
  EXPECT_LE(fastest, greedy * (1.0 + 1e-6));
  EXPECT_LE(greedy, fastest * 1.01);

  SmoothRounds::Choice coarse, own, by_ipopt;
  own.coarse_start = false;
  by_ipopt.ipopt_time_optimal = true;
  auto from_coarse = Smooth(p, coarse), from_own = Smooth(p, own), smooth_ipopt = Smooth(p, by_ipopt);
  ASSERT_TRUE(from_coarse && from_own && smooth_ipopt);
  const double jerk_limited = Duration(*from_coarse, "interior point from coarser grids");
  EXPECT_NEAR(Duration(*from_own, "interior point"), jerk_limited, 1e-3 * jerk_limited);
  EXPECT_NEAR(Duration(*smooth_ipopt, "smooth Ipopt"), jerk_limited, 1e-3 * jerk_limited);
  // Jerk limits and continuous acceleration only slow the robot down.
  EXPECT_GT(jerk_limited, fastest);
}

TEST(RoundSolvers, EverySolverOfADiscretizationFindsTheSameOptimumOnPlanar4) {
  ExpectTheSameOptimum(testing::Planar4Loops());
}

TEST(RoundSolvers, EverySolverOfADiscretizationFindsTheSameOptimumOnTheTx90l) {
  ExpectTheSameOptimum(testing::Tx90lHello());
}

TEST(RoundSolvers, APointAddedThroughTheInterfaceIsInTheNextRound) {
  Problem p = MakeProblem();
  ASSERT_TRUE(p.reach);
  std::vector<std::unique_ptr<RoundSolver>> solvers;
  solvers.push_back(std::make_unique<PiecewiseRounds>(*p.rows, *p.reach, p.timing, TimeOptimalSolver::kReachability,
                                                      TemporalSolver::kBarrier));
  solvers.push_back(Smooth(p, SmoothRounds::Choice{}));
  RobotData data(*p.model);
  for (size_t i = 0; i < solvers.size(); ++i) {
    ASSERT_TRUE(solvers[i]);
    RoundSolver& solver = *solvers[i];
    const double before = Duration(solver, "solver " + std::to_string(i));
    PathConstraints& constraints = solver.constraints();
    const int points = constraints.num_points(), rows = solver.num_constraints();
    ASSERT_TRUE(constraints.AddPoint(kSegments / 3, 0.37, data).ok());
    EXPECT_EQ(constraints.num_points(), points + 1) << "solver " << i;
    EXPECT_GT(solver.num_constraints(), rows) << "solver " << i << ": the new point brings its limits";
    ASSERT_TRUE(constraints.AddPoint(kSegments / 3, 0.37, data).ok());
    EXPECT_EQ(constraints.num_points(), points + 1) << "solver " << i << ": a point is added once";
    // One more point can only slow the optimum down, and by very little here.
    const double warm = Duration(solver, "solver " + std::to_string(i) + ", warm");
    EXPECT_GE(warm, before * (1.0 - 1e-4)) << "solver " << i;
    EXPECT_LT(warm, before * 1.01) << "solver " << i;
    solver.ResetWarmStart();
    EXPECT_NEAR(Duration(solver, "solver " + std::to_string(i) + ", reset"), warm, 1e-3 * warm) << "solver " << i;
  }
}

}  // namespace
}  // namespace sketchmimic
