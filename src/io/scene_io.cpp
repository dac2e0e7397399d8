#include "io/scene_io.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "core/guard.hpp"
#include "io/json_util.hpp"

#include "io/file_util.hpp"

namespace sketchmimic {

namespace {

using nlohmann::json;

Status Field(const std::string& source, const std::string& field, const std::string& problem) {
  return InvalidInput(source + ": " + field + ": " + problem);
}

Expected<double> Number(const json& j, const std::string& source, const std::string& field) {
  if (!j.is_number()) return Field(source, field, "expected a number, got " + j.dump().substr(0, 40));
  const double v = j.get<double>();
  if (!std::isfinite(v)) return Field(source, field, "must be finite");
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

std::string Resolve(const std::string& path, const std::string& base_dir) {
  return path.empty() ? path : JoinPath(base_dir, path);
}

}  // namespace

namespace {
Expected<SceneFile> ParseSceneJsonUnguarded(const std::string& text, const std::string& source, const std::string& base_dir) {
  auto parsed = ParseJson(text, source);
  if (!parsed.ok()) return parsed.status();
  nlohmann::json doc = std::move(parsed).value();
  if (!doc.is_object()) return InvalidInput(source + ": expected a JSON object");
  if (doc.contains("format") && doc["format"] != "sketchmimic-scene") {
    return Field(source, "format", "expected \"sketchmimic-scene\", got " + doc["format"].dump());
  }
  SceneFile scene;
  if (!doc.contains("robot") || !doc["robot"].is_string() || doc["robot"].get<std::string>().empty()) {
    return Field(source, "robot", "missing (path of the robot's URDF)");
  }
  scene.robot = doc["robot"].get<std::string>();
  scene.robot_resolved = Resolve(scene.robot, base_dir);
  if (doc.contains("limits")) {
    if (!doc["limits"].is_string()) return Field(source, "limits", "expected a file path");
    scene.limits = doc["limits"].get<std::string>();
    scene.limits_resolved = Resolve(scene.limits, base_dir);
  }
  if (doc.contains("points")) {
    if (!doc["points"].is_array()) return Field(source, "points", "expected an array");
    for (size_t i = 0; i < doc["points"].size(); ++i) {
      const json& p = doc["points"][i];
      const std::string f = "points[" + std::to_string(i) + "]";
      if (!p.is_object() || !p.contains("link") || !p["link"].is_string()) return Field(source, f, "needs a \"link\" name");
      ScenePoint point;
      point.link = p["link"].get<std::string>();
      if (p.contains("offset")) {
        auto o = Vec3(p["offset"], source, f + ".offset");
        if (!o.ok()) return o.status();
        point.offset = *o;
      }
      if (p.contains("weight")) {
        auto w = Number(p["weight"], source, f + ".weight");
        if (!w.ok()) return w.status();
        if (*w < 0.0) return Field(source, f + ".weight", "must be >= 0");
        point.weight = *w;
      }
      if (p.contains("sketch")) {
        const json& s = p["sketch"];
        if (!s.is_array()) return Field(source, f + ".sketch", "expected [[t, x, y, z], ...]");
        point.sketch.source = source + " " + f;
        for (size_t k = 0; k < s.size(); ++k) {
          const std::string sf = f + ".sketch[" + std::to_string(k) + "]";
          if (!s[k].is_array() || s[k].size() != 4) return Field(source, sf, "expected [t, x, y, z]");
          double v[4];
          for (int c = 0; c < 4; ++c) {
            auto x = Number(s[k][c], source, sf);
            if (!x.ok()) return x.status();
            v[c] = *x;
          }
          point.sketch.t.push_back(v[0]);
          point.sketch.x.emplace_back(v[1], v[2], v[3]);
        }
        if (!point.sketch.t.empty()) SM_RETURN_IF_ERROR(ValidateSketch(point.sketch));
      }
      scene.points.push_back(std::move(point));
    }
  }
  if (doc.contains("solver")) {
    const json& s = doc["solver"];
    if (!s.is_object()) return Field(source, "solver", "expected an object");
    for (auto [key, target] : {std::pair<const char*, double*>{"alpha", &scene.alpha}, {"beta", &scene.beta},
                               {"gamma", &scene.gamma}}) {
      if (!s.contains(key)) continue;
      auto v = Number(s[key], source, std::string("solver.") + key);
      if (!v.ok()) return v.status();
      if (*v < 0.0) return Field(source, std::string("solver.") + key, "must be >= 0");
      *target = *v;
    }
    if (s.contains("control_points")) {
      if (!s["control_points"].is_number_integer() || s["control_points"].get<int>() < 4 ||
          s["control_points"].get<int>() > 1000) {
        return Field(source, "solver.control_points", "expected an integer in [4, 1000]");
      }
      scene.control_points = s["control_points"].get<int>();
    }
  }
  if (doc.contains("camera")) {
    const json& c = doc["camera"];
    SceneCamera camera;
    if (!c.is_object()) return Field(source, "camera", "expected an object");
    if (c.contains("target")) {
      auto t = Vec3(c["target"], source, "camera.target");
      if (!t.ok()) return t.status();
      camera.target = *t;
    }
    for (auto [key, target] : {std::pair<const char*, double*>{"distance", &camera.distance}, {"yaw", &camera.yaw},
                               {"pitch", &camera.pitch}}) {
      if (!c.contains(key)) continue;
      auto v = Number(c[key], source, std::string("camera.") + key);
      if (!v.ok()) return v.status();
      *target = *v;
    }
    if (!(camera.distance > 0.0)) return Field(source, "camera.distance", "must be > 0");
    scene.camera = camera;
  }
  if (doc.contains("joints")) {
    if (!doc["joints"].is_array()) return Field(source, "joints", "expected an array of numbers");
    for (size_t i = 0; i < doc["joints"].size(); ++i) {
      auto v = Number(doc["joints"][i], source, "joints[" + std::to_string(i) + "]");
      if (!v.ok()) return v.status();
      scene.joints.push_back(*v);
    }
  }
  if (doc.contains("result") && !doc["result"].is_null()) {
    const json& r = doc["result"];
    SceneResult result;
    try {
      result.joints = r.at("path").at("joints").get<std::vector<std::string>>();
      result.knots = r.at("path").at("knots").get<std::vector<double>>();
      result.control_points = r.at("path").at("control_points").get<std::vector<std::vector<double>>>();
      result.scaling = r.at("scaling").get<std::vector<double>>();
    } catch (const json::exception& e) {
      return Field(source, "result", std::string("malformed (") + e.what() + ")");
    }
    for (double v : result.scaling) {
      if (!std::isfinite(v) || v < 0.0) return Field(source, "result.scaling", "values must be finite and >= 0");
    }
    if (result.scaling.size() < 3) return Field(source, "result.scaling", "needs at least 3 nodes");
    scene.result = result;
  }
  return scene;
}
}  // namespace

Expected<SceneFile> ParseSceneJson(const std::string& text, const std::string& source, const std::string& base_dir) {
  return GuardJsonReader(source, [&] { return ParseSceneJsonUnguarded(text, source, base_dir); });
}

Expected<SceneFile> ReadSceneFile(const std::string& path) {
  auto text = ReadFile(path, size_t(512) << 20);
  if (!text.ok()) return text.status();
  return ParseSceneJson(*text, path, DirectoryOf(path));
}

std::string FormatSceneJson(const SceneFile& scene) {
  json doc;
  doc["format"] = "sketchmimic-scene";
  doc["version"] = 1;
  doc["robot"] = scene.robot;
  if (!scene.limits.empty()) doc["limits"] = scene.limits;
  json points = json::array();
  for (const ScenePoint& p : scene.points) {
    json jp;
    jp["link"] = p.link;
    jp["offset"] = {p.offset.x(), p.offset.y(), p.offset.z()};
    jp["weight"] = p.weight;
    json samples = json::array();
    for (size_t k = 0; k < p.sketch.size(); ++k) {
      samples.push_back({p.sketch.t[k], p.sketch.x[k].x(), p.sketch.x[k].y(), p.sketch.x[k].z()});
    }
    jp["sketch"] = samples;
    points.push_back(jp);
  }
  doc["points"] = points;
  doc["solver"] = {{"alpha", scene.alpha}, {"beta", scene.beta}, {"gamma", scene.gamma},
                   {"control_points", scene.control_points}};
  if (scene.camera) {
    const SceneCamera& c = *scene.camera;
    doc["camera"] = {{"target", {c.target.x(), c.target.y(), c.target.z()}},
                     {"distance", c.distance},
                     {"yaw", c.yaw},
                     {"pitch", c.pitch}};
  }
  if (!scene.joints.empty()) doc["joints"] = scene.joints;
  if (scene.result) {
    const SceneResult& r = *scene.result;
    doc["result"] = {{"path", {{"joints", r.joints}, {"degree", 3}, {"knots", r.knots}, {"control_points", r.control_points}}},
                     {"scaling", r.scaling}};
  }
  return doc.dump(1) + "\n";
}

Status WriteSceneFile(const std::string& path, const SceneFile& scene) {
  return GuardApi("writing a scene", [&]() -> Status {
    return WriteFileAtomic(path, FormatSceneJson(scene));
  });
}

SceneResult MakeSceneResult(const std::vector<std::string>& joint_names, const Trajectory& trajectory) {
  SceneResult r;
  const JointPath& jp = trajectory.path;
  r.joints = joint_names;
  r.knots = jp.basis.knots();
  for (int i = 0; i < jp.control_points.rows(); ++i) {
    r.control_points.emplace_back(jp.nq());
    for (int j = 0; j < jp.nq(); ++j) r.control_points.back()[j] = jp.control_points(i, j);
  }
  r.scaling = trajectory.scaling.x();
  return r;
}

}  // namespace sketchmimic
