// Script commands for the file browser (issue 14, defect 8): open it as the
// Files panel's buttons do, confirm a name as if typed, and check what it shows.
#include <imgui.h>

#include "app.hpp"
#include "script.hpp"

namespace sketchmimic::ui {

// dialog save_scene|open_scene
bool ScriptPlayer::CmdDialog(App& app, ImGuiIO& io, const Command& c, std::istringstream& in) {
  std::string which;
  in >> which;
  if (which != "save_scene" && which != "open_scene") return Fail(c, "dialog needs save_scene or open_scene"), true;
  app.BrowseScene(which == "save_scene");
  return true;
}

// dialog_choose NAME: as if NAME were typed and Open/Save pressed.
bool ScriptPlayer::CmdDialogChoose(App& app, ImGuiIO& io, const Command& c, std::istringstream& in) {
  std::string name;
  if (!(in >> name)) return Fail(c, "dialog_choose needs NAME"), true;
  if (!app.browser().is_open()) return Fail(c, "no file browser is open"), true;
  app.browser().Choose(name);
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

}  // namespace sketchmimic::ui
