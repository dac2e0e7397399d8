// Crash safety for the editor: the open scene is autosaved (atomically) a
// moment after each edit, to STATE_DIR/autosave-PID.scene.json; a clean exit
// removes it. An autosave whose process is gone is a session that crashed
// (or was killed): the next editor offers to restore it. An editor asked to
// end by a signal (SIGTERM at logout, Ctrl+C in its terminal) with edits not
// saved to a scene keeps its autosave too, marked with the signal, so the
// next one offers it back as closed by that signal, not as a crash.
#pragma once

#include <optional>
#include <string>

namespace sketchmimic::ui {

/// $SKETCHMIMIC_STATE_DIR, else $XDG_STATE_HOME/sketchmimic, else
/// ~/.local/state/sketchmimic; "" if none can be determined.
std::string DefaultStateDir();

class Autosave {
 public:
  /// state_dir "" disables autosaving.
  explicit Autosave(std::string state_dir);
  bool enabled() const { return !path_.empty(); }
  /// This process' autosave file.
  const std::string& path() const { return path_; }
  /// The newest autosave left by a process that no longer runs, if any.
  std::optional<std::string> FindOrphan() const;
  /// Removes this process' file (clean exit) or an orphan (restored or
  /// discarded), with its mark.
  static void Remove(const std::string& path);
  /// Marks an autosave as kept on purpose when the editor was asked to end
  /// (`reason`: the signal's name); false if the mark cannot be written.
  static bool MarkClosedBy(const std::string& path, const std::string& reason);
  /// What an orphan's mark says ("": none, the editor crashed or was killed).
  static std::string ClosedBy(const std::string& path);
  /// Creates the state folder; false (and the reason) if it cannot be.
  bool Prepare(std::string& error) const;

 private:
  std::string dir_, path_;
};

}  // namespace sketchmimic::ui
