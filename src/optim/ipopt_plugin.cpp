// The Ipopt plug-in (libsketchmimic_ipopt.so): the only code that sees Ipopt.
// An NlpProblem solved through Ipopt's TNLP interface; optim/ipopt_solver.cpp
// loads it on first use.
#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <exception>

#include "core/plugin.hpp"
#include "optim/nlp.hpp"

namespace sketchmimic {

namespace {

using Ipopt::Index;
using Ipopt::Number;
using MapC = Eigen::Map<const Eigen::VectorXd>;
using Map = Eigen::Map<Eigen::VectorXd>;

class TnlpAdapter : public Ipopt::TNLP {
 public:
  TnlpAdapter(NlpProblem& problem, const NlpOptions& options, const NlpPoint* start, SolveStage stage,
              const ProgressCallback& progress, const StopToken& stop)
      : problem_(problem), options_(options), start_(start), stage_(stage), progress_(progress), stop_(stop) {
    problem_.JacobianStructure(jac_rows_, jac_cols_);
    if (options_.use_exact_hessian && problem_.HasHessian()) problem_.HessianStructure(hess_rows_, hess_cols_);
  }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag, IndexStyleEnum& index_style) override {
    n = problem_.num_variables();
    m = problem_.num_constraints();
    nnz_jac_g = static_cast<Index>(jac_rows_.size());
    nnz_h_lag = static_cast<Index>(hess_rows_.size());
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l, Number* g_u) override {
    Eigen::VectorXd xl(n), xu(n), gl(m), gu(m);
    problem_.Bounds(xl, xu, gl, gu);
    const auto clip = [](double v) { return std::isinf(v) ? (v > 0 ? 2e19 : -2e19) : v; };
    for (Index i = 0; i < n; ++i) {
      x_l[i] = clip(xl[i]);
      x_u[i] = clip(xu[i]);
    }
    for (Index i = 0; i < m; ++i) {
      g_l[i] = clip(gl[i]);
      g_u[i] = clip(gu[i]);
    }
    return true;
  }

  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number* z_L, Number* z_U, Index m,
                          bool init_lambda, Number* lambda) override {
    if (init_x) {
      if (start_ && start_->x.size() == n) {
        Map(x, n) = start_->x;
      } else {
        Eigen::VectorXd x0(n);
        problem_.InitialPoint(x0);
        Map(x, n) = x0;
      }
    }
    const bool duals = start_ && start_->has_duals() && start_->z_lower.size() == n && start_->lambda.size() == m;
    if (init_z) {
      if (!duals) return false;
      Map(z_L, n) = start_->z_lower;
      Map(z_U, n) = start_->z_upper;
    }
    if (init_lambda) {
      if (!duals) return false;
      Map(lambda, m) = start_->lambda;
    }
    return true;
  }

  bool eval_f(Index n, const Number* x, bool, Number& obj_value) override {
    return problem_.Objective(MapC(x, n), obj_value) && std::isfinite(obj_value);
  }
  bool eval_grad_f(Index n, const Number* x, bool, Number* grad_f) override {
    Map g(grad_f, n);
    return problem_.Gradient(MapC(x, n), g) && g.allFinite();
  }
  bool eval_g(Index n, const Number* x, bool, Index m, Number* g) override {
    if (m == 0) return true;
    Map gv(g, m);
    return problem_.Constraints(MapC(x, n), gv) && gv.allFinite();
  }
  bool eval_jac_g(Index n, const Number* x, bool, Index m, Index nele_jac, Index* iRow, Index* jCol,
                  Number* values) override {
    if (!values) {
      for (Index k = 0; k < nele_jac; ++k) {
        iRow[k] = jac_rows_[k];
        jCol[k] = jac_cols_[k];
      }
      return true;
    }
    Map v(values, nele_jac);
    return problem_.JacobianValues(MapC(x, n), v) && v.allFinite();
  }
  bool eval_h(Index n, const Number* x, bool, Number obj_factor, Index m, const Number* lambda, bool, Index nele_hess,
              Index* iRow, Index* jCol, Number* values) override {
    if (!values) {
      for (Index k = 0; k < nele_hess; ++k) {
        iRow[k] = hess_rows_[k];
        jCol[k] = hess_cols_[k];
      }
      return true;
    }
    Map v(values, nele_hess);
    const Eigen::VectorXd lam = m > 0 ? Eigen::VectorXd(MapC(lambda, m)) : Eigen::VectorXd();
    return problem_.HessianValues(MapC(x, n), obj_factor, lam, v) && v.allFinite();
  }

  bool intermediate_callback(Ipopt::AlgorithmMode, Index iter, Number obj_value, Number inf_pr, Number, Number,
                             Number, Number, Number, Number, Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    iterations_ = iter;
    if (progress_) progress_(ProgressReport{stage_, static_cast<int>(iter), obj_value, inf_pr, {}});
    if (stop_.stop_requested()) {
      cancelled_ = true;
      return false;
    }
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn status, Index n, const Number* x, const Number* z_L, const Number* z_U,
                         Index m, const Number* g, const Number* lambda, Number obj_value, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    result.point.x = MapC(x, n);
    result.point.z_lower = MapC(z_L, n);
    result.point.z_upper = MapC(z_U, n);
    result.point.lambda = m > 0 ? Eigen::VectorXd(MapC(lambda, m)) : Eigen::VectorXd();
    result.objective = obj_value;
    double viol = 0.0;
    if (m > 0) {
      Eigen::VectorXd xl(n), xu(n), gl(m), gu(m);
      problem_.Bounds(xl, xu, gl, gu);
      for (Index i = 0; i < m; ++i) viol = std::max({viol, gl[i] - g[i], g[i] - gu[i]});
    }
    result.infeasibility = viol;
    solver_return = status;
  }

