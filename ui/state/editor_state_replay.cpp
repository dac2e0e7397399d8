// The shown result replayed in MuJoCo (issue 28, item 5): with the toggle
// on, each certified result is replayed on the idle worker once the shown
// document's solve is done; any edit stops it (a background request).
#include "state/clock.hpp"
#include "state/editor_state.hpp"

namespace sketchmimic::ui {

void EditorState::SetSimulate(bool on) {
  simulate_ = on;
  if (on) return;
  replay_.reset();
  replay_target_.reset();
  replay_message_.clear();
}

bool EditorState::replaying() const {
  return simulate_ && has_current_result() && !replay() && replay_message().empty();
}

void EditorState::PollReplay() {
  if (!simulate_ || !has_current_result() || state_ != SolveState::kCurrent || replay_solving_) return;
  if (replay_target_ == view_) return;  // replayed, or why not is known
  const SolveMetrics& m = view_->result.metrics;
  if (!m.feasible || !m.collision_free()) {
    replay_target_ = view_;
    replay_.reset();
    replay_message_ = "not replayed: only a certified result is (this one breaks a limit or collides)";
    return;
  }
  if (compare_solving_ || !worker_.Idle()) return;
  // The robot with its full limits (the motors' effort), the shown result's world and points.
  SolveRequest request = RequestFor(doc_, doc_.DrawnTargets());
  request.model = robot_.model;
  request.background = true;
  request.replay_of = view_;
  request.revision = ++replay_serial_;
  request.submitted = SteadySeconds();
  if (worker_.Submit(std::move(request))) {
    replay_solving_ = true;
    replay_submitted_ = view_;
  }
}

void EditorState::TakeReplayOutcome(SolveOutcome& outcome) {
  if (outcome.revision != replay_serial_) return;
  replay_solving_ = false;
  std::shared_ptr<const ResultView> of = std::move(replay_submitted_);
  if (outcome.status.code() == StatusCode::kCancelled) return;  // an edit stopped it: tried again when current
  // Shown while the result it replayed is (a newer one is replayed next).
  replay_target_ = std::move(of);
  replay_ = outcome.replay;
  replay_message_ = outcome.replay ? std::string() : "the replay failed: " + outcome.status.message();
}

}  // namespace sketchmimic::ui
