// An in-app file browser (no native dialog is packaged): a modal ImGui window
// over FileBrowserState (file_browser_state.hpp): a path field, folders and
// the files of the kind asked for, places (home, the scene's folder, the
// shipped examples), the recent files of the kind, a new-folder button, and
// a name field. It opens where a file was last chosen (any kind), else in the
// scene's folder, else at home; appends the kind's extension when saving;
// and stays open with the message when the choice fails (a missing file, a
// folder it cannot write to, a file that does not read, a folder field that
// says another folder than the one shown). A choice acted on off the UI
// thread (an export) keeps it open and busy until it is done.
#pragma once

#include <functional>
#include <future>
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
  /// Starts acting on the chosen path off the UI thread (an export).
  using StartChoice = std::function<std::shared_future<Status>(const std::string&)>;
  /// Called on the UI thread with the chosen path and how acting on it went.
  using ChoiceDone = std::function<void(const std::string&, const Status&)>;
  /// As Open, for a choice acted on off the UI thread: `start` returns its
  /// future; until it is ready the browser stays open, says what it is
  /// writing and takes no other choice; then it closes, or shows the error
  /// and stays open. `done` hears the outcome either way.
  void OpenAsync(const std::string& title, const std::string& kind, const std::string& examples_dir,
                 std::vector<std::string> extensions, bool save, const std::string& default_name, StartChoice start,
                 ChoiceDone done);
  /// A choice is being acted on off the UI thread.
  bool busy() const { return pending_.valid(); }
  /// Takes a finished choice's outcome (each frame; Draw calls it).
  void Poll();
  /// Waits for a running choice and takes its outcome (scripts).
  void Wait();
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
  StartChoice start_;
  ChoiceDone done_;
  std::string pending_file_;
  std::shared_future<Status> pending_;
};

}  // namespace sketchmimic::ui
