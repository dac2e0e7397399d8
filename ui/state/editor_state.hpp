// The editor's state without any GL or ImGui: the document and its undo
// history, the robot it is made for, the background solve and the result it
// produced, and one source of truth for what the solve is doing. The panels,
// the viewport and the scripts edit it; tests drive it directly.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "state/audio_track.hpp"
#include "state/collision_worlds.hpp"
#include "state/document.hpp"
#include "state/replay_view.hpp"
#include "state/result_view.hpp"
#include "state/robot_library.hpp"
#include "state/solve_worker.hpp"

namespace sketchmimic::ui {

/// What the solve is doing, as every label in the editor reports it.
enum class SolveState {
  kNothingToSolve,  ///< No point has a stroke yet.
  kSolving,         ///< A solve of the current document is running.
  kCurrent,         ///< The result shown was solved from the current document.
  kFailed,          ///< The last solve of the current document failed (solve_message says why).
  kCancelled,       ///< The user stopped it; the last good result, if any, stays (out of date).
};
const char* SolveStateName(SolveState state);

class EditorState {
 public:
  /// Robots for undo and redo across robot switches come from `library`.
  explicit EditorState(RobotLibrary& library);
  EditorState(const EditorState&) = delete;
  EditorState& operator=(const EditorState&) = delete;

  // [SECTION] The document
  const Document& doc() const { return doc_; }
  /// The document to edit in place; call CommitEdit() when the edit is complete.
  Document& edit() { return doc_; }
  /// Records the document as an undoable edit and re-solves if what the solve
  /// depends on changed.
  void CommitEdit();
  /// CommitEdit for a stroke moved in place (stroke editing): its solve starts
  /// stage 1 from the last solve's path (SketchSolver::GrowFrom) instead of IK.
  void CommitStrokeEdit() {
    warm_from_last_ = true;
    CommitEdit();
    warm_from_last_ = false;
  }
  bool CanUndo() const { return undo_.CanUndo(); }
  bool CanRedo() const { return undo_.CanRedo(); }
  void Undo();
  void Redo();
  /// Starts a new history with this document (first robot, restored session).
  void Reset(Document doc, LoadedRobot robot, std::shared_ptr<const ResultView> restored = nullptr);
  /// Replaces the document (another robot, an opened scene) as one undoable edit.
  void Replace(Document doc, LoadedRobot robot, std::shared_ptr<const ResultView> restored = nullptr);

  // [SECTION] The robot
  const LoadedRobot& robot() const { return robot_; }
  /// The collision world of the document as last built (null: nothing
  /// checked, or not built yet; while the world of new settings is built,
  /// the robot's last one), and why there is none when the robot's collision
  /// geometry or the world could not be made. Poll takes finished builds.
  std::shared_ptr<const CollisionWorld> collision_world() const { return shown_world_; }
  /// The robot's collision shapes and skipped pairs (null until loaded).
  const RobotCollision* robot_collision() const { return robot_.collision.get(); }
  std::string collision_error() const {
    return robot_.collision && !robot_.collision->error.empty() ? robot_.collision->error : world_error_;
  }
  const RobotModel* model() const { return robot_.model.get(); }

  // [SECTION] Solving
  /// While a slider is dragged: solves the document as it is now without
  /// recording it in the history (CommitEdit does that on release). Each
  /// solve waits for the one before, so results keep following the value.
  void PreviewEdit();
  /// Results of live previews shown so far (for the latency test).
  int previews_shown() const { return previews_shown_; }
  /// From the edit that asked for the shown result to its arrival (ms; 0: none yet).
  double latency_ms() const { return latency_ms_; }
  /// Solve while drawing: a stroke of the active point has begun (BeginDrawing),
  /// and `live` is it so far; the worker fits stage 1 to it when idle, and the
  /// solve at release (CommitEdit) starts from those fits.
  void BeginDrawing();
  void DrawingUpdate(const Sketch& live);
  /// Fits of the stroke being drawn, or of the last one.
  int drawing_fits() const { return worker_.progress().drawing_fits.load(); }
  /// Solves the current document now (normally solves start by themselves).
  void RequestSolve(bool preview = false);
  /// Stops the running solve; the last good result stays.
  void CancelSolve();
  /// Takes finished solves from the worker (and the music's decode); true if the shown result changed.
  bool Poll();
  /// Blocks until the worker is idle and takes its outcome (scripts, headless);
  /// true if the shown result changed.
  bool WaitForSolve();
  SolveState solve_state() const { return state_; }
  /// The failure's message (kFailed), else "".
  const std::string& solve_message() const { return message_; }
  /// One line saying what the solve is doing ("" when the result is current).
  std::string StatusLine() const;
  const SolveProgress& progress() const { return worker_.progress(); }
  /// Changes on every edit that changes what is solved.
  uint64_t revision() const { return revision_; }

