// An in-app file browser (no native dialog is packaged): a modal ImGui window
// over FileBrowserState (file_browser_state.hpp): a path field, folders and
// the files of the kind asked for, a new-folder button, and a name field. It
// opens where that kind of file was last chosen, appends the kind's
// extension when saving, and stays open with the message when the choice
// fails (a missing file, a folder it cannot write to, a file that does not
// read).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "core/status.hpp"
#include "file_browser_state.hpp"

namespace sketchmimic::ui {

class FileBrowser {
 public:
  /// Opens the browser for a kind of file (file_browser_state.hpp). `on_choose`
  /// receives the chosen path; an error it returns is shown and the browser
  /// stays open.
  void Open(const std::string& title, const std::string& kind, const std::string& default_dir,
            std::vector<std::string> extensions, bool save, const std::string& default_name,
            std::function<Status(const std::string&)> on_choose);
  /// Draws the browser if open; call once per frame.
  void Draw();
  bool is_open() const { return open_; }
  /// Confirms `name` as if typed and Open/Save pressed (scripts, tests):
  /// the same checks, callback and memory as the button.
  void Choose(const std::string& name);
  FileBrowserState& state() { return state_; }

 private:
  bool open_ = false, just_opened_ = false;
  std::string title_, new_folder_, path_field_;
  FileBrowserState state_;
  std::function<Status(const std::string&)> on_choose_;
};

}  // namespace sketchmimic::ui
