// JSON parsing for the readers: nlohmann::json without exceptions escaping,
// with duplicate keys rejected and messages that name the source.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "core/status.hpp"

namespace sketchmimic {

/// Parses text as JSON. Errors: "source: parse error at line L, column C: ...",
/// "source: number 1e999 is out of range", "source: duplicate key "k"".
Expected<nlohmann::json> ParseJson(const std::string& text, const std::string& source);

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