  /// The document's music, decoded off the UI thread.
  const AudioTrack& audio() const { return audio_; }
  /// Puts the music decoded from `path` on the timeline (one undoable edit;
  /// "" and null take it off).
  void SetAudio(const std::string& path, std::shared_ptr<const DecodedAudio> decoded);

  // [SECTION] Pose pins (editor_state_pins.cpp)
  /// A pin for the active point at motion time t: the sample of its stroke
  /// the shown result passes then (the sketch's clock there), at t, or at
  /// the nearest beat when `snap` and the document has a beat grid.
  /// InvalidInput saying why without a result or a drawn active point.
  Expected<PosePin> PinAt(double t, bool snap) const;
  /// Adds the pin (replacing one on the same sample) as one undoable edit.
  void AddPin(const PosePin& pin);
  /// The shown result's outcome of document pin i (null: not in the result).
  const PinOutcome* PinResult(int i) const;

  // [SECTION] Takes (editor_state_takes.cpp)
  /// Keeps the active point's stroke as a take and goes on with a copy of it
  /// (Document::NewTake), as one undoable edit. False when there is nothing to keep.
  bool NewTake();
  /// Makes take k (an index in doc().takes) its point's active take, as one
  /// undoable edit; a result solved for it before is shown at once.
  bool UseTake(int k);
  /// Deletes take k as one undoable edit.
  bool DeleteTake(int k);
  /// Shows take k's result beside the shown one (-1: none); a view setting,
  /// not part of the document. The take is followed by point and name.
  void CompareTake(int k);
  /// The compared take's index in doc().takes (-1: none, or it is active now).
  int compare_take() const;
  /// Its result (null while it is solved, or when its solve failed): one
  /// solved before (while it was active), else solved on the idle worker.
  const ResultView* compare_view() const { return compare_view_.get(); }
  /// The compared take's result is still to come (its solve runs or waits for the shown one's).
  bool comparing() const { return compare_take() >= 0 && !compare_view_ && compare_message_.empty(); }
  /// Why the compared take has no result ("" while it is being solved).
  const std::string& compare_message() const { return compare_message_; }

  // [SECTION] Replay in MuJoCo (editor_state_replay.cpp)
  /// Replays each certified result in MuJoCo on the idle worker (a view
  /// setting, not part of the document): replay() then holds it.
  void SetSimulate(bool on);
  bool simulate() const { return simulate_; }
  /// The shown result's replay (null: off, not yet, or none: replay_message()).
  const ReplayView* replay() const { return replay_target_ == view_ && view_ ? replay_.get() : nullptr; }
  /// The replay of the shown result is still to come.
  bool replaying() const;
  /// Why the shown result has no replay ("" while it runs or when it has one).
  std::string replay_message() const { return replay_target_ == view_ ? replay_message_ : std::string(); }

  // [SECTION] The result
  const ResultView* view() const { return view_.get(); }
  /// The same, shared: for work on another thread that must outlive an edit (an export).
  std::shared_ptr<const ResultView> shared_view() const { return view_; }
  /// A result exists and was solved from the current document.
  bool has_current_result() const {
    return view_ && view_->revision == revision_ && !view_->result.metrics.preview;
  }
  /// The shown result is a preview of the solve running for the current document.
  bool showing_preview() const { return view_ && view_->revision == revision_ && view_->result.metrics.preview; }
  /// Previews of running solves shown so far, and the last one's time from
  /// the edit that asked for it (ms).
  int provisional_shown() const { return provisional_shown_; }
  double preview_latency_ms() const { return preview_latency_ms_; }

