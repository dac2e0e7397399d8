// SolveNlp through the Ipopt plug-in (optim/ipopt_plugin.cpp, loaded on the
// first solve).
#include "core/plugin.hpp"
#include "optim/nlp.hpp"

namespace sketchmimic {

const char* NlpStatusName(NlpStatus status) {
  switch (status) {
    case NlpStatus::kSolved: return "solved";
    case NlpStatus::kAcceptable: return "acceptable";
    case NlpStatus::kIterationLimit: return "iteration_limit";
    case NlpStatus::kInfeasible: return "infeasible";
    case NlpStatus::kCancelled: return "cancelled";
    case NlpStatus::kNumericalFailure: return "numerical_failure";
  }
  return "unknown";
}

NlpResult SolveNlp(NlpProblem& problem, const NlpOptions& options, const NlpPoint* start, SolveStage stage,
                   const ProgressCallback& progress, const StopToken& stop) {
  using Solve = void(NlpProblem&, const NlpOptions&, const NlpPoint*, SolveStage, const ProgressCallback&,
                     const StopToken&, NlpResult&) noexcept;
  static const Expected<Solve*> solve = PluginFunction<Solve>("ipopt", "sketchmimic_ipopt_solve");
  NlpResult result;
  if (!solve.ok()) {
    result.status = NlpStatus::kNumericalFailure;
    result.message = solve.status().message();
    result.point.x = Eigen::VectorXd::Zero(problem.num_variables());
    return result;
  }
  (**solve)(problem, options, start, stage, progress, stop, result);
  return result;
}

}  // namespace sketchmimic
