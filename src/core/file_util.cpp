#include "core/file_util.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <random>

namespace sketchmimic {

namespace fs = std::filesystem;

Expected<std::string> ReadFile(const std::string& path, size_t max_bytes) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) return NotFound(path + ": no such file");
  if (fs::is_directory(st)) return InvalidInput(path + ": is a directory, expected a file");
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
    return InvalidInput(path + ": file is " + describe(size) + ", over the " + describe(static_cast<double>(max_bytes)) +
                        " limit for this kind of file");
  };
  const uintmax_t size = fs::is_regular_file(st) ? fs::file_size(path, ec) : 0;
  if (!ec && size > max_bytes) return too_large(static_cast<double>(size));
  FILE* file = std::fopen(path.c_str(), "rb");
  if (!file) return IoError(path + ": cannot open: " + std::strerror(errno));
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
  if (failed) return IoError(path + ": read error");
  return content;
}

Status WriteFileAtomic(const std::string& path, const std::string& content) {
  if (path.empty()) return InvalidInput("output path is empty");
  const fs::path target(path);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return NotFound(path + ": folder " + dir.string() + " does not exist");
  if (fs::is_directory(target, ec)) return InvalidInput(path + ": is a directory");
  std::mt19937_64 rng(std::random_device{}());
  const std::string tmp = (dir / ("." + target.filename().string() + ".tmp" + std::to_string(rng() % 1000000000))).string();
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) return IoError(path + ": cannot create temporary file: " + std::strerror(errno));
  size_t written = 0;
  while (written < content.size()) {
    const ssize_t n = ::write(fd, content.data() + written, content.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      const std::string err = std::strerror(errno);
      ::close(fd);
      ::unlink(tmp.c_str());
      return IoError(path + ": write failed: " + err);
    }
    written += static_cast<size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    const std::string err = std::strerror(errno);
    ::unlink(tmp.c_str());
    return IoError(path + ": flushing failed: " + err);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string err = std::strerror(errno);
    ::unlink(tmp.c_str());
    return IoError(path + ": cannot replace file: " + err);
  }
  return Status::Ok();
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
