#include "state/editor_state.hpp"

#include <chrono>

#include "state/clock.hpp"
#include "io/collision_io.hpp"

namespace sketchmimic::ui {

const char* SolveStateName(SolveState state) {
  switch (state) {
    case SolveState::kNothingToSolve: return "nothing_to_solve";
    case SolveState::kSolving: return "solving";
    case SolveState::kCurrent: return "current";
    case SolveState::kFailed: return "failed";
    case SolveState::kCancelled: return "cancelled";
  }
  return "unknown";
}

EditorState::EditorState(RobotLibrary& library) : library_(library) { undo_.Reset(doc_); }

void EditorState::CommitEdit() {
  doc_.DropStalePins();
  const Document& before = undo_.current();
  const bool targets_changed = !doc_.SameTargets(before);
  const bool weights_changed = !doc_.SameWeights(before);
  const bool previewed = preview_revision_ == revision_ && doc_.SameWeights(previewed_);
  preview_revision_ = 0;
  // The solve this commit starts grows from the stroke's fits (RequestSolve).
  struct EndDrawing {
    bool& drawing;
    ~EndDrawing() { drawing = false; }
  } end_drawing{drawing_};
  if (!undo_.Commit(doc_)) return;
  // A slider released where its live preview last solved: that solve (shown,
  // or still running) is of this document already.
  if (previewed && !targets_changed) return;
  if (targets_changed || weights_changed) Changed(targets_changed);
}

void EditorState::PreviewEdit() {
  const Document& last = preview_revision_ == revision_ ? previewed_ : undo_.current();
  if (doc_.SameWeights(last)) return;
  previewed_ = doc_;
  ++revision_;
  preview_revision_ = revision_;
  RequestSolve(/*preview=*/true);
}

void EditorState::BeginDrawing() {
  ++drawing_id_;
  drawing_ = true;
  drawing_samples_ = 0;
}

void EditorState::DrawingUpdate(const Sketch& live) {
  constexpr double kFirstFit = 0.2;  // s of stroke before the first fit
  if (!drawing_ || !robot_.model || doc_.active_point < 0 || live.size() < 3 || live.size() == drawing_samples_ ||
      live.duration() < kFirstFit || live.Length() < 1e-3) {
    return;
  }
  Document partial = doc_;
  partial.points[partial.active_point].stroke = live;
  SolveRequest request;
  request.drawing = true;
  request.drawing_id = drawing_id_;
  request.model = robot_.model;  // stage 1 sees only the joint limits, which no setting scales
  request.targets = partial.DrawnTargets();
  request.options = ApplySettings(doc_.settings, request.options);  // a fit reads only stage 1's (alpha, control points)
  request.collision_world = CollisionWorldForDocument();
  request.submitted = SteadySeconds();
  drawing_samples_ = live.size();
  worker_.Submit(std::move(request));
}

void EditorState::SetAudio(const std::string& path, std::shared_ptr<const DecodedAudio> decoded) {
  doc_.audio.file_resolved = path;
  doc_.audio.file.clear();
  if (decoded) audio_.Adopt(path, std::move(decoded));
  audio_.Want(path);
  CommitEdit();
}

void EditorState::Undo() {
  if (CanUndo()) Restore(undo_.Undo());
}

void EditorState::Redo() {
  if (CanRedo()) Restore(undo_.Redo());
}

// A document from the history; its robot comes from the library's cache
// (every robot the history holds was loaded by it or kept by Adopt), so an
// undo never loads a robot on this thread.
void EditorState::Restore(const Document& doc) {
  if (doc.robot_path != robot_.path || doc.limits_path != robot_.limits) {
    auto cached = library_.Find(doc.robot_path, doc.limits_path);
    if (!cached) {
      // Cannot happen while Adopt keeps every robot; never mix robots if it does.
      message_ = "the robot of that step (" + doc.robot_path + ") is not loaded any more: undo stopped there";
      return;
    }
    robot_ = std::move(*cached);
  }
  const bool robot_changed = doc.robot_path != doc_.robot_path || doc.limits_path != doc_.limits_path;
  doc_ = doc;
  if (robot_changed) view_.reset();  // never show one robot's motion on another
  ++targets_revision_;
  ++revision_;
  if (!ShowSolvedBefore()) RequestSolve();
}

bool EditorState::ShowSolvedBefore() {
  for (auto it = solved_.rbegin(); it != solved_.rend(); ++it) {
    if (it->first.SameTargets(doc_) && it->first.SameWeights(doc_)) {
      worker_.Cancel();
      Show(it->second);
      return true;
    }
  }
  return false;
}

// The view as the current document's result.
void EditorState::Show(std::shared_ptr<const ResultView> view) {
  auto current = std::make_shared<ResultView>(*view);
  current->revision = revision_;
  view_ = std::move(current);
  state_ = SolveState::kCurrent;
  message_.clear();
}

void EditorState::Reset(Document doc, LoadedRobot robot, std::shared_ptr<const ResultView> restored) {
  undo_.Reset(doc);
  Adopt(doc, std::move(robot), std::move(restored));
}

void EditorState::Replace(Document doc, LoadedRobot robot, std::shared_ptr<const ResultView> restored) {
  if (undo_.current() == Document{} && !undo_.CanUndo()) {
    undo_.Reset(doc);  // the very first document: nothing to go back to
  } else {
    undo_.Commit(doc);
  }
  Adopt(doc, std::move(robot), std::move(restored));
}

void EditorState::Adopt(const Document& doc, LoadedRobot robot, std::shared_ptr<const ResultView> restored) {
  worker_.Cancel();
  doc_ = doc;
  robot_ = std::move(robot);
  library_.Keep(robot_);  // an undo back to it takes it from there
  ++targets_revision_;
  ++revision_;
  view_.reset();
  message_.clear();
  latency_ms_ = 0.0;  // the edit-to-result time is the new robot's, once it has one
  stored_ = StoredPath{};
  if (restored) {
    Show(restored);
    solved_.push_back({doc_, restored});
    stored_ = StoredPath{std::make_shared<const JointPath>(restored->result.trajectory.path), targets_revision_,
                         doc_.settings.alpha, doc_.settings.limit_scale, doc_.settings.control_points, doc_.collision};
    return;
  }
  if (!ShowSolvedBefore()) RequestSolve();
}

void EditorState::Changed(bool targets_changed) {
  if (targets_changed) ++targets_revision_;
  ++revision_;
  RequestSolve();
}

void EditorState::RequestSolve(bool preview) {
  message_.clear();
  std::vector<MimicTarget> targets = doc_.DrawnTargets();
  if (!robot_.model || targets.empty()) {
    worker_.Cancel();
    view_.reset();
    state_ = SolveState::kNothingToSolve;
    return;
  }
  SolveRequest request = RequestFor(doc_, std::move(targets));
  request.revision = revision_;
  request.targets_revision = targets_revision_;
  request.preview = preview;
  request.drawing_id = drawing_ ? drawing_id_ : 0;
  request.warm_from_last = warm_from_last_;
  if (stored_.path && !request.time_aware && stored_.targets_revision == targets_revision_ &&
      stored_.alpha == doc_.settings.alpha && stored_.limit_scale == doc_.settings.limit_scale &&
      stored_.control_points == doc_.settings.control_points && stored_.collision == doc_.collision) {
    request.stored_path = stored_.path;
  }
  request.submitted = SteadySeconds();
  preview_latency_ms_ = 0.0;  // until this request's preview (if any) is shown
  state_ = SolveState::kSolving;
  worker_.Submit(std::move(request));
}

SolveRequest EditorState::RequestFor(const Document& doc, std::vector<MimicTarget> targets) {
  SolveRequest request;
  request.model = PlanningModel(robot_.model, doc.settings);
  request.limit_scale = doc.settings.limit_scale;
  request.targets = std::move(targets);
  request.options = ApplySettings(doc.settings, request.options);
  request.options.timing.pins = doc.DrawnPins();
  request.collision_world = CollisionWorldForDocument();  // a take changes no collision setting
  request.standing = doc.collision.stance.enabled();
  request.display_points = doc.AlignedPoints();
  request.active_point = doc.active_point;
  // The time-aware path stage takes the relative tempo's weights; the sketch's pace has none.
  request.time_aware = doc.settings.time_aware && doc.settings.tempo == Tempo::kRelative;
  return request;
}

std::shared_future<BuiltWorld> EditorState::CollisionWorldForDocument() {
  const CollisionSettings& c = doc_.collision;
  if (!robot_.model || (!c.self && !c.floor && c.obstacles.empty() && !c.stance.enabled())) return {};
  return worlds_.Request(robot_.model, robot_.collision, c);
}

void EditorState::TakeCollisionWorld() {
  const std::shared_future<BuiltWorld> world = CollisionWorldForDocument();
  if (!world.valid()) {
    shown_world_.reset();
    world_error_.clear();
    return;
  }
  if (world.wait_for(std::chrono::seconds(0)) != std::future_status::ready) {
    if (shown_world_model_ != robot_.model) shown_world_.reset();  // never another robot's
    return;
  }
  const BuiltWorld& built = world.get();
  shown_world_ = built.ok() ? *built : nullptr;
  shown_world_model_ = robot_.model;
  world_error_ = built.ok() || (robot_.collision && !robot_.collision->error.empty()) ? std::string()
                                                                                        : built.status().message();
}

void EditorState::CancelSolve() {
  worker_.Cancel();
  if (state_ == SolveState::kSolving) state_ = SolveState::kCancelled;
  if (view_ && view_->result.metrics.preview) view_ = before_preview_;
}

bool EditorState::Poll() {
  TakeCollisionWorld();
  audio_.Want(doc_.audio.file_resolved);
  audio_.Poll();
  bool changed = false;
  while (auto outcome = worker_.Poll()) {
    if (outcome->background) {
      if (outcome->replay_request) TakeReplayOutcome(*outcome);
      else TakeCompareOutcome(*outcome);
      continue;
    }
    if (outcome->drawing) continue;  // a fit while drawing: nothing to show
    if (outcome->revision != revision_) {
      // Superseded by a newer edit. A live preview of a value the slider has
      // since left is still shown, newest first, but never as current: the
      // state stays kSolving until the solve of the current value arrives.
      if (preview_revision_ != 0 && outcome->preview && outcome->view && outcome->revision > shown_preview_) {
        shown_preview_ = outcome->revision;
        view_ = outcome->view;
        ++previews_shown_;
        changed = true;
      }
      continue;
    }
    if (outcome->provisional) {
      // Shown, faded and labelled, until the certified result replaces it;
      // it is not current (no export, no scene result) and not remembered.
      if (outcome->view) {
        if (!view_ || !view_->result.metrics.preview) before_preview_ = view_;
        view_ = outcome->view;
        preview_latency_ms_ = 1e3 * (SteadySeconds() - outcome->submitted);
        ++provisional_shown_;
        changed = true;
      }
      continue;
    }
    if (outcome->preview && outcome->view) ++previews_shown_;
    if (outcome->view) latency_ms_ = 1e3 * (SteadySeconds() - outcome->submitted);
    if (outcome->result && outcome->view) {
      view_ = outcome->view;
      state_ = SolveState::kCurrent;
      message_.clear();
      changed = true;
      RememberSolved(doc_, view_);
    } else {
      // A preview is never left standing for a solve that did not finish.
      if (view_ && view_->result.metrics.preview) {
        view_ = before_preview_;
        changed = true;
      }
      state_ = outcome->status.code() == StatusCode::kCancelled ? SolveState::kCancelled : SolveState::kFailed;
      if (state_ == SolveState::kFailed) message_ = outcome->status.message();
    }
  }
  PollReplay();
  PollCompare();
  return changed;
}

void EditorState::RememberSolved(Document doc, std::shared_ptr<const ResultView> view) {
  constexpr size_t kRemembered = 16;
  solved_.push_back({std::move(doc), std::move(view)});
  if (solved_.size() > kRemembered) solved_.erase(solved_.begin());
}

bool EditorState::WaitForSolve() {
  worker_.WaitIdle();
  worlds_.WaitIdle();
  audio_.Want(doc_.audio.file_resolved);
  audio_.Wait();
  bool changed = Poll();
  while (compare_solving_ || replay_solving_) {  // a compared take's solve or the replay, once the shown one is done
    worker_.WaitIdle();
    changed |= Poll();
  }
  return changed;
}

std::string EditorState::StatusLine() const {
  switch (state_) {
    case SolveState::kNothingToSolve: return "Press on the robot and drag to sketch its motion";
    case SolveState::kSolving: {
      // The time-aware path stage says how far its outer steps are.
      std::string what = "solving";
      if (worker_.progress().time_aware.load() &&
          worker_.progress().stage.load() == static_cast<int>(SolveStage::kTimeAware)) {
        what = "time-aware path: outer step " + std::to_string(worker_.progress().outer_steps.load()) + " of " +
               std::to_string(TimeAwareOptions().max_outer_iterations) + " (Esc cancels)";
      }
      if (showing_preview()) return "certifying... (showing a preview: jerk-free timing, not checked yet)";
      return view_ ? what + "... (showing the last result)" : what + "...";
    }
    case SolveState::kCurrent: return "";
    case SolveState::kFailed:
      return "solve failed: " + message_ + (view_ ? " (showing the last good result)" : "");
    case SolveState::kCancelled:
      return view_ ? "solve cancelled (showing the last good result, out of date)" : "solve cancelled";
  }
  return "";
}

}  // namespace sketchmimic::ui
