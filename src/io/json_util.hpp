// JSON parsing for the readers: nlohmann::json without exceptions escaping,
// with duplicate keys rejected and messages that name the source.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "core/status.hpp"

namespace sketchmimic {

/// Nesting every reader allows by default: our files nest 6 levels at most,
/// and a value nested 100,000 deep would overflow the stack when a message
/// quotes it (or when it is destroyed).
inline constexpr int kJsonMaxDepth = 64;

/// Parses text as JSON. Errors: "source: parse error at line L, column C: ...",
/// "source: number 1e999 is out of range", "source: duplicate key "k"", and
/// "source: nested deeper than the reader's limit of N levels" (the
/// top-level value is level 1).
Expected<nlohmann::json> ParseJson(const std::string& text, const std::string& source, int max_depth = kJsonMaxDepth);

/// An integer field in [min, max]: nlohmann reads 4294967312 as an int of 16,
/// so this reads it whole and refuses what does not fit. Fractions, strings
/// and out-of-range values give "source: field: expected an integer in
/// [min, max], got V".
Expected<long long> JsonInteger(const nlohmann::json& value, const std::string& where, long long min, long long max);

/// Keys every reader accepts as free text: "_...", "comment", "source", "notes".
bool IsFreeTextKey(const std::string& key);

/// A JSON value for a message: its text, cut to about 60 characters (a
/// container is not written out past that).
std::string ShownJson(const nlohmann::json& value);

/// True for a non-empty string of at most `max_chars` without control characters
/// (names and paths that go into one-line messages).
bool IsOneLineName(const nlohmann::json& value, size_t max_chars);

/// Runs a reader body; a nlohmann or standard exception thrown inside becomes
/// kInvalidInput naming the source (a backstop: readers check types first).
template <typename Fn>
auto GuardJsonReader(const std::string& source, Fn&& body) -> decltype(body()) {
  try {
    return body();
  } catch (const nlohmann::json::exception& e) {
    std::string what = e.what();
    const size_t pos = what.find("] ");
    return InvalidInput(source + ": " + (pos == std::string::npos ? what : what.substr(pos + 2)));
  } catch (const std::exception& e) {
    return InvalidInput(source + ": cannot read: " + e.what());
  }
}

}  // namespace sketchmimic
