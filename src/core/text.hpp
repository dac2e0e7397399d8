// Small text helpers shared by the readers, writers and commands.
#pragma once

#include <string>

namespace sketchmimic {

/// printf-style formatting into a std::string (no length limit).
std::string StrFormat(const char* format, ...) __attribute__((format(printf, 1, 2)));

/// A number as readers and writers quote it: up to 10 significant digits
/// ("%.10g"), "inf"/"-inf"/"nan" for non-finite values.
std::string FormatNumber(double value);

/// True if `text` ends with `suffix`.
bool EndsWith(const std::string& text, const std::string& suffix);

}  // namespace sketchmimic
