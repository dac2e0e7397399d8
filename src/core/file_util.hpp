// Reading and atomically writing whole files, with errors that name the file.
#pragma once

#include <string>

#include "core/status.hpp"

namespace sketchmimic {

/// Reads a whole file. Fails with kNotFound / kIoError naming the path.
/// Files larger than max_bytes are refused (kInvalidInput) rather than read.
Expected<std::string> ReadFile(const std::string& path, size_t max_bytes = size_t(1) << 30);

/// Writes a file atomically: the content goes to a temporary file in the same
/// folder, is flushed to disk, and is renamed over the target (keeping its
/// permissions). A reader never sees a half-written file and a failed write
/// leaves the old file intact. Only regular files are replaced: a symlink is
/// written through to the file it names, a character device (/dev/null, a
/// terminal) or a FIFO is streamed into, a block device or socket is refused.
Status WriteFileAtomic(const std::string& path, const std::string& content);

/// Makes SIGINT, SIGTERM, SIGHUP and SIGPIPE remove the temporary files of
/// writes in progress before the process dies (the CLI and the editor call it
/// once at start).
void InstallTemporaryFileCleanup();

/// For a program with a main loop (the editor) instead: SIGINT, SIGTERM and
/// SIGHUP ask the loop to end (QuitSignal() names the signal) rather than end
/// the process, so that it can keep what the user made; a second one ends it
/// as InstallTemporaryFileCleanup's handler does. SIGPIPE as there.
void InstallQuitOnSignal();

/// The signal that asked the main loop to end (0: none yet).
int QuitSignal();

/// "SIGTERM", "SIGINT", ... for a signal number ("signal N" for others).
std::string SignalName(int signal_number);

/// Whether two paths name the same file (through links; by their resolved
/// paths when either does not exist yet).
bool SameFile(const std::string& a, const std::string& b);

/// Directory part of a path ("." if none).
std::string DirectoryOf(const std::string& path);

/// Path of `relative` interpreted relative to directory `base` (unchanged if absolute).
std::string JoinPath(const std::string& base, const std::string& relative);

bool FileExists(const std::string& path);

}  // namespace sketchmimic
