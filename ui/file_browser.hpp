// An in-app file browser (no native dialog is packaged): a modal ImGui window
// listing folders and files with an extension filter, for opening and saving.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace sketchmimic::ui {

class FileBrowser {
 public:
  /// Opens the browser. `extensions` like {".urdf"}; empty shows every file.
  /// `on_choose` receives the chosen path when the user confirms.
  void Open(const std::string& title, const std::string& start_dir, std::vector<std::string> extensions, bool save,
            const std::string& default_name, std::function<void(const std::string&)> on_choose);
  /// Draws the browser if open; call once per frame.
  void Draw();
  bool is_open() const { return open_; }

 private:
  void Refresh();

  bool open_ = false, just_opened_ = false, save_ = false;
  std::string title_, dir_, name_, error_;
  std::vector<std::string> extensions_;
  std::vector<std::string> folders_, files_;
  std::function<void(const std::string&)> on_choose_;
};

}  // namespace sketchmimic::ui
