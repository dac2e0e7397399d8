// The iterative decoupled baseline (paper eq. 10).
#include <chrono>
#include <cmath>

#include "baselines/baseline_setup.hpp"
#include "baselines/baselines.hpp"
#include "core/guard.hpp"

namespace sketchmimic {

namespace {

using baselines::Finish;
using baselines::MakeSetup;
using baselines::Ms;
using baselines::OuterOptions;
using baselines::Setup;

// Iterative decoupled (eq. 10).

class IterativeProblem : public NlpProblem {
 public:
  IterativeProblem(std::shared_ptr<const RobotModel> model, const Setup& setup, const BaselineOptions& options)
      : model_(std::move(model)), setup_(setup), options_(options), nq_(model_->nq()),
        ncp_(setup.basis.num_control_points()) {}

  int num_variables() const override { return ncp_ * nq_; }
  int num_constraints() const override { return 0; }
  void Bounds(Vec xl, Vec xu, Vec, Vec) const override {
    for (int a = 0; a < ncp_; ++a) {
      for (int j = 0; j < nq_; ++j) {
        xl[a * nq_ + j] = model_->limits()[j].lower;
        xu[a * nq_ + j] = model_->limits()[j].upper;
      }
    }
  }
  void InitialPoint(Vec z) const override { z = FlattenControlPoints(setup_.initial); }

  // min over the timing of beta f_t + gamma t_f for the path of z (NaN if it fails).
  double Inner(ConstVec z) {
    ++evaluations;
    TimingOptions o;
    o.segments = options_.segments;
    o.max_refinements = 0;
    o.uniform_slowdown = false;  // the inner optimum must be smooth in the path for finite differences
    o.objective_tolerance = 1e-10;
    o.torque_limits = options_.torque_limits;
    auto solver = TimingSolver::Create(model_, JointPath{setup_.basis, UnflattenControlPoints(z, ncp_, nq_)}, setup_.timing, o);
    if (!solver.ok()) return NAN;
    auto r = (*solver)->Solve(options_.beta, options_.gamma);
    if (!r.ok()) return NAN;
    return options_.beta * r->temporal_error + options_.gamma * r->scaling.duration();
  }

  double Outer(ConstVec z, Eigen::VectorXd* gradient) {
    auto e = EvaluatePathFit(*model_, setup_.targets, setup_.param,
                             JointPath{setup_.basis, UnflattenControlPoints(z, ncp_, nq_)}, 0.0,
                             std::max(100, 8 * ncp_), HessianMode::kGaussNewton);
    if (!e.ok()) return NAN;
    if (gradient) *gradient = e->gradient;
    return e->objective;
  }

  bool Objective(ConstVec z, double& f) override {
    const double inner = Inner(z);
    f = Outer(z, nullptr) + inner;
    return std::isfinite(f);
  }

  bool Gradient(ConstVec z, Vec g) override {
    Eigen::VectorXd outer;
    if (!std::isfinite(Outer(z, &outer))) return false;
    const double base = Inner(z);
    if (!std::isfinite(base)) return false;
    // Forward differences of the inner optimal value (each one a stage-2 solve).
    Eigen::VectorXd zp = z;
    for (int k = 0; k < z.size(); ++k) {
      const double h = 1e-6 * std::max(1.0, std::abs(z[k]));
      zp[k] = z[k] + h;
      double v = Inner(zp);
      if (!std::isfinite(v)) {
        zp[k] = z[k] - h;
        v = 2 * base - Inner(zp);
      }
      zp[k] = z[k];
      g[k] = outer[k] + (v - base) / h;
    }
    return g.allFinite();
  }

  int evaluations = 0;

 private:
  std::shared_ptr<const RobotModel> model_;
  const Setup& setup_;
  const BaselineOptions& options_;
  int nq_, ncp_;
};

}  // namespace

Expected<BaselineResult> SolveIterativeDecoupled(std::shared_ptr<const RobotModel> model,
                                                 const std::vector<MimicTarget>& targets,
                                                 const BaselineOptions& options, const ProgressCallback& progress,
                                                 const StopToken& stop) {
  return GuardApi("solving (iterative decoupled)", [&]() -> Expected<BaselineResult> {
    const auto t0 = std::chrono::steady_clock::now();
    auto setup = MakeSetup(*model, targets, options);
    if (!setup.ok()) return setup.status();
    IterativeProblem problem(model, *setup, options);
    const NlpResult solved = SolveNlp(problem, OuterOptions(options), nullptr, SolveStage::kGeometric, progress, stop);
    if (solved.status == NlpStatus::kCancelled) return Status(StatusCode::kCancelled, "solve cancelled");
    if (!solved.point.x.allFinite()) return Status(StatusCode::kNotConverged, "iterative decoupled: no usable iterate");
    const JointPath path{setup->basis, UnflattenControlPoints(solved.point.x, setup->basis.num_control_points(), model->nq())};
    // The final timing with the same settings as the decoupled method (dense check and refinement).
    TimingOptions o;
    o.segments = options.segments;
    o.torque_limits = options.torque_limits;
    auto timing = TimingSolver::Create(model, path, setup->timing, o);
    if (!timing.ok()) return timing.status();
    auto scaled = (*timing)->Solve(options.beta, options.gamma);
    if (!scaled.ok()) return scaled.status();
    BaselineResult result = Finish(*model, *setup, path, scaled->scaling, options.torque_limits);
    result.uncertified = result.metrics;
    result.compute_ms = Ms(t0);
    result.iterations = solved.iterations;
    result.evaluations = problem.evaluations;
    result.status = solved.status;
    return result;
  });
}

}  // namespace sketchmimic
