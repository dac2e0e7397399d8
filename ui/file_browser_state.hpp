// The file browser's logic without ImGui (tested alone): the folder it shows
// and what it lists, the folder it remembers for each kind of file, and what
// a confirmed name means (its folder, the kind's extension appended when
// saving). file_browser.hpp draws it.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "core/status.hpp"

namespace sketchmimic::ui {

class FileBrowserState {
 public:
  /// Starts browsing for a kind of file ("scene", "trajectory csv", ...): in
  /// the folder last used for that kind this session, else `default_dir`.
  /// `extensions` like {".scene.json"} filter the list (empty: every file);
  /// the first is appended to a saved name that has none of them.
  void Open(const std::string& kind, const std::string& default_dir, std::vector<std::string> extensions, bool save,
            const std::string& default_name);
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
  /// The choice worked: remember its folder for the kind.
  void Remember(const std::string& chosen);
  /// Open/Save pressed on `name`: resolves it and hands the file to
  /// `on_choose`. True when that worked (the folder is remembered and the
  /// dialog closes); false with error() set, and the dialog stays open.
  bool Confirm(const std::string& name, const std::function<Status(const std::string&)>& on_choose);

  const std::string& kind() const { return kind_; }
  const std::string& dir() const { return dir_; }
  bool save() const { return save_; }
  const std::vector<std::string>& extensions() const { return extensions_; }
  const std::vector<std::string>& folders() const { return folders_; }
  const std::vector<std::string>& files() const { return files_; }
  std::string name;   ///< The name field.
  std::string error;  ///< Shown in the dialog (which stays open).

 private:
  bool Matches(const std::string& file) const;

  std::string kind_, dir_;
  bool save_ = false;
  std::vector<std::string> extensions_;
  std::vector<std::string> folders_, files_;
  std::map<std::string, std::string> last_dir_;  ///< kind -> folder
};

}  // namespace sketchmimic::ui
