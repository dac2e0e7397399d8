#include "panels/file_browser.hpp"

#include <imgui.h>

#include <chrono>
#include <cstring>
#include <filesystem>

namespace sketchmimic::ui {

namespace {

// A text field over a std::string; true when Enter was pressed in it.
bool StringField(const char* id, std::string& value, float width) {
  char buffer[1024];
  std::strncpy(buffer, value.c_str(), sizeof(buffer) - 1);
  buffer[sizeof(buffer) - 1] = 0;
  ImGui::SetNextItemWidth(width);
  const bool enter = ImGui::InputText(id, buffer, sizeof(buffer), ImGuiInputTextFlags_EnterReturnsTrue);
  value = buffer;
  return enter;
}

}  // namespace

void FileBrowser::set_recent_file(const std::string& file) {
  recent_file_ = file;
  if (!file.empty()) state_.LoadRecent(file);
}

void FileBrowser::Open(const std::string& title, const std::string& kind, const std::string& examples_dir,
                       std::vector<std::string> extensions, bool save, const std::string& default_name,
                       std::function<Status(const std::string&)> on_choose) {
  if (busy()) return;  // a choice is still being written: its browser stays
  title_ = title;
  state_.Open(kind, examples_dir, std::move(extensions), save, default_name);
  new_folder_.clear();
  on_choose_ = std::move(on_choose);
  start_ = nullptr;
  done_ = nullptr;
  open_ = true;
  just_opened_ = true;
}

void FileBrowser::OpenAsync(const std::string& title, const std::string& kind, const std::string& examples_dir,
                            std::vector<std::string> extensions, bool save, const std::string& default_name,
                            StartChoice start, ChoiceDone done) {
  if (busy()) return;  // the running choice's browser stays until it is done
  Open(title, kind, examples_dir, std::move(extensions), save, default_name, nullptr);
  start_ = std::move(start);
  done_ = std::move(done);
}

void FileBrowser::Choose(const std::string& name) {
  if (busy()) return;
  if (start_) {
    const std::optional<std::string> file = state_.Check(name);
    if (!file) return;
    pending_file_ = *file;
    pending_ = start_(*file);
    Poll();
    return;
  }
  if (!state_.Confirm(name, on_choose_)) return;
  open_ = false;
  if (!recent_file_.empty()) state_.SaveRecent(recent_file_);
}

void FileBrowser::Poll() {
  if (!busy() || pending_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return;
  const Status outcome = pending_.get();
  pending_ = {};
  const bool ok = state_.Finish(pending_file_, outcome);
  if (done_) done_(pending_file_, outcome);
  if (!ok) return;
  open_ = false;
  if (!recent_file_.empty()) state_.SaveRecent(recent_file_);
}

void FileBrowser::Wait() {
  if (busy()) pending_.wait();
  Poll();
}

void FileBrowser::Draw() {
  Poll();
  if (!open_) return;
  if (just_opened_) {
    ImGui::OpenPopup(title_.c_str());
    just_opened_ = false;
  }
  ImGui::SetNextWindowSize(ImVec2(600, 440), ImGuiCond_Appearing);
  bool keep = true;
  if (!ImGui::BeginPopupModal(title_.c_str(), &keep)) {
    open_ = (keep || busy()) && open_;
    return;
  }
  // While a choice is written off the UI thread: said, and nothing else to press.
  const bool was_busy = busy();
  ImGui::BeginDisabled(was_busy);
  // A folder that cannot be gone to stays in the field, with the error: the
  // field and the list then disagree, and Save refuses until they agree.
  const auto go = [this](const std::string& folder) {
    const Status s = state_.GoTo(folder);
    if (!s.ok()) state_.error = s.message();
  };
  if (ImGui::Button("Up")) state_.Up();
  ImGui::SameLine();
  if (StringField("##path", state_.folder_field, -70)) go(state_.folder_field);
  ImGui::SameLine();
  if (ImGui::Button("Go")) go(state_.folder_field);
  // Places, then the recent files of this kind.
  if (!state_.home().empty() && ImGui::SmallButton("Home")) go(state_.home());
  if (!state_.examples_dir().empty()) {
    ImGui::SameLine();
    if (ImGui::SmallButton("Examples")) go(state_.examples_dir());
  }
  const std::vector<std::string> recent = state_.RecentOfKind();
  std::string chosen;
  if (!recent.empty()) {
    ImGui::SameLine();
    ImGui::SetNextItemWidth(-1);
    if (ImGui::BeginCombo("##recent", "recent files", ImGuiComboFlags_HeightLarge)) {
      for (const std::string& f : recent) {
        if (ImGui::Selectable(f.c_str())) {
          go(std::filesystem::path(f).parent_path().string());
          state_.name = std::filesystem::path(f).filename().string();
          if (!state_.save()) chosen = state_.name;
        }
      }
      ImGui::EndCombo();
    }
  }
  ImGui::BeginChild("##entries", ImVec2(0, -86), true);
  for (const std::string& f : state_.folders()) {
    if (ImGui::Selectable(("[" + f + "]").c_str(), false, ImGuiSelectableFlags_DontClosePopups)) {
      go(f);
      break;
    }
  }
  for (const std::string& f : state_.files()) {
    if (ImGui::Selectable(f.c_str(), state_.name == f,
                          ImGuiSelectableFlags_DontClosePopups | ImGuiSelectableFlags_AllowDoubleClick)) {
      state_.name = f;
      if (ImGui::IsMouseDoubleClicked(0)) chosen = f;
    }
  }
  if (state_.files().empty() && state_.folders().empty()) ImGui::TextDisabled("(empty)");
  ImGui::EndChild();
  const bool make_folder = StringField("##newfolder", new_folder_, 200);
  ImGui::SameLine();
  if (ImGui::Button("New folder") || make_folder) {
    const Status s = state_.MakeFolder(new_folder_);
    if (s.ok()) new_folder_.clear();
    state_.error = s.ok() ? "" : s.message();
  }
  if (!state_.extensions().empty()) {
    ImGui::SameLine();
    std::string filter;
    for (const std::string& e : state_.extensions()) filter += (filter.empty() ? "" : " ") + ("*" + e);
    ImGui::TextDisabled("showing %s", filter.c_str());
  }
  if (StringField("##name", state_.name, -140)) chosen = state_.name;
  ImGui::SameLine();
  if (ImGui::Button(state_.save() ? "Save" : "Open", ImVec2(60, 0))) chosen = state_.name;
  ImGui::SameLine();
  if (ImGui::Button("Cancel", ImVec2(60, 0))) open_ = false;
  ImGui::EndDisabled();
  if (was_busy) {
    ImGui::TextDisabled("writing %s ...", pending_file_.c_str());
  } else if (!state_.error.empty()) {
    ImGui::TextColored(ImVec4(1, 0.4f, 0.4f, 1), "%s", state_.error.c_str());
  }
  if (!chosen.empty() && !was_busy) Choose(chosen);
  if (!open_) ImGui::CloseCurrentPopup();
  ImGui::EndPopup();
  if (!keep && !busy()) open_ = false;
}

}  // namespace sketchmimic::ui
