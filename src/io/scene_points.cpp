#include "io/scene_points.hpp"

#include <algorithm>
#include <cmath>

#include "core/text.hpp"
#include "io/json_util.hpp"

namespace sketchmimic {

using nlohmann::json;

namespace scene_json {

Status Field(const std::string& source, const std::string& field, const std::string& problem) {
  return InvalidInput(source + ": " + field + ": " + problem);
}

Expected<double> Number(const json& j, const std::string& source, const std::string& field, double max_magnitude) {
  if (!j.is_number()) return Field(source, field, "expected a number, got " + ShownJson(j));
  const double v = j.get<double>();
  if (!std::isfinite(v)) return Field(source, field, "must be finite");
  if (std::abs(v) > max_magnitude) {
    return Field(source, field, FormatNumber(v) + " is out of range (|v| <= " + FormatNumber(max_magnitude) + ")");
  }
  return v;
}

Expected<Eigen::Vector3d> Vec3(const json& j, const std::string& source, const std::string& field) {
  if (!j.is_array() || j.size() != 3) return Field(source, field, "expected [x, y, z]");
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) {
    auto x = Number(j[i], source, field);
    if (!x.ok()) return x.status();
    v[i] = *x;
  }
  return v;
}

}  // namespace scene_json

namespace {

using scene_json::Field;
using scene_json::Number;
using scene_json::Vec3;

// "sketch": [[t, x, y, z], ...] (f names the entry that holds it).
Status ParseStroke(const json& p, const std::string& source, const std::string& f, Sketch& stroke) {
  if (!p.contains("sketch")) return Status::Ok();
  const json& s = p["sketch"];
  if (!s.is_array()) return Field(source, f + ".sketch", "expected [[t, x, y, z], ...]");
  stroke.source = source + " " + f;
  for (size_t k = 0; k < s.size(); ++k) {
    const std::string sf = f + ".sketch[" + std::to_string(k) + "]";
    if (!s[k].is_array() || s[k].size() != 4) return Field(source, sf, "expected [t, x, y, z]");
    double v[4];
    for (int c = 0; c < 4; ++c) {
      auto x = Number(s[k][c], source, sf, 1e300);  // ValidateSketch bounds times and positions
      if (!x.ok()) return x.status();
      v[c] = *x;
    }
    stroke.t.push_back(v[0]);
    stroke.x.emplace_back(v[1], v[2], v[3]);
  }
  if (!stroke.t.empty()) SM_RETURN_IF_ERROR(ValidateSketch(stroke));
  return Status::Ok();
}

// One entry of "points": its link name goes to `link`, the rest into `point`.
Status ParsePoint(const json& p, const std::string& source, const std::string& f, MimicTarget& point,
                  std::string& link) {
  if (!p.is_object() || !p.contains("link") || !p["link"].is_string()) return Field(source, f, "needs a \"link\" name");
  link = p["link"].get<std::string>();
  if (p.contains("offset")) {
    auto o = Vec3(p["offset"], source, f + ".offset");
    if (!o.ok()) return o.status();
    point.point.offset = *o;
  }
  if (p.contains("weight")) {
    auto w = Number(p["weight"], source, f + ".weight", 1e6);
    if (!w.ok()) return w.status();
    if (*w < 0.0) return Field(source, f + ".weight", "must be >= 0");
    point.weight = *w;
  }
  return ParseStroke(p, source, f, point.stroke);
}

// An entry's "pins": [{"sample": i, "time": seconds}, ...] (solve/pins.hpp).
Status ParsePins(const json& p, const std::string& source, const std::string& f, int target, size_t samples,
                 std::vector<PosePin>& pins) {
  if (!p.is_object() || !p.contains("pins")) return Status::Ok();
  const json& list = p["pins"];
  if (!list.is_array()) return Field(source, f + ".pins", "expected [{\"sample\": i, \"time\": seconds}, ...]");
  for (size_t k = 0; k < list.size(); ++k) {
    const std::string pf = f + ".pins[" + std::to_string(k) + "]";
    if (!list[k].is_object() || !list[k].contains("sample") || !list[k].contains("time")) {
      return Field(source, pf, "expected {\"sample\": i, \"time\": seconds}");
    }
    const json& sample = list[k]["sample"];
    if (!sample.is_number_integer() || sample.get<long long>() < 0 ||
        sample.get<long long>() >= static_cast<long long>(samples)) {
      return Field(source, pf + ".sample",
                   samples == 0 ? std::string("the point has no stroke to pin")
                                : "must be a sample of the point's stroke, 0.." + std::to_string(samples - 1));
    }
    auto time = Number(list[k]["time"], source, pf + ".time", 1e6);
    if (!time.ok()) return time.status();
    if (*time < 0.0) return Field(source, pf + ".time", "must be >= 0 s");
    pins.push_back(PosePin{target, static_cast<int>(sample.get<long long>()), *time});
  }
  return Status::Ok();
}

// A point's "takes": the active one by name and place, the others with their
// strokes and pins; names unique, exactly one active.
Status ParseTakes(const json& p, const std::string& source, const std::string& f, int point,
                  std::vector<StrokeTake>& takes) {
  if (!p.contains("takes")) return Status::Ok();
  const json& list = p["takes"];
  const std::string tf = f + ".takes";
  if (!list.is_array()) return Field(source, tf, "expected [{\"name\": \"take 1\", \"sketch\": [...]}, ...]");
  std::vector<StrokeTake> parsed;
  int active = 0;
  for (size_t k = 0; k < list.size(); ++k) {
    const std::string ef = tf + "[" + std::to_string(k) + "]";
    const json& e = list[k];
    if (!e.is_object()) return Field(source, ef, "expected {\"name\": \"...\", \"sketch\": [...]}");
    for (auto it = e.begin(); it != e.end(); ++it) {
      if (it.key() != "name" && it.key() != "active" && it.key() != "sketch" && it.key() != "pins") {
        return Field(source, ef, "unknown key \"" + Ellipsize(it.key()) + "\" (expected name, active, sketch or pins)");
      }
    }
    StrokeTake take;
    take.point = point;
    if (!e.contains("name") || !IsOneLineName(e["name"], kMaxTakeName)) {
      return Field(source, ef + ".name", "expected a name of one line, at most " + std::to_string(kMaxTakeName) + " characters");
    }
    take.name = e["name"].get<std::string>();
    for (const StrokeTake& other : parsed) {
      if (other.name == take.name) return Field(source, ef + ".name", "a second take named '" + take.name + "'");
    }
    if (e.contains("active")) {
      if (!e["active"].is_boolean()) return Field(source, ef + ".active", "expected true or false");
      take.active = e["active"].get<bool>();
    }
    if (take.active) {
      ++active;
      if (e.contains("sketch") || e.contains("pins")) {
        return Field(source, ef, "the active take's stroke and pins are the point's own: give it only a name");
      }
    } else {
      SM_RETURN_IF_ERROR(ParseStroke(e, source, ef, take.stroke));
      if (take.stroke.size() < 2) return Field(source, ef + ".sketch", "a take needs a stroke of at least 2 samples");
      SM_RETURN_IF_ERROR(ParsePins(e, source, ef, point, take.stroke.size(), take.pins));
    }
    parsed.push_back(std::move(take));
  }
  if (!parsed.empty() && active != 1) {
    return Field(source, tf, std::to_string(active) + " takes are active: exactly one is (the point's own stroke)");
  }
  takes.insert(takes.end(), parsed.begin(), parsed.end());
  return Status::Ok();
}

json StrokeJson(const Sketch& stroke) {
  json samples = json::array();
  for (size_t k = 0; k < stroke.size(); ++k) {
    samples.push_back({stroke.t[k], stroke.x[k].x(), stroke.x[k].y(), stroke.x[k].z()});
  }
  return samples;
}

json PinsJson(const std::vector<PosePin>& pins, int target) {
  json out = json::array();
  for (const PosePin& pin : pins) {
    if (pin.target == target) out.push_back({{"sample", pin.sample}, {"time", pin.time}});
  }
  return out;
}

}  // namespace

