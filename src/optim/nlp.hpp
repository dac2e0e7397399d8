// A nonlinear program in Eigen-only terms, and the solver front end.
// Only solve/ipopt_solver.cpp sees Ipopt; problems implement NlpProblem.
//
//   min f(x)  s.t.  x_lower <= x <= x_upper,  g_lower <= g(x) <= g_upper
//
// Sparse matrices are given as (row, col) structure once and values per call;
// the Hessian of the Lagrangian is the lower triangle of
//   obj_factor * d2f + sum_i lambda_i d2g_i.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/progress.hpp"
#include "core/status.hpp"

namespace sketchmimic {

using ConstVec = Eigen::Ref<const Eigen::VectorXd>;
using Vec = Eigen::Ref<Eigen::VectorXd>;

class NlpProblem {
 public:
  virtual ~NlpProblem() = default;
  virtual int num_variables() const = 0;
  virtual int num_constraints() const = 0;
  virtual void Bounds(Vec x_lower, Vec x_upper, Vec g_lower, Vec g_upper) const = 0;
  virtual void InitialPoint(Vec x) const = 0;
  /// Each evaluation returns false if the point cannot be evaluated (NaN...).
  virtual bool Objective(ConstVec x, double& f) = 0;
  virtual bool Gradient(ConstVec x, Vec gradient) = 0;
  virtual bool Constraints(ConstVec x, Vec g) { return true; }
  virtual void JacobianStructure(std::vector<int>& rows, std::vector<int>& cols) const {}
  virtual bool JacobianValues(ConstVec x, Vec values) { return true; }
  /// Whether HessianStructure/HessianValues are provided (else L-BFGS).
  virtual bool HasHessian() const { return false; }
  virtual void HessianStructure(std::vector<int>& rows, std::vector<int>& cols) const {}
  virtual bool HessianValues(ConstVec x, double obj_factor, ConstVec lambda, Vec values) { return false; }
};

enum class NlpStatus {
  kSolved,            ///< Converged to the requested tolerance.
  kAcceptable,        ///< Converged to the acceptable (looser) tolerance.
  kIterationLimit,    ///< Stopped at the iteration or time limit.
  kInfeasible,        ///< The solver found the constraints infeasible.
  kCancelled,         ///< The stop token was set.
  kNumericalFailure,  ///< Evaluation errors, restoration failure, other solver errors.
};

const char* NlpStatusName(NlpStatus status);

struct NlpOptions {
  int max_iterations = 300;
  double tolerance = 1e-8;
  double acceptable_tolerance = 1e-6;
  double constraint_tolerance = 1e-8;   ///< Absolute constraint violation accepted.
  double max_seconds = 60.0;
  bool use_exact_hessian = true;        ///< Use HessianValues if the problem has them; else L-BFGS.
  bool warm_start = false;              ///< Start from the given primal and dual values.
  double mu_init = 0.1;                 ///< Initial barrier parameter (small for warm starts).
  std::string mu_strategy = "monotone"; ///< "monotone" or "adaptive".
  int print_level = 0;
};

/// Primal and dual values; also the warm start for a re-solve.
struct NlpPoint {
  Eigen::VectorXd x, z_lower, z_upper, lambda;
  bool has_duals() const { return z_lower.size() > 0; }
};

struct NlpResult {
  NlpStatus status = NlpStatus::kNumericalFailure;
  NlpPoint point;
  double objective = 0.0;
  double infeasibility = 0.0;  ///< Largest constraint violation at the solution.
  int iterations = 0;
  double solve_ms = 0.0;
  std::string message;         ///< Solver's own words for failures.
};

/// Solves with Ipopt. `stage` labels the progress reports; the stop token is
/// checked every iteration. `start` (optional) overrides InitialPoint; with
/// options.warm_start its duals are used too.
NlpResult SolveNlp(NlpProblem& problem, const NlpOptions& options, const NlpPoint* start, SolveStage stage,
                   const ProgressCallback& progress, const StopToken& stop);

}  // namespace sketchmimic
