// Progress reports and cooperative cancellation for long-running solves.
//
// A solver calls the ProgressCallback once per iteration and checks the
// StopToken at the same moment; when a stop is requested it returns a
// kCancelled status, never a half-finished result.
#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <string>

namespace sketchmimic {

enum class SolveStage {
  kInitialization,  ///< Knot allocation and IK-seeded control points.
  kGeometric,       ///< Stage 1: fitting the B-spline path to the sketch.
  kTiming,          ///< Stage 2: time scaling along the fixed path.
  kVerification,    ///< Dense re-sampling and limit check (with refinement re-solves).
  kTimeAware,       ///< decoupled+: an outer step of the time-aware path stage (objective: J).
};

const char* SolveStageName(SolveStage stage);

struct ProgressReport {
  SolveStage stage = SolveStage::kInitialization;
  int iteration = 0;          ///< Iteration within the current stage solve (refinement round while verifying).
  double objective = 0.0;     ///< Current objective value of the stage.
  double infeasibility = 0.0; ///< Current constraint violation (primal infeasibility).
  /// A trace line at the end of a step (e.g. a refinement round: variables,
  /// rows, iterations, the worst limit ratio); empty for per-iteration reports.
  std::string detail;
};

using ProgressCallback = std::function<void(const ProgressReport&)>;

/// Read side of a stop request. Cheap to copy; a default token never stops.
class StopToken {
 public:
  StopToken() = default;
  explicit StopToken(std::shared_ptr<const std::atomic<bool>> flag) : flag_(std::move(flag)) {}
  bool stop_requested() const { return flag_ && flag_->load(std::memory_order_relaxed); }

 private:
  std::shared_ptr<const std::atomic<bool>> flag_;
};

/// Write side: owned by whoever may want to cancel (the editor's job handle).
class StopSource {
 public:
  StopSource() : flag_(std::make_shared<std::atomic<bool>>(false)) {}
  void RequestStop() { flag_->store(true, std::memory_order_relaxed); }
  bool stop_requested() const { return flag_->load(std::memory_order_relaxed); }
  StopToken token() const { return StopToken(flag_); }

 private:
  std::shared_ptr<std::atomic<bool>> flag_;
};

}  // namespace sketchmimic
