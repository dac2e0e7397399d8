#include "state/file_browser_state.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "core/file_util.hpp"

namespace sketchmimic::ui {

namespace fs = std::filesystem;

namespace {

bool EndsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

std::string Normal(const fs::path& p) {
  std::error_code ec;
  return fs::absolute(p, ec).lexically_normal().string();
}

}  // namespace

void FileBrowserState::Open(const std::string& kind, const std::string& examples_dir,
                            std::vector<std::string> extensions, bool save, const std::string& default_name) {
  kind_ = kind;
  examples_dir_ = examples_dir;
  extensions_ = std::move(extensions);
  save_ = save;
  name = default_name;
  error.clear();
  if (home_.empty()) {
    const char* home = std::getenv("HOME");
    if (home && *home) home_ = home;
  }
  std::error_code ec;
  std::string start;
  for (const std::string* candidate : {&last_dir_, &scene_dir_, &home_}) {
    if (!candidate->empty() && fs::is_directory(*candidate, ec)) {
      start = *candidate;
      break;
    }
  }
  if (start.empty()) start = fs::current_path(ec).string();
  dir_ = Normal(start);
  folder_field = dir_;
  Refresh();
}

bool FileBrowserState::Matches(const std::string& file) const {
  return extensions_.empty() ||
         std::any_of(extensions_.begin(), extensions_.end(), [&](const std::string& e) { return EndsWith(file, e); });
}

void FileBrowserState::Refresh() {
  folders_.clear();
  files_.clear();
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir_, fs::directory_options::skip_permission_denied, ec)) {
    const std::string n = entry.path().filename().string();
    if (n.empty() || n[0] == '.') continue;
    std::error_code type_ec;
    if (entry.is_directory(type_ec)) {
      folders_.push_back(n);
    } else if (Matches(n)) {
      files_.push_back(n);
    }
  }
  std::sort(folders_.begin(), folders_.end());
  std::sort(files_.begin(), files_.end());
  if (ec) error = "cannot list " + dir_ + ": " + ec.message();
}

Status FileBrowserState::GoTo(const std::string& folder) {
  const fs::path p = fs::path(folder).is_absolute() ? fs::path(folder) : fs::path(dir_) / folder;
  std::error_code ec;
  if (!fs::is_directory(p, ec)) return NotFound("no folder " + Normal(p));
  dir_ = Normal(p);
  folder_field = dir_;
  error.clear();
  Refresh();
  return Status::Ok();
}

void FileBrowserState::Up() {
  const fs::path parent = fs::path(dir_).parent_path();
  if (!parent.empty()) (void)GoTo(parent.string());
}

Status FileBrowserState::MakeFolder(const std::string& folder) {
  if (folder.empty() || folder.find('/') != std::string::npos || folder == "." || folder == "..") {
    return InvalidInput("a new folder needs a name without '/', got '" + folder + "'");
  }
  const fs::path p = fs::path(dir_) / folder;
  std::error_code ec;
  if (fs::exists(p, ec)) return InvalidInput(p.string() + " already exists");
  if (!fs::create_directory(p, ec)) return IoError("cannot create " + p.string() + ": " + ec.message());
  return GoTo(p.string());
}

Expected<std::string> FileBrowserState::Resolve(const std::string& chosen) const {
  if (chosen.empty()) return InvalidInput("no file name given");
  std::string file = fs::path(chosen).is_absolute() ? chosen : (fs::path(dir_) / chosen).string();
  std::error_code ec;
  if (save_) {
    if (!extensions_.empty() && !Matches(fs::path(file).filename().string())) file += extensions_.front();
    if (fs::is_directory(file, ec)) return InvalidInput(file + " is a folder");
    if (!fs::is_directory(fs::path(file).parent_path(), ec)) {
      return NotFound("no folder " + fs::path(file).parent_path().string() + " to save " +
                      fs::path(file).filename().string() + " in: type a folder that exists, or make it with New folder");
    }
    return Normal(file);
  }
  if (!fs::exists(file, ec)) return NotFound("no file " + file + ": pick one from the list, or type its path");
  if (fs::is_directory(file, ec)) return InvalidInput(file + " is a folder");
  return Normal(file);
}

void FileBrowserState::Remember(const std::string& chosen) {
  std::error_code ec;
  const std::string folder = fs::path(chosen).parent_path().string();
  if (fs::is_directory(folder, ec)) last_dir_ = folder;
}

bool FileBrowserState::Confirm(const std::string& chosen, const std::function<Status(const std::string&)>& on_choose) {
  const std::optional<std::string> file = Check(chosen);
  if (!file) return false;
  return Finish(*file, on_choose ? on_choose(*file) : Status::Ok());
}

std::optional<std::string> FileBrowserState::Check(const std::string& chosen) {
  if (Normal(folder_field.empty() ? dir_ : folder_field) != dir_) {
    error = "the folder field says " + folder_field + " but the list shows " + dir_ +
            ": press Go to go there first (New folder makes one), or type the folder shown back";
    return std::nullopt;
  }
  auto file = Resolve(chosen);
  if (!file.ok()) {
    error = file.status().message();
    return std::nullopt;
  }
  Remember(*file);  // a refusal (an infeasible export, say) keeps the folder the user went to
  return *file;
}

bool FileBrowserState::Finish(const std::string& file, const Status& s) {
  if (!s.ok()) {
    error = s.message();
    Refresh();  // a failed save may still have made a file
    return false;
  }
  recent_.erase(std::remove(recent_.begin(), recent_.end(), file), recent_.end());
  recent_.insert(recent_.begin(), file);
  if (recent_.size() > kMaxRecent) recent_.resize(kMaxRecent);
  error.clear();
  return true;
}

std::vector<std::string> FileBrowserState::RecentOfKind() const {
  std::vector<std::string> out;
  std::error_code ec;
  for (const std::string& f : recent_) {
    if (Matches(fs::path(f).filename().string()) && fs::is_regular_file(f, ec)) out.push_back(f);
  }
  return out;
}

void FileBrowserState::LoadRecent(const std::string& file) {
  std::ifstream in(file);
  std::string line;
  std::vector<std::string> loaded;
  while (loaded.size() < kMaxRecent && std::getline(in, line)) {
    if (!line.empty() && line[0] == '/' && std::find(loaded.begin(), loaded.end(), line) == loaded.end()) {
      loaded.push_back(line);
    }
  }
  recent_ = std::move(loaded);
  if (!recent_.empty()) Remember(recent_.front());
}

void FileBrowserState::SaveRecent(const std::string& file) const {
  std::string text;
  for (const std::string& f : recent_) {
    if (f.find('\n') == std::string::npos) text += f + "\n";
  }
  (void)WriteFileAtomic(file, text);  // a list of conveniences: losing it loses nothing made
}

}  // namespace sketchmimic::ui
