#include "file_browser.hpp"

#include <imgui.h>

#include <algorithm>
#include <cstring>
#include <filesystem>

namespace sketchmimic::ui {

namespace fs = std::filesystem;

void FileBrowser::Open(const std::string& title, const std::string& start_dir, std::vector<std::string> extensions,
                       bool save, const std::string& default_name, std::function<void(const std::string&)> on_choose) {
  title_ = title;
  std::error_code ec;
  dir_ = fs::absolute(start_dir.empty() ? fs::current_path(ec) : fs::path(start_dir), ec).lexically_normal().string();
  if (!fs::is_directory(dir_, ec)) dir_ = fs::current_path(ec).string();
  extensions_ = std::move(extensions);
  save_ = save;
  name_ = default_name;
  on_choose_ = std::move(on_choose);
  error_.clear();
  open_ = true;
  just_opened_ = true;
  Refresh();
}

void FileBrowser::Refresh() {
  folders_.clear();
  files_.clear();
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir_, fs::directory_options::skip_permission_denied, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.empty() || name[0] == '.') continue;
    if (entry.is_directory(ec)) {
      folders_.push_back(name);
    } else {
      const std::string ext = entry.path().extension().string();
      const std::string full = entry.path().filename().string();
      const bool match = extensions_.empty() || std::any_of(extensions_.begin(), extensions_.end(), [&](const std::string& e) {
                           return full.size() >= e.size() && full.compare(full.size() - e.size(), e.size(), e) == 0;
                         });
      if (match) files_.push_back(name);
    }
  }
  std::sort(folders_.begin(), folders_.end());
  std::sort(files_.begin(), files_.end());
  if (ec) error_ = "cannot list " + dir_ + ": " + ec.message();
}

void FileBrowser::Draw() {
  if (!open_) return;
  if (just_opened_) {
    ImGui::OpenPopup(title_.c_str());
    just_opened_ = false;
  }
  ImGui::SetNextWindowSize(ImVec2(560, 420), ImGuiCond_Appearing);
  bool keep = true;
  if (!ImGui::BeginPopupModal(title_.c_str(), &keep)) {
    open_ = keep && open_;
    return;
  }
  ImGui::TextWrapped("%s", dir_.c_str());
  if (ImGui::Button("Up")) {
    dir_ = fs::path(dir_).parent_path().string();
    Refresh();
  }
  ImGui::SameLine();
  if (ImGui::Button("Refresh")) Refresh();
  ImGui::BeginChild("##entries", ImVec2(0, -60), true);
  for (const std::string& f : folders_) {
    if (ImGui::Selectable(("[" + f + "]").c_str(), false, ImGuiSelectableFlags_DontClosePopups)) {
      dir_ = (fs::path(dir_) / f).lexically_normal().string();
      Refresh();
      break;
    }
  }
  std::string chosen;
  for (const std::string& f : files_) {
    if (ImGui::Selectable(f.c_str(), name_ == f, ImGuiSelectableFlags_DontClosePopups | ImGuiSelectableFlags_AllowDoubleClick)) {
      name_ = f;
      if (ImGui::IsMouseDoubleClicked(0)) chosen = (fs::path(dir_) / f).string();
    }
  }
  ImGui::EndChild();
  char buffer[512];
  std::strncpy(buffer, name_.c_str(), sizeof(buffer) - 1);
  buffer[sizeof(buffer) - 1] = 0;
  ImGui::SetNextItemWidth(-130);
  if (ImGui::InputText("##name", buffer, sizeof(buffer))) name_ = buffer;
  ImGui::SameLine();
  if (ImGui::Button(save_ ? "Save" : "Open", ImVec2(60, 0)) && !name_.empty()) {
    chosen = fs::path(name_).is_absolute() ? name_ : (fs::path(dir_) / name_).string();
  }
  ImGui::SameLine();
  if (ImGui::Button("Cancel", ImVec2(60, 0))) {
    open_ = false;
    ImGui::CloseCurrentPopup();
  }
  if (!error_.empty()) ImGui::TextColored(ImVec4(1, 0.4f, 0.4f, 1), "%s", error_.c_str());
  if (!chosen.empty()) {
    open_ = false;
    ImGui::CloseCurrentPopup();
    if (on_choose_) on_choose_(chosen);
  }
  ImGui::EndPopup();
  if (!keep) open_ = false;
}

}  // namespace sketchmimic::ui