Status ParseScenePoint(const json& p, const std::string& source, int index, SceneFile& scene, std::string& link) {
  const std::string f = "points[" + std::to_string(index) + "]";
  MimicTarget& point = scene.points[index];
  SM_RETURN_IF_ERROR(ParsePoint(p, source, f, point, link));
  SM_RETURN_IF_ERROR(ParsePins(p, source, f, index, point.stroke.size(), scene.pins));
  SM_RETURN_IF_ERROR(ParseTakes(p, source, f, index, scene.takes));
  return Status::Ok();
}

json ScenePointToJson(const SceneFile& scene, int index) {
  const MimicTarget& p = scene.points[index];
  json jp;
  jp["link"] = scene.model->links()[p.point.link].name;
  jp["offset"] = {p.point.offset.x(), p.point.offset.y(), p.point.offset.z()};
  jp["weight"] = p.weight;
  jp["sketch"] = StrokeJson(p.stroke);
  const json pins = PinsJson(scene.pins, index);
  if (!pins.empty()) jp["pins"] = pins;
  json takes = json::array();
  for (const StrokeTake& take : scene.takes) {
    if (take.point != index) continue;
    json jt = {{"name", take.name}};
    if (take.active) {
      jt["active"] = true;
    } else {
      jt["sketch"] = StrokeJson(take.stroke);
      const json take_pins = PinsJson(take.pins, index);
      if (!take_pins.empty()) jt["pins"] = take_pins;
    }
    takes.push_back(jt);
  }
  if (!takes.empty()) jp["takes"] = takes;
  return jp;
}

}  // namespace sketchmimic
