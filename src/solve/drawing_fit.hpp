// Fitting a stroke while it is drawn (the editor's solve while drawing,
// issue 13): each Update fits stage 1 to the strokes as drawn so far, started
// from the fit before (SketchSolver::GrowFrom), so each costs a few Newton
// iterations. Now and then a cold fit of the same strokes (the IK seeds)
// competes and the better fit carries on, so one unlucky continuation does
// not decide the path: whenever the strokes have grown by half since the last
// cold fit, which keeps the cold fits to a logarithmic number. At release,
// Finish gives a solver for the whole strokes whose stage 1 starts from the
// last fit, and a cold fit competes there when the fits fell behind.
#pragma once

#include <memory>
#include <vector>

#include "core/progress.hpp"
#include "core/status.hpp"
#include "solve/sketch_solver.hpp"

namespace sketchmimic {

class DrawingFit {
 public:
  /// Fits `partial` (the strokes so far). A failed or stopped fit leaves the
  /// last good one in place (a grown fit stays when only the cold one that
  /// competes with it is stopped).
  Status Update(std::shared_ptr<const RobotModel> model, std::vector<MimicTarget> partial, const SolveOptions& options,
                const StopToken& stop = {});
  /// A solver for the finished strokes, its first stage 1 grown from the last
  /// fit (a plain solver when there is none). When the strokes grew by half
  /// since the last fit (the fits fell behind), both the
  /// grown and a cold stage 1 are fitted here and the solver with the lower
  /// objective is returned, its path cached (a Solve with `options` times it).
  Expected<std::unique_ptr<SketchSolver>> Finish(std::shared_ptr<const RobotModel> model,
                                                 std::vector<MimicTarget> targets, const SolveOptions& options,
                                                 const ProgressCallback& progress = {},
                                                 const StopToken& stop = {}) const;
  /// A preview (SketchSolver::Preview) of the last fit; InvalidInput when there is none.
  Expected<SolveResult> Preview(const SolveOptions& options, const StopToken& stop = {}) const;
  /// Fits made (grown and cold) and cold fits among them.
  int fits() const { return fits_; }
  int cold_fits() const { return cold_fits_; }
  bool empty() const { return last_ == nullptr; }

 private:
  std::unique_ptr<SketchSolver> last_;
  double cold_duration_ = 0.0;  ///< Sketch duration at the last cold fit.
  int fits_ = 0, cold_fits_ = 0;
};

}  // namespace sketchmimic
