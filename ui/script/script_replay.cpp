// Script commands for the replay in MuJoCo (issue 28, item 5).
#include <cstdio>

#include "app/app.hpp"
#include "script/script.hpp"

namespace sketchmimic::ui {

// expect_replay tracked|rejected|none
bool ScriptPlayer::CmdExpectReplay(App& app, ImGuiIO& io, const Command& c, std::istringstream& in) {
  std::string want;
  in >> want;
  if (want != "tracked" && want != "rejected" && want != "none") {
    return Fail(c, "expect_replay needs tracked, rejected or none"), true;
  }
  const EditorState& state = app.state();
  const ReplayView* replay = state.replay();
  if (replay) std::printf("replay: %s\n", replay->summary.c_str());
  if (want == "none") {
    if (replay) Fail(c, "the shown result has a replay");
    return true;
  }
  if (!replay) {
    return Fail(c, "the shown result has no replay" +
                       (state.replay_message().empty() ? std::string(state.replaying() ? " yet" : "")
                                                       : ": " + state.replay_message())),
           true;
  }
  if (replay->report.tracked != (want == "tracked")) Fail(c, "the replay says: " + replay->summary);
  return true;
}

}  // namespace sketchmimic::ui
