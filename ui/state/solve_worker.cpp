#include "state/solve_worker.hpp"

#include <chrono>

namespace sketchmimic::ui {

SolveWorker::SolveWorker() : thread_([this] { Run(); }) {}

SolveWorker::~SolveWorker() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    quit_ = true;
    pending_.reset();
    running_stop_.RequestStop();
  }
  wake_.notify_all();
  thread_.join();
}

bool SolveWorker::Submit(SolveRequest request) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (request.background && (running_ || pending_)) return false;
    if (request.drawing && ((running_ && !running_drawing_ && !running_background_) || (pending_ && !pending_->drawing))) {
      return false;
    }
    const bool keep_running = (request.preview && running_preview_) || (request.drawing && running_drawing_);
    pending_ = std::move(request);
    if (running_ && !keep_running) running_stop_.RequestStop();
  }
  wake_.notify_all();
  return true;
}

void SolveWorker::Cancel() {
  std::lock_guard<std::mutex> lock(mutex_);
  pending_.reset();
  if (running_) running_stop_.RequestStop();
}

std::optional<SolveOutcome> SolveWorker::Poll() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (outcomes_.empty()) return std::nullopt;
  SolveOutcome out = std::move(outcomes_.front());
  outcomes_.pop_front();
  return out;
}

void SolveWorker::WaitIdle() {
  std::unique_lock<std::mutex> lock(mutex_);
  idle_.wait(lock, [this] { return !running_ && !pending_; });
}

bool SolveWorker::Idle() {
  std::lock_guard<std::mutex> lock(mutex_);
  return !running_ && !pending_;
}

void SolveWorker::Run() {
  for (;;) {
    SolveRequest request;
    StopToken stop;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [this] { return quit_ || pending_.has_value(); });
      if (quit_) return;
      request = std::move(*pending_);
      pending_.reset();
      running_stop_ = StopSource();
      stop = running_stop_.token();
      running_ = true;
      running_preview_ = request.preview;
      running_drawing_ = request.drawing;
      running_background_ = request.background;
    }
    if (const Status taken = TakeCollisionWorld(request, stop); !taken.ok()) {
      SolveOutcome stopped = OutcomeOf(request);
      stopped.status = taken;
      Finish(std::move(stopped));
      continue;
    }
    if (request.drawing) {
      FitWhileDrawing(request, stop);
      continue;
    }
    if (request.replay_of) {
      Replay(request, stop);
      continue;
    }
    if (request.background) {
      SolveInBackground(request, stop);
      continue;
    }
    progress_.revision = request.revision;
    progress_.iteration = 0;
    progress_.stage = static_cast<int>(SolveStage::kInitialization);
    progress_.busy = true;
    SolveOutcome outcome = OutcomeOf(request);
    const ProgressCallback report = [this](const ProgressReport& r) {
      progress_.stage = static_cast<int>(r.stage);
      progress_.iteration = r.iteration;
      progress_.objective = r.objective;
      progress_.infeasibility = r.infeasibility;
      if (r.stage == SolveStage::kTimeAware) progress_.outer_steps = r.iteration + 1;
    };
    // The stroke just drawn starts from its fits while it was drawn.
    const bool grown = request.drawing_id != 0 && drawing_fit_ && drawing_fit_id_ == request.drawing_id;
    if (!solver_ || solver_targets_revision_ != request.targets_revision || grown) {
      // What was fitted while the stroke was drawn is shown at once, as a preview.
      if (grown && !request.preview) PostPreview(request, drawing_fit_->Preview(request.options, stop));
      auto created = grown ? drawing_fit_->Finish(request.model, request.targets, request.options, report, stop)
                           : SketchSolver::Create(request.model, request.targets);
      drawing_fit_.reset();
      if (created.ok() && !grown && request.warm_from_last && solver_) (*created)->GrowFrom(*solver_);
      // A path it refuses (limits changed since the scene was saved) is fitted anew.
      if (created.ok() && !grown && request.stored_path) (void)(*created)->UseStoredPath(*request.stored_path, request.options);
      if (created.ok()) {
        solver_ = std::move(created).value();
        solver_targets_revision_ = request.targets_revision;
      } else {
        solver_.reset();
        outcome.status = created.status();
      }
    }
    if (solver_) {
      progress_.outer_steps = 0;
      progress_.time_aware = request.time_aware;
      // A new path is previewed while stage 2 and the checks make it certified.
      PathReadyCallback path_ready;
      if (!request.preview) {
        path_ready = [&](const SketchSolver& s) { PostPreview(request, s.Preview(request.options, stop)); };
      }
      auto result = request.time_aware ? solver_->SolveTimeAware(request.options, {}, report, stop)
                                       : solver_->Solve(request.options, report, stop, path_ready);
      if (result.ok()) {
        // The display samples are taken here too: the UI thread only draws.
        progress_.stage = static_cast<int>(SolveStage::kVerification);
        Deliver(request, std::move(result).value(), outcome);
      } else {
        outcome.status = result.status();
        // A cancelled or failed solve leaves the cached stages in an unknown state.
        solver_->Reset();
      }
    }
    progress_.busy = false;
    Finish(std::move(outcome));
  }
}

