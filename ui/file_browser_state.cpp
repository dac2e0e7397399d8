#include "file_browser_state.hpp"

#include <algorithm>
#include <filesystem>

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

void FileBrowserState::Open(const std::string& kind, const std::string& default_dir,
                            std::vector<std::string> extensions, bool save, const std::string& default_name) {
  kind_ = kind;
  extensions_ = std::move(extensions);
  save_ = save;
  name = default_name;
  error.clear();
  std::error_code ec;
  const auto remembered = last_dir_.find(kind);
  std::string start = remembered != last_dir_.end() ? remembered->second : default_dir;
  if (start.empty() || !fs::is_directory(start, ec)) start = default_dir;
  if (start.empty() || !fs::is_directory(start, ec)) start = fs::current_path(ec).string();
  dir_ = Normal(start);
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
                      fs::path(file).filename().string() + " in");
    }
    return Normal(file);
  }
  if (!fs::exists(file, ec)) return NotFound("no file " + file);
  if (fs::is_directory(file, ec)) return InvalidInput(file + " is a folder");
  return Normal(file);
}

void FileBrowserState::Remember(const std::string& chosen) {
  last_dir_[kind_] = fs::path(chosen).parent_path().string();
}

bool FileBrowserState::Confirm(const std::string& chosen, const std::function<Status(const std::string&)>& on_choose) {
  auto file = Resolve(chosen);
  if (!file.ok()) {
    error = file.status().message();
    return false;
  }
  const Status s = on_choose ? on_choose(*file) : Status::Ok();
  if (!s.ok()) {
    error = s.message();
    Refresh();  // a failed save may still have made a file
    return false;
  }
  Remember(*file);
  error.clear();
  return true;
}

}  // namespace sketchmimic::ui
