#include "core/file_util.hpp"

#include "core/text.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <csignal>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <atomic>
#include <filesystem>
#include <random>

namespace sketchmimic {

namespace fs = std::filesystem;

Expected<std::string> ReadFile(const std::string& full_path, size_t max_bytes) {
  // Messages quote the path cut to a readable length (a 100 kB argument stays one short line).
  const std::string path_shown = Ellipsize(full_path, 200);
  const std::string& path = full_path;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) return NotFound(path_shown + ": no such file");
  if (fs::is_directory(st)) return InvalidInput(path_shown + ": is a directory, expected a file");
  const auto describe = [](double bytes) {
    char buf[32];
    if (bytes >= 1 << 20) {
      std::snprintf(buf, sizeof(buf), "%.1f MiB", bytes / (1 << 20));
    } else {
      std::snprintf(buf, sizeof(buf), "%.0f bytes", bytes);
    }
    return std::string(buf);
  };
  const auto too_large = [&](double size) {
    return InvalidInput(path_shown + ": file is " + describe(size) + ", over the " + describe(static_cast<double>(max_bytes)) +
                        " limit for this kind of file");
  };
  const uintmax_t size = fs::is_regular_file(st) ? fs::file_size(path, ec) : 0;
  if (!ec && size > max_bytes) return too_large(static_cast<double>(size));
  FILE* file = std::fopen(path.c_str(), "rb");
  if (!file) return IoError(path_shown + ": cannot open: " + std::strerror(errno));
  std::string content;
  char buffer[1 << 16];
  size_t got = 0;
  while ((got = std::fread(buffer, 1, sizeof(buffer), file)) > 0) {
    if (content.size() + got > max_bytes) {
      std::fclose(file);
      return too_large(static_cast<double>(content.size() + got));
    }
    content.append(buffer, got);
  }
  const bool failed = std::ferror(file) != 0;
  std::fclose(file);
  if (failed) return IoError(path_shown + ": read error");
  return content;
}

namespace {

// Temporary files being written, for the signal handler to remove: a fixed
// table of paths (a handler may not allocate or lock).
constexpr int kTemporarySlots = 8;
constexpr size_t kTemporaryPathBytes = 4096;
char g_temporary_paths[kTemporarySlots][kTemporaryPathBytes];
std::atomic<bool> g_temporary_used[kTemporarySlots];

int RegisterTemporary(const std::string& path) {
  if (path.size() >= kTemporaryPathBytes) return -1;
  for (int i = 0; i < kTemporarySlots; ++i) {
    bool expected = false;
    if (g_temporary_used[i].compare_exchange_strong(expected, true)) {
      std::memcpy(g_temporary_paths[i], path.c_str(), path.size() + 1);
      return i;
    }
  }
  return -1;
}

void UnregisterTemporary(int slot) {
  if (slot >= 0) g_temporary_used[slot].store(false);
}

extern "C" void RemoveTemporariesAndDie(int signal_number) {
  for (int i = 0; i < kTemporarySlots; ++i) {
    if (g_temporary_used[i].load()) ::unlink(g_temporary_paths[i]);
  }
  ::signal(signal_number, SIG_DFL);
  ::raise(signal_number);
}

// Streams content into an open descriptor.
Status WriteAll(int fd, const std::string& content, const std::string& path) {
  size_t written = 0;
  while (written < content.size()) {
    const ssize_t n = ::write(fd, content.data() + written, content.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      return IoError(path + ": write failed: " + std::strerror(errno));
    }
    written += static_cast<size_t>(n);
  }
  return Status::Ok();
}

// A character device (/dev/null, a terminal) or a FIFO: written into as a
// stream, never replaced.
Status WriteToStream(const std::string& path, const std::string& content, bool fifo) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC | O_NOCTTY | (fifo ? O_NONBLOCK : 0));
  if (fd < 0) {
    if (fifo && errno == ENXIO) return IoError(path + ": a FIFO that nobody reads (start its reader first)");
    return IoError(path + ": cannot open for writing: " + std::strerror(errno));
  }
  if (fifo) ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);  // a reader is there: block as it reads
  Status status = WriteAll(fd, content, path);
  if (::close(fd) != 0 && status.ok()) status = IoError(path + ": closing failed: " + std::strerror(errno));
  return status;
}

}  // namespace

namespace {

volatile sig_atomic_t quit_signal = 0;

void RequestQuit(int signal_number) {
  if (quit_signal != 0) RemoveTemporariesAndDie(signal_number);  // asked twice: end now
  quit_signal = signal_number;
}

}  // namespace

void InstallQuitOnSignal() {
  InstallTemporaryFileCleanup();
  for (const int s : {SIGINT, SIGTERM, SIGHUP}) {
    struct sigaction action {};
    action.sa_handler = RequestQuit;
    sigemptyset(&action.sa_mask);
    ::sigaction(s, &action, nullptr);
  }
}

