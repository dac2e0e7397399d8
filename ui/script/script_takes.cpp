// Script commands for takes (issue 27, item 10): what the Takes panel's
// buttons do, by take name, and what the panel shows.
#include <cstdio>

#include "app/app.hpp"
#include "script/script.hpp"

namespace sketchmimic::ui {

namespace {

// The active point's take named `name` (-1: none).
int TakeNamed(const Document& doc, const std::string& name) {
  for (int k : doc.TakesOf(doc.active_point)) {
    if (doc.takes[k].name == name) return k;
  }
  return -1;
}

}  // namespace

// take new | take use NAME | take compare NAME|off | take delete NAME
bool ScriptPlayer::CmdTake(App& app, ImGuiIO& io, const Command& c, std::istringstream& in) {
  std::string what, name;
  in >> what;
  std::getline(in >> std::ws, name);
  EditorState& state = app.state();
  if (what == "new") {
    if (!state.NewTake()) Fail(c, "no new take: the active point has no drawn stroke, or has its most takes");
    return true;
  }
  if (what == "compare" && name == "off") {
    state.CompareTake(-1);
    return true;
  }
  if (what != "use" && what != "compare" && what != "delete") {
    return Fail(c, "take needs new, use NAME, compare NAME|off or delete NAME"), true;
  }
  const int k = TakeNamed(state.doc(), name);
  if (k < 0) return Fail(c, "the active point has no take named '" + name + "'"), true;
  if (what == "use" && !state.UseTake(k)) Fail(c, "'" + name + "' is shown already");
  if (what == "compare") state.CompareTake(k);
  if (what == "delete") state.DeleteTake(k);
  return true;
}

// expect_takes N ACTIVE: the active point has N takes, ACTIVE the shown one (N 0: no list).
bool ScriptPlayer::CmdExpectTakes(App& app, ImGuiIO& io, const Command& c, std::istringstream& in) {
  int n = -1;
  std::string active;
  if (!(in >> n)) return Fail(c, "expect_takes needs N [ACTIVE NAME]"), true;
  std::getline(in >> std::ws, active);
  const Document& doc = app.state().doc();
  const std::vector<int> own = doc.TakesOf(doc.active_point);
  if (static_cast<int>(own.size()) != n) return Fail(c, "the active point has " + std::to_string(own.size()) + " takes"), true;
  const int a = doc.ActiveTake(doc.active_point);
  const std::string shown = a >= 0 ? doc.takes[a].name : "";
  if (!active.empty() && shown != active) Fail(c, "the shown take is '" + shown + "'");
  return true;
}

// expect_compare: the compared take's result is there; prints both durations.
bool ScriptPlayer::CmdExpectCompare(App& app, ImGuiIO& io, const Command& c, std::istringstream& in) {
  const EditorState& state = app.state();
  if (state.compare_take() < 0) return Fail(c, "no take is compared"), true;
  const ResultView* other = state.compare_view();
  if (!other) return Fail(c, "the compared take has no result: " + state.compare_message()), true;
  if (!state.view()) return Fail(c, "no shown result"), true;
  std::printf("compare: shown %.4f s, %s %.4f s\n", state.view()->result.metrics.duration,
              state.doc().takes[state.compare_take()].name.c_str(), other->result.metrics.duration);
  return true;
}

}  // namespace sketchmimic::ui
