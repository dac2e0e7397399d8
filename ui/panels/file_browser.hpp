// An in-app file browser (no native dialog is packaged): a modal ImGui window
// over FileBrowserState (file_browser_state.hpp): a path field, folders and
// the files of the kind asked for, places (home, the scene's folder, the
// shipped examples), the recent files of the kind, a new-folder button, and
// a name field. It opens where a file was last chosen (any kind), else in the
// scene's folder, else at home; appends the kind's extension when saving;
// and stays open with the message when the choice fails (a missing file, a
// folder it cannot write to, a file that does not read, a folder field that
// says another folder than the one shown).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "core/status.hpp"
#include "state/file_browser_state.hpp"

namespace sketchmimic::ui {

class FileBrowser {
 public:
  /// Opens the browser for a kind of file (file_browser_state.hpp). `on_choose`
  /// receives the chosen path; an error it returns is shown and the browser
  /// stays open.
  void Open(const std::string& title, const std::string& kind, const std::string& examples_dir,
            std::vector<std::string> extensions, bool save, const std::string& default_name,
            std::function<Status(const std::string&)> on_choose);
  /// Draws the browser if open; call once per frame.
  void Draw();
  bool is_open() const { return open_; }
  /// Confirms `name` as if typed and Open/Save pressed (scripts, tests):
  /// the same checks, callback and memory as the button.
  void Choose(const std::string& name);
  FileBrowserState& state() { return state_; }
  /// Keeps the recent files in `file` between sessions ("": this session only);
  /// reads it now.
  void set_recent_file(const std::string& file);

 private:
  bool open_ = false, just_opened_ = false;
  std::string title_, new_folder_, recent_file_;
  FileBrowserState state_;
  std::function<Status(const std::string&)> on_choose_;
};

}  // namespace sketchmimic::ui
