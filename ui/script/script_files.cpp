// Script commands for files: the file browser (issue 14, defect 8) opened as
// the Files panel's buttons do, a name confirmed as if typed, what it shows;
// and operations on files that must fail (expect_fails).
#include <imgui.h>

#include "app/app.hpp"
#include "panels/panels.hpp"
#include "script/script.hpp"

namespace sketchmimic::ui {

// dialog save_scene|open_scene|export FORMAT
bool ScriptPlayer::CmdDialog(App& app, ImGuiIO& io, const Command& c, std::istringstream& in) {
  std::string which;
  in >> which;
  if (which == "export") {
    std::string format;
    if (!(in >> format)) return Fail(c, "dialog export needs FORMAT (csv, json, ros or ros1)"), true;
    BrowseTrajectoryExport(app, format, 250.0);
    return true;
  }
  if (which == "music") {
    BrowseMusic(app, app.state());
    return true;
  }
  if (which != "save_scene" && which != "open_scene") {
    return Fail(c, "dialog needs save_scene, open_scene, music or export FORMAT"), true;
  }
  app.BrowseScene(which == "save_scene");
  return true;
}

// dialog_choose NAME: as if NAME were typed and Open/Save pressed.
bool ScriptPlayer::CmdDialogChoose(App& app, ImGuiIO& io, const Command& c, std::istringstream& in) {
  std::string name;
  if (!(in >> name)) return Fail(c, "dialog_choose needs NAME"), true;
  if (!app.browser().is_open()) return Fail(c, "no file browser is open"), true;
  app.browser().Choose(name);
  app.browser().Wait();  // an export runs off the UI thread: the script sees its outcome
  return true;
}

// expect_dialog open|closed [FOLDER [TEXT]]: the browser is open (showing
// FOLDER, its message containing TEXT) or closed.
bool ScriptPlayer::CmdExpectDialog(App& app, ImGuiIO& io, const Command& c, std::istringstream& in) {
  std::string want, folder, text;
  in >> want >> folder;
  std::getline(in >> std::ws, text);
  FileBrowser& b = app.browser();
  if (want == "closed") {
    if (b.is_open()) Fail(c, "the file browser is open (" + b.state().error + ")");
    return true;
  }
  if (want != "open") return Fail(c, "expect_dialog needs open or closed"), true;
  if (!b.is_open()) return Fail(c, "the file browser is closed"), true;
  if (!folder.empty() && b.state().dir() != folder) Fail(c, "it shows " + b.state().dir() + ", not " + folder);
  if (!text.empty() && b.state().error.find(text) == std::string::npos) {
    Fail(c, "its message is '" + b.state().error + "', expected '" + text + "'");
  }
  return true;
}

bool ScriptPlayer::CmdExpectFails(App& app, ImGuiIO& io, const Command& c, std::istringstream& in) {
  // expect_fails open_scene|import_sketch|open_bvh|open_robot FILE TEXT...: the operation fails
  // with a message containing TEXT and leaves the document as it was.
  std::string op, file, text;
  in >> op >> file;
  std::getline(in >> std::ws, text);
  const Document before = app.document();
  bool ok = true;
  std::string message;
  if (op == "open_scene") {
    const Status s = app.OpenScene(file);
    ok = s.ok();
    message = s.message();
  } else if (op == "import_sketch") {
    const Status s = app.ImportSketch(file);
    ok = s.ok();
    message = s.message();
  } else if (op == "open_bvh") {
    const Status s = app.OpenBvh(file);
    ok = s.ok();
    message = s.message();
  } else if (op == "open_robot") {
    const Status s = app.OpenRobot(file);
    ok = s.ok();
    message = s.message();
  } else if (op == "export") {  // as the Files panel's button: the refusal is shown
    const Status s = app.ExportTrajectory(file, "csv");
    app.ReportExport(s, "wrote " + file);
    ok = s.ok();
    message = s.message();
  } else {
    return Fail(c, "expect_fails: unknown operation '" + op + "'"), true;
  }
  if (ok) Fail(c, op + " " + file + " succeeded");
  else if (message.find(text) == std::string::npos) Fail(c, "message '" + message + "' lacks '" + text + "'");
  else if (!(app.document() == before)) Fail(c, op + " " + file + " changed the document");
  return true;
}

// The autosave of a session that did not exit cleanly: offered, how it ended, restored.
bool ScriptPlayer::CmdExpectRestoreOffer(App& app, ImGuiIO& io, const Command& c, std::istringstream& in) {
  if (!app.has_restore_offer()) {
    Fail(c, "no restore offer (no autosave of a crashed session was found)");
    return true;
  }
  // Optional: how the offered session ended, "crash" or the signal's name.
  std::string how;
  if (in >> how) {
    const std::string closed_by = app.restore_offer_closed_by();
    const std::string got = closed_by.empty() ? "crash" : closed_by;
    if (got != how) Fail(c, "the offered session ended by " + got + ", expected " + how);
  }
  return true;
}

bool ScriptPlayer::CmdExpectNoRestoreOffer(App& app, ImGuiIO& io, const Command& c, std::istringstream& in) {
  if (app.has_restore_offer()) Fail(c, "unexpected restore offer");
  return true;
}

bool ScriptPlayer::CmdRestoreAutosave(App& app, ImGuiIO& io, const Command& c, std::istringstream& in) {
  if (!app.RestoreAutosave()) Fail(c, "restore failed: " + app.message());
  return true;
}

// video FILE [plots]: what Files > Video... starts; the script goes on once it is written.
bool ScriptPlayer::CmdVideo(App& app, ImGuiIO& io, const Command& c, std::istringstream& in) {
  std::string file, plots;
  if (!(in >> file)) return Fail(c, "video needs FILE [plots]"), true;
  in >> plots;
  const Status s = app.StartVideo(file, plots == "plots");
  if (!s.ok()) return Fail(c, s.message()), true;
  video_line_ = c.line;
  return true;
}

bool ScriptPlayer::WaitingVideo(App& app) {
  if (video_line_ == 0) return false;
  if (app.recording()) return true;
  if (!app.last_video_error().empty()) {
    error_ = source_ + ":" + std::to_string(video_line_) + ": " + app.last_video_error();
    finished_ = true;
  }
  video_line_ = 0;
  return false;
}

}  // namespace sketchmimic::ui
