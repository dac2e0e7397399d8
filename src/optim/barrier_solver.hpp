// A structure-exploiting primal-dual interior-point method for the
// temporal-mimicking time scaling (beta > 0), beside Ipopt.
//
// Variables y_i (scaled squared path speed at nodes 1..K-1; y_0 = y_K = 0),
// linear rows l_r <= c_prev y_{i-1} + c_next y_i <= u_r that couple only
// neighbouring nodes, bounds 0 <= y_i <= U_i, and the objective
//   F(y) = b sum_{i<K} h (tau_i - c_i tau_K)^2 + g tau_K,
//   tau_i = sum_{j<=i} 2h / (sqrt(y_{j-1}) + sqrt(y_j)).
// F depends on y only through the node times tau = L delta(y) (L: prefix
// sums), and (L^T D L)^-1 = Dif D^-1 Dif^T is tridiagonal, so each Newton
// system reduces to a banded one (bandwidth 2) plus a rank-2 Woodbury
// correction for the tau_K coupling: O(K) per iteration.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/progress.hpp"

namespace sketchmimic {

struct BarrierRow {
  int prev = -1, next = -1;  ///< Variable indices (-1: that node is fixed at rest).
  double c_prev = 0.0, c_next = 0.0;
  double lower = 0.0, upper = 0.0;  ///< May be infinite on one side.
};

struct BarrierProblem {
  int k = 0;                          ///< Segments; variables are y_1..y_{K-1}.
  double h = 0.0;                     ///< 1 / K.
  double beta = 0.0;                  ///< Weight b of the temporal term (> 0).
  double gamma = 0.0;                 ///< Weight g of tau_K (>= 0).
  std::vector<double> c;              ///< Normalized sketch times at nodes 0..K.
  std::vector<double> upper;          ///< U_i per variable (may be infinite).
  const std::vector<BarrierRow>* rows = nullptr;
};

/// Both barrier methods scale their barrier weights by the objective at the
/// start over this (stage 2's objectives on the bench strokes start near it,
/// where mu_initial and mu_final were tuned), so that the method behaves the
/// same at any scale of the objective.
inline constexpr double kBarrierObjectiveScale = 1e-3;

struct BarrierOptions {
  double mu_initial = 1e-3;   ///< Starting barrier parameter (small for warm starts), for an objective of kBarrierObjectiveScale.
  double mu_final = 1e-10;    ///< Complementarity at convergence, for an objective of kBarrierObjectiveScale.
  double objective_tolerance = 1e-4;  ///< Stop when F changes less than this (relative) 3 times running.
  int max_iterations = 300;
};

/// How a barrier solve ended.
enum class BarrierStatus {
  kNotStarted,     ///< y0 was not strictly feasible: nothing was done (y is y0).
  kConverged,      ///< Complementarity closed and the optimality conditions (or the objective) settled.
  kNotConverged,   ///< Stopped at the iteration limit or at a step it could not compute; y is the last iterate.
  kCancelled,      ///< The stop token was set.
};
const char* BarrierStatusName(BarrierStatus status);

struct BarrierResult {
  Eigen::VectorXd y;
  Eigen::VectorXd z;        ///< Multipliers at the solution (for a warm start).
  double objective = 0.0;
  int iterations = 0;
  BarrierStatus status = BarrierStatus::kNotStarted;
  /// y0 was strictly feasible, so y is an iterate of the method.
  bool started() const { return status != BarrierStatus::kNotStarted; }
};

/// Minimizes from a strictly feasible y0 (every row and bound strictly
/// satisfied). Progress is reported and the stop token checked every Newton step.
/// z0 (optional): multipliers from a previous solve of a problem with the
/// same rows (a warm start); otherwise they start centred at mu_initial.
BarrierResult SolveTemporalBarrier(const BarrierProblem& problem, const Eigen::VectorXd& y0,
                                   const BarrierOptions& options, const ProgressCallback& progress,
                                   const StopToken& stop, const Eigen::VectorXd* z0 = nullptr);

/// F(y) of the problem (for tests and cross-checks).
double TemporalObjective(const BarrierProblem& problem, const Eigen::VectorXd& y);

/// For tests: the gradient of F and the product of the Newton matrix
/// H + sum (z/c) a a^T (without constraint terms when z is empty) with the
/// direction it returns, so the banded/Woodbury solve can be checked against
/// a dense Hessian. Returns {grad, rhs, dy}.
struct NewtonCheck {
  Eigen::VectorXd grad, rhs, dy;
};
NewtonCheck NewtonDirectionForTesting(const BarrierProblem& problem, const Eigen::VectorXd& y, bool gauss_newton);

}  // namespace sketchmimic
