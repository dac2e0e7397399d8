// Crash safety for the editor: the open scene is autosaved (atomically) a
// moment after each edit, to STATE_DIR/autosave-PID.scene.json; a clean exit
// removes it. An autosave whose process is gone is a session that crashed
// (or was killed): the next editor offers to restore it. An editor asked to
// end by a signal (SIGTERM at logout, Ctrl+C in its terminal) with edits not
// saved to a scene keeps its autosave too, marked with the signal, so the
// next one offers it back as closed by that signal, not as a crash.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "core/status.hpp"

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

/// The editor's side of autosave: started on its first frame (which looks
/// for an orphan to offer), a save once what it would write has stayed the
/// same for kQuietSeconds (not on every frame of a drag), the first failure
/// said once, and the file kept at exit only when a signal closed the editor.
class AutosaveSession {
 public:
  static constexpr double kQuietSeconds = 0.5;

  /// Prepares `state_dir` ("" : autosave off) and looks for an orphan. On an
  /// error autosave stays off (the error says why) and there is no offer.
  Status Start(const std::string& state_dir);
  bool started() const { return file_ != nullptr; }
  bool enabled() const { return file_ && file_->enabled(); }
  /// This session's file ("" when autosave is off).
  std::string path() const { return enabled() ? file_->path() : std::string(); }
  /// `key` stands for what a save would write now; true when it changed
  /// since the last save and has stayed put for kQuietSeconds (save then).
  bool Due(uint64_t key, double now);
  /// The save's outcome: "autosave failed: ..." for the first failure (to show), else "".
  std::string Saved(const Status& status);

  /// The orphan offered for restore, if any, and whether its popup is open.
  const std::optional<std::string>& offer() const { return offer_; }
  bool& offer_popup() { return offer_popup_; }
  /// Takes the offer (to restore it): it is not offered again.
  std::optional<std::string> TakeOffer();
  /// Removes the offered orphan and its mark.
  void DiscardOffer();

  /// A signal closed the editor with edits not in a scene: `saved` is whether
  /// the file is now up to date; marks it for the next editor. True when kept.
  bool KeepForSignal(bool saved, const std::string& signal_name);
  /// A clean exit: removes this session's file unless it was kept.
  void Finish();

 private:
  std::unique_ptr<Autosave> file_;
  std::optional<std::string> offer_;
  bool offer_popup_ = false;
  uint64_t key_seen_ = ~uint64_t(0), key_saved_ = ~uint64_t(0);
  double changed_at_ = 0.0;
  bool error_shown_ = false;
  bool kept_ = false;
};

}  // namespace sketchmimic::ui
