// The file browser's logic without ImGui (tested alone): the folder it shows
// and what it lists, where it starts (the last folder used for any kind of
// file, else the scene's folder, else the user's home), the files chosen
// recently, and what a confirmed name means (its folder, the kind's extension
// appended when saving; never a folder other than the one the folder field
// shows). file_browser.hpp draws it.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/status.hpp"

namespace sketchmimic::ui {

class FileBrowserState {
 public:
  /// Starts browsing for a kind of file ("scene", "trajectory csv", ...): in
  /// the folder last used for any kind (chosen, or refused by what it was
  /// for), else the scene's folder (set_scene_dir), else the home folder,
  /// else the working folder. `examples_dir` is where the shipped files of
  /// the kind are (a place to go to; "" for none). `extensions` like
  /// {".scene.json"} filter the list (empty: every file); the first is
  /// appended to a saved name that has none of them.
  void Open(const std::string& kind, const std::string& examples_dir, std::vector<std::string> extensions, bool save,
            const std::string& default_name);
  /// The folder of the scene being edited ("" when it has none).
  void set_scene_dir(const std::string& dir) { scene_dir_ = dir; }
  /// The home folder ($HOME unless set).
  void set_home(const std::string& dir) { home_ = dir; }
  const std::string& examples_dir() const { return examples_dir_; }
  const std::string& home() const { return home_; }
  /// Lists the folder again; an unreadable folder sets error().
  void Refresh();
  /// Shows another folder (the path field, a folder entry); relative paths
  /// are taken in the current folder. The folder must exist.
  Status GoTo(const std::string& folder);
  void Up();
  /// Creates a folder in the current one and shows it.
  Status MakeFolder(const std::string& name);
  /// The file a confirmed name means: in the current folder unless absolute,
  /// with the kind's extension appended when saving; to open, the file must
  /// exist. Errors name the file.
  Expected<std::string> Resolve(const std::string& name) const;
  /// A file was chosen: its folder is where the next dialog starts.
  void Remember(const std::string& chosen);
  /// Open/Save pressed on `name`: resolves it and hands the file to
  /// `on_choose`. True when that worked (the file joins the recent ones and
  /// the dialog closes); false with error() set, and the dialog stays open
  /// (its folder is remembered all the same). Refused while `folder_field`
  /// names another folder than the one shown (typed but not gone to, or
  /// one that does not exist): a save goes only where the user looked.
  bool Confirm(const std::string& name, const std::function<Status(const std::string&)>& on_choose);
  /// Confirm in two steps, for a choice acted on off the UI thread (an
  /// export): Check resolves `name` under Confirm's rules (the file, or
  /// nullopt with error set); Finish takes how acting on the file went.
  std::optional<std::string> Check(const std::string& name);
  bool Finish(const std::string& file, const Status& outcome);
  /// The files chosen lately (newest first, at most kMaxRecent, over every
  /// kind), and those of them that are of this kind and still there.
  static constexpr size_t kMaxRecent = 12;
  const std::vector<std::string>& recent() const { return recent_; }
  std::vector<std::string> RecentOfKind() const;
  /// Recent files kept between sessions: one path per line.
  void LoadRecent(const std::string& file);
  void SaveRecent(const std::string& file) const;

  const std::string& kind() const { return kind_; }
  const std::string& dir() const { return dir_; }
  bool save() const { return save_; }
  const std::vector<std::string>& extensions() const { return extensions_; }
  const std::vector<std::string>& folders() const { return folders_; }
  const std::vector<std::string>& files() const { return files_; }
  std::string name;   ///< The name field.
  std::string folder_field;  ///< The folder field (Open and GoTo set it to dir()).
  std::string error;  ///< Shown in the dialog (which stays open).

 private:
  bool Matches(const std::string& file) const;

  std::string kind_, dir_, examples_dir_, scene_dir_, home_;
  bool save_ = false;
  std::vector<std::string> extensions_;
  std::vector<std::string> folders_, files_;
  std::string last_dir_;  ///< The folder of the last file chosen, of any kind.
  std::vector<std::string> recent_;
};

}  // namespace sketchmimic::ui
