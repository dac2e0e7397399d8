#include "io/collision_pairs_io.hpp"

#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>

#include "core/file_util.hpp"
#include "core/guard.hpp"
#include "io/json_util.hpp"

namespace sketchmimic {

namespace {

using nlohmann::json;

constexpr int kMaxDepth = 16;  // the format needs 3 levels
constexpr size_t kMaxNameChars = 200;
const char* const kReasons[] = {"adjacent", "default", "always", "never", "user"};

// A whole number in [0, max].
bool IsCount(const json& v, uint64_t max) {
  if (v.is_number_unsigned()) return v.get<uint64_t>() <= max;
  return v.is_number_integer() && v.get<int64_t>() >= 0 && static_cast<uint64_t>(v.get<int64_t>()) <= max;
}

// Entry `index` of "disabled".
Expected<DisabledPair> ParsePair(const json& e, size_t index, const std::string& source) {
  const std::string where = source + ": disabled[" + std::to_string(index) + "]";
  if (!e.is_object()) {
    return InvalidInput(where + ": expected {\"a\": link, \"b\": link, \"reason\": ...}, got " + ShownJson(e));
  }
  for (auto it = e.begin(); it != e.end(); ++it) {
    const std::string& key = it.key();
    if (key != "a" && key != "b" && key != "reason" && !IsFreeTextKey(key)) {
      return InvalidInput(where + ": unknown key " + ShownJson(key) + " (expected a, b, reason)");
    }
  }
  DisabledPair pair;
  for (auto [key, target] : {std::pair<const char*, std::string*>{"a", &pair.link_a}, {"b", &pair.link_b}}) {
    if (!e.contains(key)) return InvalidInput(where + ": missing \"" + key + "\" (a link name)");
    if (!IsOneLineName(e[key], kMaxNameChars)) {
      return InvalidInput(where + ": \"" + key + "\" must be a link name, got " + ShownJson(e[key]));
    }
    *target = e[key].get<std::string>();
  }
  if (pair.link_a == pair.link_b) return InvalidInput(where + ": pair lists link '" + pair.link_a + "' twice");
  pair.reason = "user";
  if (e.contains("reason")) {
    const json& r = e["reason"];
    if (std::none_of(std::begin(kReasons), std::end(kReasons), [&](const char* k) { return r == k; })) {
      return InvalidInput(where + ": reason must be \"adjacent\", \"default\", \"always\", \"never\" or \"user\", got " +
                          ShownJson(r));
    }
    pair.reason = r.get<std::string>();
  }
  return pair;
}

Status ParseHeader(const json& doc, const std::string& source, CollisionPairs& pairs) {
  for (auto it = doc.begin(); it != doc.end(); ++it) {
    const std::string& key = it.key();
    if (key != "robot" && key != "samples" && key != "seed" && key != "disabled" && !IsFreeTextKey(key)) {
      return InvalidInput(source + ": unknown key " + ShownJson(key) + " (expected robot, samples, seed, disabled)");
    }
  }
  if (doc.contains("robot")) {
    if (!IsOneLineName(doc["robot"], kMaxNameChars)) {
      return InvalidInput(source + ": \"robot\" must be the robot's name, got " + ShownJson(doc["robot"]));
    }
    pairs.robot = doc["robot"].get<std::string>();
  }
  if (doc.contains("samples")) {
    if (!IsCount(doc["samples"], std::numeric_limits<int>::max())) {
      return InvalidInput(source + ": \"samples\" must be a whole number >= 0, got " + ShownJson(doc["samples"]));
    }
    pairs.samples = doc["samples"].get<int>();
  }
  if (doc.contains("seed")) {
    if (!IsCount(doc["seed"], std::numeric_limits<unsigned>::max())) {
      return InvalidInput(source + ": \"seed\" must be a whole number in [0, 4294967295], got " +
                          ShownJson(doc["seed"]));
    }
    pairs.seed = doc["seed"].get<unsigned>();
  }
  return Status::Ok();
}

Expected<CollisionPairs> ParseCollisionPairsUnguarded(const std::string& text, const std::string& source) {
  auto parsed = ParseJson(text, source, kMaxDepth);
  if (!parsed.ok()) return parsed.status();
  const json doc = std::move(parsed).value();
  if (!doc.is_object()) return InvalidInput(source + ": expected a JSON object at the top level");
  CollisionPairs pairs;
  pairs.source_path = source;
  SM_RETURN_IF_ERROR(ParseHeader(doc, source, pairs));
  if (!doc.contains("disabled")) return InvalidInput(source + ": missing the \"disabled\" array");
  const json& list = doc["disabled"];
  if (!list.is_array()) return InvalidInput(source + ": \"disabled\" must be an array, got " + ShownJson(list));
  std::set<std::pair<std::string, std::string>> seen;  // (smaller, larger) name
  for (size_t i = 0; i < list.size(); ++i) {
    auto pair = ParsePair(list[i], i, source);
    if (!pair.ok()) return pair.status();
    const auto key = std::minmax(pair->link_a, pair->link_b);
    if (!seen.emplace(key.first, key.second).second) continue;  // listed before: merged
    pairs.disabled.push_back(std::move(pair).value());
  }
  return pairs;
}

}  // namespace

Expected<CollisionPairs> ParseCollisionPairs(const std::string& text, const std::string& source) {
  return GuardJsonReader(source, [&] { return ParseCollisionPairsUnguarded(text, source); });
}

Expected<CollisionPairs> ReadCollisionPairsFile(const std::string& path) {
  auto text = ReadFile(path, size_t(16) << 20);
  if (!text.ok()) return text.status();
  return ParseCollisionPairs(*text, path);
}

std::string CollisionPairsToJsonText(const CollisionPairs& pairs) {
  std::string text = "{\n";
  if (!pairs.robot.empty()) text += " \"robot\": " + json(pairs.robot).dump() + ",\n";
  text += " \"samples\": " + std::to_string(pairs.samples) + ",\n";
  text += " \"seed\": " + std::to_string(pairs.seed) + ",\n";
  text += " \"disabled\": [";
  for (size_t i = 0; i < pairs.disabled.size(); ++i) {
    const DisabledPair& p = pairs.disabled[i];
    const json entry = {{"a", p.link_a}, {"b", p.link_b}, {"reason", p.reason}};
    text += (i ? ",\n  " : "\n  ") + entry.dump(-1, ' ', false, json::error_handler_t::replace);
  }
  text += pairs.disabled.empty() ? "]\n}\n" : "\n ]\n}\n";
  return text;
}

Status WriteCollisionPairsFile(const CollisionPairs& pairs, const std::string& path) {
  return GuardApi("writing collision pairs", [&]() -> Status {
    return WriteFileAtomic(path, CollisionPairsToJsonText(pairs));
  });
}

std::string CollisionPairsPathFor(const std::string& urdf_path) {
  std::filesystem::path p(urdf_path);
  p.replace_extension(".collision.json");
  return p.string();
}

}  // namespace sketchmimic