int QuitSignal() { return quit_signal; }

std::string SignalName(int signal_number) {
  const char* abbreviation = ::sigabbrev_np(signal_number);  // glibc: "TERM" for SIGTERM
  return abbreviation ? std::string("SIG") + abbreviation : "signal " + std::to_string(signal_number);
}

void InstallTemporaryFileCleanup() {
  for (const int s : {SIGINT, SIGTERM, SIGHUP, SIGPIPE}) {
    struct sigaction action {};
    action.sa_handler = RemoveTemporariesAndDie;
    sigemptyset(&action.sa_mask);
    ::sigaction(s, &action, nullptr);
  }
}

Status WriteFileAtomic(const std::string& requested, const std::string& content) {
  if (requested.empty()) return InvalidInput("output path is empty");
  const std::string shown = Ellipsize(requested, 200);
  std::error_code ec;
  std::string path = requested;
  // A symlink is written through to the file it names (never replaced by a
  // file of its own); a chain that loops or cannot be resolved is refused.
  if (fs::is_symlink(fs::symlink_status(path, ec))) {
    const fs::path resolved = fs::weakly_canonical(fs::path(path), ec);
    if (ec) return IoError(shown + ": a symlink that cannot be resolved: " + ec.message());
    path = resolved.string();
    if (fs::is_symlink(fs::symlink_status(path, ec))) return IoError(shown + ": a symlink loop");
  }
  const fs::file_status st = fs::symlink_status(path, ec);
  if (fs::exists(st)) {
    if (fs::is_directory(st)) return InvalidInput(shown + ": is a directory");
    if (fs::is_character_file(st)) return WriteToStream(path, content, false);
    if (fs::is_fifo(st)) return WriteToStream(path, content, true);
    if (!fs::is_regular_file(st)) {
      return InvalidInput(shown + ": is not a regular file (a " +
                          std::string(fs::is_block_file(st) ? "block device" : fs::is_socket(st) ? "socket" : "special file") +
                          "): refused");
    }
  }
  const fs::path target(path);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  if (!fs::is_directory(dir, ec)) return NotFound(shown + ": folder " + dir.string() + " does not exist");
  std::mt19937_64 rng(std::random_device{}());
  const std::string tmp = (dir / ("." + target.filename().string() + ".tmp" + std::to_string(rng() % 1000000000))).string();
  // Permissions of the file it replaces, else rw-r--r-- (less the umask).
  struct stat old_stat {};
  const bool replaces = ::stat(path.c_str(), &old_stat) == 0;
  const int slot = RegisterTemporary(tmp);
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) {
    UnregisterTemporary(slot);
    return IoError(shown + ": cannot create temporary file: " + std::strerror(errno));
  }
  const auto abandon = [&](const Status& why) {
    ::close(fd);
    ::unlink(tmp.c_str());
    UnregisterTemporary(slot);
    return why;
  };
  if (replaces) (void)::fchmod(fd, old_stat.st_mode & 07777);
  if (Status s = WriteAll(fd, content, shown); !s.ok()) return abandon(s);
  if (::fsync(fd) != 0) return abandon(IoError(shown + ": flushing failed: " + std::strerror(errno)));
  if (::close(fd) != 0) {
    const std::string err = std::strerror(errno);
    ::unlink(tmp.c_str());
    UnregisterTemporary(slot);
    return IoError(shown + ": flushing failed: " + err);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string err = std::strerror(errno);
    ::unlink(tmp.c_str());
    UnregisterTemporary(slot);
    return IoError(shown + ": cannot replace file: " + err);
  }
  UnregisterTemporary(slot);
  return Status::Ok();
}

bool SameFile(const std::string& a, const std::string& b) {
  struct stat sa {}, sb {};
  if (::stat(a.c_str(), &sa) == 0 && ::stat(b.c_str(), &sb) == 0) return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
  std::error_code ec1, ec2;
  const fs::path pa = fs::weakly_canonical(fs::path(a), ec1), pb = fs::weakly_canonical(fs::path(b), ec2);
  return !ec1 && !ec2 && pa == pb;
}

std::string DirectoryOf(const std::string& path) {
  const fs::path p(path);
  return p.has_parent_path() ? p.parent_path().string() : std::string(".");
}

std::string JoinPath(const std::string& base, const std::string& relative) {
  const fs::path r(relative);
  if (r.is_absolute()) return relative;
  return (fs::path(base) / r).lexically_normal().string();
}

bool FileExists(const std::string& path) {
  std::error_code ec;
  return fs::is_regular_file(path, ec);
}

}  // namespace sketchmimic
