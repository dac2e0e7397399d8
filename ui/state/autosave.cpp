#include "state/autosave.hpp"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "core/file_util.hpp"

namespace sketchmimic::ui {

namespace fs = std::filesystem;

std::string DefaultStateDir() {
  if (const char* dir = std::getenv("SKETCHMIMIC_STATE_DIR"); dir && *dir) return dir;
  if (const char* xdg = std::getenv("XDG_STATE_HOME"); xdg && *xdg) return std::string(xdg) + "/sketchmimic";
  if (const char* home = std::getenv("HOME"); home && *home) return std::string(home) + "/.local/state/sketchmimic";
  return "";
}

Autosave::Autosave(std::string state_dir) : dir_(std::move(state_dir)) {
  if (!dir_.empty()) path_ = (fs::path(dir_) / ("autosave-" + std::to_string(::getpid()) + ".scene.json")).string();
}

bool Autosave::Prepare(std::string& error) const {
  if (dir_.empty()) return false;
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec) {
    error = dir_ + ": cannot create the autosave folder (" + ec.message() + ")";
    return false;
  }
  return true;
}

std::optional<std::string> Autosave::FindOrphan() const {
  if (dir_.empty()) return std::nullopt;
  std::error_code ec;
  std::optional<std::string> best;
  fs::file_time_type best_time{};
  for (const auto& entry : fs::directory_iterator(dir_, ec)) {
    const std::string name = entry.path().filename().string();
    const std::string prefix = "autosave-", suffix = ".scene.json";
    if (name.size() <= prefix.size() + suffix.size() || name.rfind(prefix, 0) != 0 ||
        name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0) {
      continue;
    }
    char* end = nullptr;
    const long pid = std::strtol(name.c_str() + prefix.size(), &end, 10);
    if (pid <= 0 || end != name.c_str() + name.size() - suffix.size()) continue;
    if (pid == ::getpid()) continue;
    // Still running (or not ours to signal): not an orphan.
    if (::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM) continue;
    const auto time = fs::last_write_time(entry.path(), ec);
    if (ec) continue;
    if (!best || time > best_time) {
      best = entry.path().string();
      best_time = time;
    }
  }
  return best;
}

namespace {

std::string MarkPath(const std::string& path) { return path + ".closed"; }

}  // namespace

void Autosave::Remove(const std::string& path) {
  std::error_code ec;
  if (path.empty()) return;
  fs::remove(path, ec);
  fs::remove(MarkPath(path), ec);
}

bool Autosave::MarkClosedBy(const std::string& path, const std::string& reason) {
  return !path.empty() && WriteFileAtomic(MarkPath(path), reason + "\n").ok();
}

std::string Autosave::ClosedBy(const std::string& path) {
  std::ifstream in(MarkPath(path));
  std::string reason;
  if (!in || !std::getline(in, reason)) return {};
  // A name, not a story: what the mark may say is short and printable.
  if (reason.size() > 40) reason.resize(40);
  for (char& ch : reason) {
    if (static_cast<unsigned char>(ch) < 0x20 || static_cast<unsigned char>(ch) > 0x7e) ch = '?';
  }
  return reason;
}

Status AutosaveSession::Start(const std::string& state_dir) {
  file_ = std::make_unique<Autosave>(state_dir);
  if (state_dir.empty()) return Status::Ok();  // off by choice
  std::string error;
  if (!file_->Prepare(error)) {
    file_ = std::make_unique<Autosave>("");
    return IoError(error);
  }
  offer_ = file_->FindOrphan();
  offer_popup_ = offer_.has_value();
  return Status::Ok();
}

bool AutosaveSession::Due(uint64_t key, double now) {
  if (key != key_seen_) {
    key_seen_ = key;
    changed_at_ = now;
  }
  if (key == key_saved_ || now - changed_at_ < kQuietSeconds) return false;
  key_saved_ = key;
  return true;
}

std::string AutosaveSession::Saved(const Status& status) {
  if (status.ok() || error_shown_) return {};
  error_shown_ = true;
  return "autosave failed: " + status.message();
}

std::optional<std::string> AutosaveSession::TakeOffer() {
  std::optional<std::string> offer = std::move(offer_);
  offer_.reset();
  offer_popup_ = false;
  return offer;
}

void AutosaveSession::DiscardOffer() {
  if (offer_) Autosave::Remove(*offer_);
  offer_.reset();
  offer_popup_ = false;
}

bool AutosaveSession::KeepForSignal(bool saved, const std::string& signal_name) {
  if (!enabled() || !saved) return false;
  kept_ = Autosave::MarkClosedBy(file_->path(), signal_name);
  return kept_;
}

void AutosaveSession::Finish() {
  if (enabled() && !kept_) Autosave::Remove(file_->path());
}

}  // namespace sketchmimic::ui
