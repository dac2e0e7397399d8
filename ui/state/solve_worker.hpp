// Runs the optimizer on a worker thread. The UI submits a snapshot (robot as
// shared_ptr<const RobotModel>, copies of the sketches, the weights and the
// document revision); the worker publishes progress through atomics and posts
// each outcome to a queue the UI drains at the start of a frame. A newer
// request supersedes the running one (which is stopped) and any pending one.
// The worker never calls ImGui or GL; the UI never waits on it in a frame.
#pragma once

#include <atomic>
#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "state/collision_worlds.hpp"
#include "core/progress.hpp"
#include "state/replay_view.hpp"
#include "state/result_view.hpp"
#include "solve/drawing_fit.hpp"
#include "solve/sketch_solver.hpp"

namespace sketchmimic::ui {

struct SolveRequest {
  uint64_t revision = 0;           ///< Document revision the request was made from.
  uint64_t targets_revision = 0;   ///< Changes when the robot, points or strokes change.
  std::shared_ptr<const RobotModel> model;
  /// The document stands the robot on its feet (CollisionSettings::stance): the
  /// model gets the stance of the collision world, and fails with it.
  bool standing = false;
  std::vector<MimicTarget> targets;  ///< The drawn points: what is solved.
  SolveOptions options;
  /// The model's limits are this share of the robot's: the result's ratios
  /// are given to the full limits (OfFullLimits).
  double limit_scale = 1.0;
  /// Every point of the document (drawn or not) and the active one: what the
  /// result's display samples are taken for. Empty: the targets.
  std::vector<MimicTarget> display_points;
  int active_point = 0;
  /// A live preview (a slider being dragged): it does not stop a running
  /// preview, it waits to run next (the newest one only), so results keep
  /// coming while the value moves.
  bool preview = false;
  double submitted = 0.0;  ///< Steady-clock seconds when the edit asked for it (latency readout).
  /// Solve while drawing: stage 1 alone on the strokes drawn so far, one
  /// still being drawn (DrawingFit). It runs only on an otherwise idle
  /// worker: it never stops or replaces a solve, and a solve stops it.
  bool drawing = false;
  /// The stroke being drawn (nonzero): a solve with the drawing's id starts
  /// its stage 1 from that drawing's last fit.
  uint64_t drawing_id = 0;
  /// A compared take's solve (EditorState::CompareTake): it runs only on an
  /// idle worker, any other request stops it, and it leaves the worker's
  /// solver (the warm start of the shown document's re-tunes) alone.
  bool background = false;
  /// The shown result to replay in MuJoCo (EditorState::SetSimulate): a
  /// background request (run only on an idle worker, stopped by any other)
  /// whose outcome carries SolveOutcome::replay, not a result.
  std::shared_ptr<const ResultView> replay_of;
  /// A stroke edited in place: stage 1 starts from the last solve's path
  /// (same robot) instead of the IK seeds.
  bool warm_from_last = false;
  /// Quality "time-aware path": SketchSolver::SolveTimeAware (progress
  /// reports its outer steps as SolveStage::kTimeAware).
  bool time_aware = false;
  /// A scene's saved path for exactly these targets and stage-1 settings: a
  /// new solver takes it as its stage 1 (SketchSolver::UseStoredPath), so the
  /// first re-tune after opening a scene only re-times it.
  std::shared_ptr<const JointPath> stored_path;
  /// The collision world to keep clear of (CollisionWorlds), waited for on
  /// the worker and set as options.geometric.collision (no world: the
  /// options' own, if any). A world that failed to build checks nothing.
  std::shared_future<BuiltWorld> collision_world;
};

struct SolveOutcome {
  uint64_t revision = 0;
  bool preview = false;  ///< Of a live preview (SolveRequest::preview).
  bool drawing = false;  ///< Of a fit while drawing (no result to show).
  bool background = false;  ///< Of a compared take (SolveRequest::background), or of a replay:
  bool replay_request = false;  ///< of SolveRequest::replay_of (its outcome in `replay`).
  /// A preview of the solve still running (SketchSolver::Preview: jerk-free
  /// timing, uncertified); its certified outcome follows with the same revision.
  bool provisional = false;
  double submitted = 0.0;  ///< SolveRequest::submitted.
  Status status;
  std::optional<SolveResult> result;
  std::shared_ptr<const ResultView> view;  ///< The result sampled for display (with `result`).
  std::shared_ptr<const ReplayView> replay;  ///< Of a replay request (SolveRequest::replay_of).
};

struct SolveProgress {
  std::atomic<bool> busy{false};
  std::atomic<uint64_t> revision{0};
  std::atomic<int> stage{0};
  std::atomic<int> iteration{0};
  std::atomic<double> objective{0.0};
  std::atomic<double> infeasibility{0.0};
  std::atomic<int> drawing_fits{0};  ///< Fits of the stroke being drawn, or last drawn.
  std::atomic<bool> time_aware{false};  ///< The running solve is a time-aware one.
  std::atomic<int> outer_steps{0};      ///< Its outer steps tried so far.
};

class SolveWorker {
 public:
  SolveWorker();
  ~SolveWorker();
  SolveWorker(const SolveWorker&) = delete;
  SolveWorker& operator=(const SolveWorker&) = delete;

  /// Queues a request, replacing any pending one and stopping the running one
  /// (unless both are previews: the running one then finishes first). A
  /// drawing fit is dropped when a solve is running or pending, a background
  /// solve unless the worker is idle. False when the request was dropped.
  bool Submit(SolveRequest request);
  /// Stops the running solve and drops any pending request.
  void Cancel();
  /// Next finished outcome, if any (non-blocking).
  std::optional<SolveOutcome> Poll();
  /// Blocks until idle with no pending request (for scripts and headless use).
  void WaitIdle();
  /// Nothing running and nothing pending.
  bool Idle();
  const SolveProgress& progress() const { return progress_; }

 private:
  void Run();
  void FitWhileDrawing(const SolveRequest& request, const StopToken& stop);
  void SolveInBackground(const SolveRequest& request, const StopToken& stop);
  void Replay(const SolveRequest& request, const StopToken& stop);
  /// Waits for the request's collision world and puts it in its options;
  /// false when the request is stopped first.
  static Status TakeCollisionWorld(SolveRequest& request, const StopToken& stop);
  /// An outcome of `request`, to be filled.
  static SolveOutcome OutcomeOf(const SolveRequest& request);
  /// A finished solve into `outcome`: its ratios to the full limits, its display samples.
  static void Deliver(const SolveRequest& request, SolveResult result, SolveOutcome& outcome);
  /// Posts the running request's outcome and marks the worker idle.
  void Finish(SolveOutcome outcome);
  // Posts a preview of the running request (nothing when it failed or was stopped).
  void PostPreview(const SolveRequest& request, Expected<SolveResult> preview);

  std::mutex mutex_;
  std::condition_variable wake_;
  std::condition_variable idle_;
  std::optional<SolveRequest> pending_;
  std::deque<SolveOutcome> outcomes_;
  StopSource running_stop_;
  bool running_ = false;
  bool running_preview_ = false;
  bool running_drawing_ = false;
  bool running_background_ = false;
  bool quit_ = false;
  SolveProgress progress_;
  // Worker-owned: the solver of the last targets, kept for warm starts.
  std::unique_ptr<SketchSolver> solver_;
  uint64_t solver_targets_revision_ = 0;
  // Worker-owned: the fits of the stroke being drawn.
  std::unique_ptr<DrawingFit> drawing_fit_;
  uint64_t drawing_fit_id_ = 0;
  std::thread thread_;
};

}  // namespace sketchmimic::ui
