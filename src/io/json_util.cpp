#include "io/json_util.hpp"

#include <algorithm>
#include <set>
#include <vector>

#include "core/text.hpp"

namespace sketchmimic {

namespace {

// Thrown by the parser callback to stop at the first value nested too deep.
struct TooDeep {};

}  // namespace

bool IsFreeTextKey(const std::string& key) {
  return key.rfind('_', 0) == 0 || key == "comment" || key == "source" || key == "notes";
}

std::string ShownJson(const nlohmann::json& value) {
  // A big container is summarized rather than written out whole.
  if ((value.is_array() || value.is_object()) && value.size() > 16) {
    return std::string(value.is_array() ? "an array of " : "an object of ") + std::to_string(value.size()) +
           (value.is_array() ? " values" : " keys");
  }
  if (value.is_string() && value.get_ref<const std::string&>().size() > 200) {
    return "\"" + Ellipsize(value.get_ref<const std::string&>(), 50) + "\"";
  }
  const std::string text = value.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  return text.size() <= 60 ? text : text.substr(0, 57) + "...";
}

Expected<long long> JsonInteger(const nlohmann::json& value, const std::string& where, long long min, long long max) {
  const auto refuse = [&] {
    return InvalidInput(where + ": expected an integer in [" + std::to_string(min) + ", " + std::to_string(max) +
                        "], got " + ShownJson(value));
  };
  if (value.is_number_unsigned()) {
    const auto v = value.get<unsigned long long>();
    if (v > static_cast<unsigned long long>(max)) return refuse();
    return static_cast<long long>(v);
  }
  if (!value.is_number_integer()) return refuse();
  const auto v = value.get<long long>();
  if (v < min || v > max) return refuse();
  return v;
}

bool IsOneLineName(const nlohmann::json& value, size_t max_chars) {
  if (!value.is_string()) return false;
  const std::string& s = value.get_ref<const std::string&>();
  if (s.empty() || s.size() > max_chars) return false;
  return std::none_of(s.begin(), s.end(), [](char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7f; });
}

Expected<nlohmann::json> ParseJson(const std::string& text, const std::string& source, int max_depth) {
  using json = nlohmann::json;
  std::vector<std::set<std::string>> keys;  // one set per open object
  std::string duplicate;
  // `depth` counts the containers open around the event's value (0 at the top level).
  const json::parser_callback_t callback = [&](int depth, json::parse_event_t event, json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start:
        if (max_depth > 0 && depth >= max_depth) throw TooDeep{};
        keys.emplace_back();
        break;
      case json::parse_event_t::array_start:
        if (max_depth > 0 && depth >= max_depth) throw TooDeep{};
        break;
      case json::parse_event_t::object_end:
        if (!keys.empty()) keys.pop_back();
        break;
      case json::parse_event_t::key:
        if (!keys.empty() && parsed.is_string() && !keys.back().insert(parsed.get<std::string>()).second &&
            duplicate.empty()) {
          duplicate = parsed.get<std::string>();
        }
        break;
      default:
        break;
    }
    return true;
  };
  try {
    json doc = json::parse(text, callback);
    if (!duplicate.empty()) return InvalidInput(source + ": duplicate key \"" + Ellipsize(duplicate) + "\"");
    return doc;
  } catch (const TooDeep&) {
    return InvalidInput(source + ": nested deeper than the reader's limit of " + std::to_string(max_depth) + " levels");
  } catch (const json::parse_error& e) {
    std::string what = e.what();
    const size_t pos = what.find("] ");
    return InvalidInput(source + ": " + (pos == std::string::npos ? what : what.substr(pos + 2)));
  } catch (const json::out_of_range& e) {
    std::string what = e.what();
    const size_t quote = what.find('\'');
    const size_t end = quote == std::string::npos ? quote : what.find('\'', quote + 1);
    if (end != std::string::npos) {
      return InvalidInput(source + ": number " + what.substr(quote + 1, end - quote - 1) + " is out of range");
    }
    return InvalidInput(source + ": " + what);
  } catch (const json::exception& e) {
    return InvalidInput(source + ": " + std::string(e.what()));
  }
}

}  // namespace sketchmimic