void SolveWorker::Deliver(const SolveRequest& request, SolveResult result, SolveOutcome& outcome) {
  result.metrics = OfFullLimits(std::move(result.metrics), request.limit_scale);
  const std::vector<MimicTarget>& shown = request.display_points.empty() ? request.targets : request.display_points;
  outcome.view = BuildResultView(*request.model, shown, request.active_point, result, request.revision,
                                 request.options.geometric.collision.get());
  outcome.result = std::move(result);
}

SolveOutcome SolveWorker::OutcomeOf(const SolveRequest& request) {
  SolveOutcome outcome;
  outcome.revision = request.revision;
  outcome.preview = request.preview;
  outcome.drawing = request.drawing;
  outcome.background = request.background;
  outcome.replay_request = request.replay_of != nullptr;
  outcome.submitted = request.submitted;
  return outcome;
}

void SolveWorker::Finish(SolveOutcome outcome) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    outcomes_.push_back(std::move(outcome));
    running_ = false;
  }
  idle_.notify_all();
}

void SolveWorker::PostPreview(const SolveRequest& request, Expected<SolveResult> preview) {
  if (!preview.ok()) return;
  preview->metrics = OfFullLimits(std::move(preview->metrics), request.limit_scale);
  SolveOutcome outcome = OutcomeOf(request);  // never of a preview request (it posts none)
  outcome.provisional = true;
  const std::vector<MimicTarget>& shown = request.display_points.empty() ? request.targets : request.display_points;
  // Without the clearance plot: the preview is about the motion's shape and pace.
  outcome.view = BuildResultView(*request.model, shown, request.active_point, *preview, request.revision);
  outcome.result = std::move(preview).value();
  std::lock_guard<std::mutex> lock(mutex_);
  outcomes_.push_back(std::move(outcome));
}

Status SolveWorker::TakeCollisionWorld(SolveRequest& request, const StopToken& stop) {
  if (!request.collision_world.valid()) return Status::Ok();
  while (request.collision_world.wait_for(std::chrono::milliseconds(5)) != std::future_status::ready) {
    if (stop.stop_requested()) return Status(StatusCode::kCancelled, "solve cancelled");
  }
  const BuiltWorld& world = request.collision_world.get();
  // A standing robot plans on its stance, which comes with the world: without
  // it the result would claim a balance nobody checked.
  if (!world.ok() && request.standing) return world.status();
  request.options.geometric.collision = world.ok() ? *world : nullptr;
  if (world.ok() && *world && (*world)->stance() && request.model) {
    request.model = std::make_shared<const RobotModel>(WithStance(*request.model, (*world)->stance()));
  }
  return Status::Ok();
}

void SolveWorker::FitWhileDrawing(const SolveRequest& request, const StopToken& stop) {
  if (!drawing_fit_ || drawing_fit_id_ != request.drawing_id) {
    drawing_fit_ = std::make_unique<DrawingFit>();
    drawing_fit_id_ = request.drawing_id;
    progress_.drawing_fits = 0;
  }
  SolveOutcome outcome = OutcomeOf(request);
  // A failed or stopped fit keeps the one before; the solve at release says what is wrong.
  outcome.status = drawing_fit_->Update(request.model, request.targets, request.options, stop);
  progress_.drawing_fits = drawing_fit_->fits();
  Finish(std::move(outcome));
}

// A solver of its own: the cached one stays the shown document's.
void SolveWorker::SolveInBackground(const SolveRequest& request, const StopToken& stop) {
  SolveOutcome outcome = OutcomeOf(request);
  auto solver = SketchSolver::Create(request.model, request.targets);
  if (!solver.ok()) {
    outcome.status = solver.status();
    Finish(std::move(outcome));
    return;
  }
  auto result = request.time_aware ? (*solver)->SolveTimeAware(request.options, {}, {}, stop)
                                   : (*solver)->Solve(request.options, {}, stop);
  if (result.ok()) {
    Deliver(request, std::move(result).value(), outcome);
  } else {
    outcome.status = result.status();
  }
  Finish(std::move(outcome));
}

// The shown result in MuJoCo, with the world it was kept clear of and its drawn points.
void SolveWorker::Replay(const SolveRequest& request, const StopToken& stop) {
  SolveOutcome outcome = OutcomeOf(request);
  const ResultView& view = *request.replay_of;
  auto planned = SampleTrajectory(*request.model, view.result.trajectory, 1000.0);
  if (!planned.ok()) {
    outcome.status = planned.status();
    Finish(std::move(outcome));
    return;
  }
  std::vector<SimulatedPoint> points;
  for (const MimicTarget& t : request.targets) {
    points.push_back({request.model->links()[t.point.link].name, t.point, &t.stroke});
  }
  SimulateOptions options;
  options.keep_samples = true;
  const CollisionWorld none;
  const CollisionWorld* world = request.options.geometric.collision.get();
  auto report = SimulateTrajectory(*request.model, world ? *world : none, *planned, points, options, stop);
  if (report.ok()) {
    outcome.replay = BuildReplayView(*request.model, view, *planned, std::move(report).value());
  } else {
    outcome.status = report.status();
  }
  Finish(std::move(outcome));
}

}  // namespace sketchmimic::ui
