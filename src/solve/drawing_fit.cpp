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
  const bool compete = had_fit && duration >= kColdGrowth * cold_duration_;
  if (!had_fit || compete) {
    cold_duration_ = duration;
    if (!had_fit) ++cold_fits_;
  }
  if (compete) {
    auto cold = SketchSolver::Create(std::move(model), std::move(partial));
    if (!cold.ok()) return cold.status();
    auto cold_fitted = (*cold)->FitPathOnly(options, {}, stop);
    if (!cold_fitted.ok()) return cold_fitted.status();
    ++fits_;
    ++cold_fits_;
    if ((*cold)->path_objective() < last_->path_objective()) last_ = std::move(*cold);
  }
  return Status::Ok();
}

Expected<std::unique_ptr<SketchSolver>> DrawingFit::Finish(std::shared_ptr<const RobotModel> model,
                                                           std::vector<MimicTarget> targets) const {
  auto solver = SketchSolver::Create(std::move(model), std::move(targets));
  if (!solver.ok()) return solver.status();
  if (last_) (*solver)->GrowFrom(*last_);
  return solver;
}

Expected<SolveResult> DrawingFit::Preview(const SolveOptions& options, const StopToken& stop) const {
  if (!last_) return InvalidInput("no fit of the stroke being drawn to preview");
  return last_->Preview(options, stop);
}

}  // namespace sketchmimic
