// Takes in the editor (issue 27, item 10): each change of takes is one undo
// step, a switch shows a result solved for that take before, and a compared
// take's result is found among the remembered ones or solved on the idle
// worker without disturbing the shown document's warm starts.
#include "state/editor_state.hpp"

#include "state/clock.hpp"

namespace sketchmimic::ui {

namespace {

bool SameSolve(const Document& a, const Document& b) { return a.SameTargets(b) && a.SameWeights(b); }

}  // namespace

bool EditorState::NewTake() {
  if (!doc_.NewTake(doc_.active_point)) return false;
  CommitEdit();  // the new take is a copy: nothing to solve
  return true;
}

bool EditorState::UseTake(int k) {
  if (!doc_.UseTake(k)) return false;
  CommitTakeChange();
  return true;
}

bool EditorState::DeleteTake(int k) {
  if (!doc_.DeleteTake(k)) return false;
  CommitTakeChange();
  return true;
}

void EditorState::CommitTakeChange() {
  doc_.DropStalePins();
  preview_revision_ = 0;
  const bool changed = !SameSolve(doc_, undo_.current());
  if (!undo_.Commit(doc_) || !changed) return;
  ++targets_revision_;
  ++revision_;
  if (!ShowSolvedBefore()) RequestSolve();
}

void EditorState::CompareTake(int k) {
  const bool known = k >= 0 && k < static_cast<int>(doc_.takes.size()) && !doc_.takes[k].active;
  compare_point_ = known ? doc_.takes[k].point : -1;
  compare_name_ = known ? doc_.takes[k].name : std::string();
  compare_failed_.reset();
  compare_message_.clear();
  PollCompare();
}

int EditorState::compare_take() const {
  if (compare_point_ < 0) return -1;
  for (int k : doc_.TakesOf(compare_point_)) {
    if (doc_.takes[k].name == compare_name_ && !doc_.takes[k].active) return k;
  }
  return -1;
}

void EditorState::PollCompare() {
  const int k = compare_take();
  if (k < 0) {
    compare_view_.reset();
    compare_message_.clear();
    return;
  }
  Document take = doc_;
  take.UseTake(k);
  for (auto it = solved_.rbegin(); it != solved_.rend(); ++it) {
    if (SameSolve(it->first, take)) {
      compare_view_ = it->second;
      compare_message_.clear();
      return;
    }
  }
  compare_view_.reset();
  if (compare_failed_ && SameSolve(*compare_failed_, take)) return;  // its message stays
  compare_message_.clear();
  // One background solve at a time; the shown document's solve goes first.
  if (compare_solving_ || state_ == SolveState::kSolving || !worker_.Idle()) return;
  std::vector<MimicTarget> targets = take.DrawnTargets();
  if (!robot_.model || targets.empty()) {
    compare_message_ = "this take has no stroke to solve";
    return;
  }
  SolveRequest request = RequestFor(take, std::move(targets));
  request.background = true;
  request.revision = ++compare_serial_;
  request.submitted = SteadySeconds();
  compare_solving_ = std::move(take);
  if (!worker_.Submit(std::move(request))) compare_solving_.reset();  // busy after all: next time
}

void EditorState::TakeCompareOutcome(SolveOutcome& outcome) {
  if (outcome.revision != compare_serial_ || !compare_solving_) return;
  Document take = std::move(*compare_solving_);
  compare_solving_.reset();
  if (outcome.result && outcome.view) {
    // Remembered like any result: switching to the take then shows it at once.
    RememberSolved(std::move(take), outcome.view);
  } else if (outcome.status.code() != StatusCode::kCancelled) {
    compare_message_ = "its solve failed: " + outcome.status.message();
    compare_failed_ = std::move(take);
  }
}

}  // namespace sketchmimic::ui