 private:
  void Adopt(const Document& doc, LoadedRobot robot, std::shared_ptr<const ResultView> restored);
  void Restore(const Document& doc);
  void Changed(bool targets_changed);
  /// Shows a result solved earlier from a document like the current one (undo, redo).
  bool ShowSolvedBefore();
  void Show(std::shared_ptr<const ResultView> view);
  /// The request for a document of the current robot (RequestSolve fills in the rest).
  SolveRequest RequestFor(const Document& doc, std::vector<MimicTarget> targets);
  /// Records the document's take change and shows a result solved for it before, else solves.
  void CommitTakeChange();
  /// Finds or solves the compared take's result (Poll, once the worker is idle).
  void PollCompare();
  /// A finished background solve.
  void TakeCompareOutcome(SolveOutcome& outcome);
  /// Submits the shown certified result's replay (Poll, once the worker is idle).
  void PollReplay();
  void TakeReplayOutcome(SolveOutcome& outcome);
  /// Keeps a result with the document it was solved from (the newest 16).
  void RememberSolved(Document doc, std::shared_ptr<const ResultView> view);

  RobotLibrary& library_;
  Document doc_;
  UndoStack undo_;
  LoadedRobot robot_;
  // The collision world of the document's robot and settings (built on
  // worlds_' thread; invalid when the settings check nothing), and the one
  // last ready for the UI to draw with.
  std::shared_future<BuiltWorld> CollisionWorldForDocument();
  void TakeCollisionWorld();
  CollisionWorlds worlds_;
  std::shared_ptr<const CollisionWorld> shown_world_;
  std::shared_ptr<const RobotModel> shown_world_model_;
  std::string world_error_;
  uint64_t revision_ = 1;          ///< Bumped on every edit that changes the solve.
  uint64_t targets_revision_ = 1;  ///< Bumped when robot, points or strokes change.
  SolveWorker worker_;
  AudioTrack audio_;
  std::shared_ptr<const ResultView> view_;
  std::shared_ptr<const ResultView> before_preview_;  ///< What view_ was when a preview replaced it.
  /// Recent results and the documents they were solved from (newest last).
  std::vector<std::pair<Document, std::shared_ptr<const ResultView>>> solved_;
  SolveState state_ = SolveState::kNothingToSolve;
  Document previewed_;            ///< The document of the last live preview.
  uint64_t preview_revision_ = 0; ///< revision_ of that preview (0: none since the last commit).
  uint64_t shown_preview_ = 0;    ///< Revision of the newest preview shown.
  int previews_shown_ = 0;
  double latency_ms_ = 0.0;
  int provisional_shown_ = 0;
  double preview_latency_ms_ = 0.0;
  uint64_t drawing_id_ = 0;     ///< Counts the strokes begun.
  bool warm_from_last_ = false;  ///< The solve being requested is of a stroke edit.
  // A restored scene result's path, and what it was solved for: offered to
  // the worker while the targets and stage-1 settings are still those.
  struct StoredPath {
    std::shared_ptr<const JointPath> path;
    uint64_t targets_revision = 0;
    double alpha = 0.0, limit_scale = 1.0;
    int control_points = 0;
    CollisionSettings collision;
  };
  StoredPath stored_;
  bool drawing_ = false;        ///< A stroke is being drawn (its release solves grown).
  size_t drawing_samples_ = 0;  ///< Samples of the live stroke at its last fit request.
  std::string message_;
  // The compared take, by point and name, and what is known of its result.
  int compare_point_ = -1;
  std::string compare_name_;
  std::shared_ptr<const ResultView> compare_view_;
  std::string compare_message_;
  std::optional<Document> compare_solving_;  ///< The document of the background solve running.
  uint64_t compare_serial_ = 0;              ///< Its request's revision (outcomes of others are dropped).
  std::optional<Document> compare_failed_;   ///< The last one that failed (not tried again).
  // The replay in MuJoCo: of which result (held, so that its address is never reused), and its outcome.
  bool simulate_ = false;
  std::shared_ptr<const ResultView> replay_target_;
  std::shared_ptr<const ReplayView> replay_;
  std::string replay_message_;
  std::shared_ptr<const ResultView> replay_submitted_;  ///< The result of the replay running.
  bool replay_solving_ = false;
  uint64_t replay_serial_ = 0;
};

}  // namespace sketchmimic::ui