  NlpResult result;
  Ipopt::SolverReturn solver_return = Ipopt::INTERNAL_ERROR;
  int iterations_ = 0;
  bool cancelled_ = false;

 private:
  NlpProblem& problem_;
  const NlpOptions& options_;
  const NlpPoint* start_;
  SolveStage stage_;
  const ProgressCallback& progress_;
  const StopToken& stop_;
  std::vector<int> jac_rows_, jac_cols_, hess_rows_, hess_cols_;
};

}  // namespace

NlpResult Solve(NlpProblem& problem, const NlpOptions& options, const NlpPoint* start, SolveStage stage,
               const ProgressCallback& progress, const StopToken& stop) {
  const auto t0 = std::chrono::steady_clock::now();
  NlpResult result;
  if (stop.stop_requested()) {
    result.status = NlpStatus::kCancelled;
    return result;
  }
  Ipopt::SmartPtr<TnlpAdapter> adapter = new TnlpAdapter(problem, options, start, stage, progress, stop);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->RethrowNonIpoptException(false);
  Ipopt::OptionsList& o = *app->Options();
  // SKETCHMIMIC_IPOPT_PRINT=5 shows Ipopt's own iteration log (for debugging).
  const char* print_env = std::getenv("SKETCHMIMIC_IPOPT_PRINT");
  o.SetIntegerValue("print_level", print_env ? std::atoi(print_env) : options.print_level);
  o.SetStringValue("sb", "yes");
  o.SetIntegerValue("max_iter", options.max_iterations);
  o.SetNumericValue("tol", options.tolerance);
  o.SetNumericValue("acceptable_tol", options.acceptable_tolerance);
  o.SetNumericValue("constr_viol_tol", options.constraint_tolerance);
  o.SetNumericValue("max_cpu_time", options.max_seconds);
  o.SetStringValue("mu_strategy", options.mu_strategy);
  o.SetNumericValue("mu_init", options.mu_init);
  if (!(options.use_exact_hessian && problem.HasHessian())) {
    o.SetStringValue("hessian_approximation", "limited-memory");
  }
  if (options.warm_start && start && start->has_duals()) {
    o.SetStringValue("warm_start_init_point", "yes");
    o.SetNumericValue("warm_start_bound_push", 1e-9);
    o.SetNumericValue("warm_start_bound_frac", 1e-9);
    o.SetNumericValue("warm_start_slack_bound_frac", 1e-9);
    o.SetNumericValue("warm_start_slack_bound_push", 1e-9);
    o.SetNumericValue("warm_start_mult_bound_push", 1e-9);
  }
  if (app->Initialize() != Ipopt::Solve_Succeeded) {
    result.message = "Ipopt could not be initialized";
    return result;
  }
  const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(adapter);
  result = adapter->result;
  result.iterations = adapter->iterations_;
  result.solve_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  switch (status) {
    case Ipopt::Solve_Succeeded: result.status = NlpStatus::kSolved; break;
    case Ipopt::Solved_To_Acceptable_Level: result.status = NlpStatus::kAcceptable; break;
    case Ipopt::Maximum_Iterations_Exceeded:
    case Ipopt::Maximum_CpuTime_Exceeded: result.status = NlpStatus::kIterationLimit; break;
    case Ipopt::Infeasible_Problem_Detected: result.status = NlpStatus::kInfeasible; break;
    case Ipopt::User_Requested_Stop:
      result.status = adapter->cancelled_ ? NlpStatus::kCancelled : NlpStatus::kNumericalFailure;
      break;
    default:
      result.status = NlpStatus::kNumericalFailure;
      result.message = "Ipopt status " + std::to_string(static_cast<int>(status));
      break;
  }
  if (result.point.x.size() == 0) result.point.x = Eigen::VectorXd::Zero(problem.num_variables());
  return result;
}

}  // namespace sketchmimic

SKETCHMIMIC_PLUGIN_EXPORT void sketchmimic_ipopt_solve(sketchmimic::NlpProblem& problem,
                                                       const sketchmimic::NlpOptions& options,
                                                       const sketchmimic::NlpPoint* start, sketchmimic::SolveStage stage,
                                                       const sketchmimic::ProgressCallback& progress,
                                                       const sketchmimic::StopToken& stop,
                                                       sketchmimic::NlpResult& out) noexcept {
  try {
    out = sketchmimic::Solve(problem, options, start, stage, progress, stop);
  } catch (const std::exception& e) {
    out = sketchmimic::NlpResult();
    out.status = sketchmimic::NlpStatus::kNumericalFailure;
    out.message = std::string("Ipopt threw: ") + e.what();
  }
}
