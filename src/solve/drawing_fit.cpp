#include "solve/drawing_fit.hpp"

namespace sketchmimic {

namespace {

constexpr double kColdGrowth = 1.5;  // a cold fit competes when the strokes grew by this factor

}  // namespace

Status DrawingFit::Update(std::shared_ptr<const RobotModel> model, std::vector<MimicTarget> partial,
                          const SolveOptions& options, const StopToken& stop) {
  auto grown = SketchSolver::Create(model, partial);
  if (!grown.ok()) return grown.status();
  const double duration = (*grown)->parameterization().duration();
  const bool had_fit = last_ != nullptr;
  if (had_fit) (*grown)->GrowFrom(*last_);
  auto fitted = (*grown)->FitPathOnly(options, {}, stop);
  if (!fitted.ok()) return fitted.status();
  ++fits_;
  last_ = std::move(*grown);  // kept even if the cold fit below is stopped
  if (!had_fit) {
    cold_duration_ = duration;
    ++cold_fits_;
    return Status::Ok();
  }
  if (duration < kColdGrowth * cold_duration_) return Status::Ok();
  // Only a cold fit that finished counts: one the release stopped leaves the
  // grown fit uncontested, and the release then competes (Finish).
  auto cold = SketchSolver::Create(std::move(model), std::move(partial));
  if (!cold.ok()) return cold.status();
  auto cold_fitted = (*cold)->FitPathOnly(options, {}, stop);
  if (!cold_fitted.ok()) return cold_fitted.status();
  ++fits_;
  ++cold_fits_;
  cold_duration_ = duration;
  if ((*cold)->path_objective() < last_->path_objective()) last_ = std::move(*cold);
  return Status::Ok();
}

Expected<std::unique_ptr<SketchSolver>> DrawingFit::Finish(std::shared_ptr<const RobotModel> model,
                                                           std::vector<MimicTarget> targets,
                                                           const SolveOptions& options,
                                                           const ProgressCallback& progress,
                                                           const StopToken& stop) const {
  auto grown = SketchSolver::Create(model, targets);
  if (!grown.ok()) return grown.status();
  if (!last_) return grown;
  (*grown)->GrowFrom(*last_);
  const double duration = (*grown)->parameterization().duration();
  // Its stage 1 runs in the solve, unless the fits fell behind the stroke (a
  // slow machine, a fast last stretch): IK along a long unfitted part may
  // lead the grown start into a poor minimum (through the floor), so a cold
  // fit competes then, as while drawing.
  if (duration < kColdGrowth * last_->parameterization().duration()) return grown;
  auto grown_fitted = (*grown)->FitPathOnly(options, progress, stop);
  if (!grown_fitted.ok()) return grown_fitted.status();
  auto cold = SketchSolver::Create(std::move(model), std::move(targets));
  if (!cold.ok()) return cold.status();
  auto cold_fitted = (*cold)->FitPathOnly(options, progress, stop);
  if (!cold_fitted.ok()) return cold_fitted.status();
  auto& winner = (*cold)->path_objective() < (*grown)->path_objective() ? cold : grown;
  (*winner)->MarkCompeted();
  return std::move(winner);
}

Expected<SolveResult> DrawingFit::Preview(const SolveOptions& options, const StopToken& stop) const {
  if (!last_) return InvalidInput("no fit of the stroke being drawn to preview");
  return last_->Preview(options, stop);
}

}  // namespace sketchmimic
