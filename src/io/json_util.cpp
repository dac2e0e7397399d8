#include "io/json_util.hpp"

#include <set>
#include <vector>

namespace sketchmimic {

Expected<nlohmann::json> ParseJson(const std::string& text, const std::string& source) {
  using json = nlohmann::json;
  std::vector<std::set<std::string>> keys;  // one set per open object
  std::string duplicate;
  const json::parser_callback_t callback = [&](int, json::parse_event_t event, json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start:
        keys.emplace_back();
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
    if (!duplicate.empty()) return InvalidInput(source + ": duplicate key \"" + duplicate + "\"");
    return doc;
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
