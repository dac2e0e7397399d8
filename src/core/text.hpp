// Small text helpers shared by the readers, writers and commands.
#pragma once

#include <string>
#include <vector>

namespace sketchmimic {

/// printf-style formatting into a std::string (no length limit).
std::string StrFormat(const char* format, ...) __attribute__((format(printf, 1, 2)));

/// A number as readers and writers quote it: up to 10 significant digits
/// ("%.10g"), "inf"/"-inf"/"nan" for non-finite values.
std::string FormatNumber(double value);

/// `text` for quoting in a message: at most `max_bytes` of it (cut at a
/// UTF-8 character boundary, then "... (N bytes)"), control characters shown
/// as '?', so that a value pasted from a 100 MB file stays one short line.
std::string Ellipsize(const std::string& text, size_t max_bytes = 80);

/// True if `text` ends with `suffix`.
bool EndsWith(const std::string& text, const std::string& suffix);

/// The parts with `separator` between them.
std::string Join(const std::vector<std::string>& parts, const std::string& separator);

}  // namespace sketchmimic
