#include "io/scene_io.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "core/file_util.hpp"
#include "core/guard.hpp"
#include "core/text.hpp"
#include "io/json_util.hpp"
#include "io/obstacles_json.hpp"
#include "io/robot_loader.hpp"
#include "io/scene_points.hpp"

namespace sketchmimic {

namespace {

using nlohmann::json;

using scene_json::Field;
using scene_json::kMaxMagnitude;
using scene_json::Number;
using scene_json::Vec3;

std::string Resolve(const std::string& path, const std::string& base_dir) {
  return path.empty() ? path : JoinPath(base_dir, path);
}

// Loads the scene's robot and resolves the points' links against it.
Status LoadSceneRobot(const std::string& source, const std::vector<std::string>& links, SceneFile& scene) {
  RobotLoadOptions load;
  load.limits_path = scene.limits_resolved;
  auto robot = LoadRobot(scene.robot_resolved, load);
  if (!robot.ok()) return Status(robot.status().code(), source + ": " + robot.status().message());
  scene.model = *robot;
  for (size_t i = 0; i < links.size(); ++i) {
    const auto link = scene.model->FindLink(links[i]);
    if (!link) {
      return InvalidInput(source + ": points[" + std::to_string(i) + "]: point on unknown link '" + Ellipsize(links[i]) +
                          "'");
    }
    scene.points[i].point.link = *link;
  }
  // Allowed contacts name links or the scene's obstacles (or its floor), as
  // the CLI's --allow-contact must; obstacles never take a link's name.
  if (!scene.collision) return Status::Ok();
  const CollisionSettings& c = *scene.collision;
  for (const Obstacle& o : c.obstacles) {
    if (scene.model->FindLink(o.name)) {
      return InvalidInput(source + ": collision.obstacles: obstacle '" + Ellipsize(o.name) +
                          "' has the name of a link of robot '" + scene.model->name() + "': give it another name");
    }
  }
  for (const std::string& link : c.stance.links) {
    if (!scene.model->FindLink(link)) {
      return Field(source, "collision.stance.links",
                   "robot '" + scene.model->name() + "' has no link '" + Ellipsize(link) + "'");
    }
  }
  for (size_t i = 0; i < c.allowed.size(); ++i) {
    const DisabledPair& pair = c.allowed[i];
    const std::string field = "collision.allow[" + std::to_string(i) + "]";
    if (pair.link_a == pair.link_b) return Field(source, field, "names '" + Ellipsize(pair.link_a) + "' twice");
    for (const std::string* name : {&pair.link_a, &pair.link_b}) {
      const bool known = scene.model->FindLink(*name) || *name == "floor" ||
                         std::any_of(c.obstacles.begin(), c.obstacles.end(),
                                     [&](const Obstacle& o) { return o.name == *name; });
      if (!known) {
        return Field(source, field, "robot '" + scene.model->name() + "' has no link and the scene no obstacle named '" +
                                        Ellipsize(*name) + "'");
      }
    }
  }
  return Status::Ok();
}

}  // namespace

namespace {


// "timeline": {"markers": [{"time": seconds, "name": "..."}, ...]}.
Status ParseMarkers(const json& list, const std::string& source, std::vector<TimelineMarker>& markers) {
  if (!list.is_array()) return Field(source, "timeline.markers", "expected [{\"time\": seconds, \"name\": \"...\"}, ...]");
  for (size_t k = 0; k < list.size(); ++k) {
    const std::string f = "timeline.markers[" + std::to_string(k) + "]";
    if (!list[k].is_object() || !list[k].contains("time")) return Field(source, f, "expected {\"time\": seconds, \"name\": \"...\"}");
    auto time = Number(list[k]["time"], source, f + ".time", 1e6);
    if (!time.ok()) return time.status();
    if (*time < 0.0) return Field(source, f + ".time", "must be >= 0 s");
    TimelineMarker m{*time, ""};
    if (list[k].contains("name")) {
      if (!list[k]["name"].is_string()) return Field(source, f + ".name", "expected a string");
      m.name = list[k]["name"].get<std::string>();
      if (m.name.size() > kMaxMarkerName) {
        return Field(source, f + ".name", "longer than " + std::to_string(kMaxMarkerName) + " characters");
      }
    }
    markers.push_back(std::move(m));
  }
  return Status::Ok();
}

Status ParseSolver(const json& s, const std::string& source, SceneFile& scene) {
  if (!s.is_object()) return Field(source, "solver", "expected an object");
  SolveSettings& settings = scene.settings;
  for (auto [key, target] : {std::pair<const char*, double*>{"alpha", &settings.alpha}, {"beta", &settings.beta},
                             {"gamma", &settings.gamma}}) {
    if (!s.contains(key)) continue;
    auto v = Number(s[key], source, std::string("solver.") + key, 1e12);
    if (!v.ok()) return v.status();
    if (*v < 0.0) return Field(source, std::string("solver.") + key, "must be >= 0");
    *target = *v;
  }
  if (s.contains("control_points")) {
    auto k = JsonInteger(s["control_points"], source + ": solver.control_points", 0, 1000);
    if (!k.ok() || (*k != 0 && *k < 4)) {
      return Field(source, "solver.control_points",
                   "expected 0 (automatic) or an integer in [4, 1000], got " + ShownJson(s["control_points"]));
    }
    settings.control_points = static_cast<int>(*k);
  }
  if (s.contains("limit_scale")) {
    auto v = Number(s["limit_scale"], source, "solver.limit_scale");
    if (!v.ok()) return v.status();
    if (!(*v > 0.0 && *v <= 1.0)) return Field(source, "solver.limit_scale", "must be in (0, 1]");
    settings.limit_scale = *v;
  }
  if (s.contains("jerk_limits")) {
    if (!s["jerk_limits"].is_boolean()) return Field(source, "solver.jerk_limits", "expected true or false");
    settings.jerk_limits = s["jerk_limits"].get<bool>();
  }
  if (s.contains("tempo")) {
    const json& t = s["tempo"];
    if (t == "relative" || t == "sketch") {
      settings.tempo = t == "sketch" ? Tempo::kSketch : Tempo::kRelative;
    } else {
      return Field(source, "solver.tempo", "expected \"relative\" or \"sketch\"");
    }
  }
  if (s.contains("method")) {
    const json& m = s["method"];
    if (m != "decoupled" && m != "decoupled+") return Field(source, "solver.method", "expected \"decoupled\" or \"decoupled+\"");
    settings.time_aware = m == "decoupled+";
  }
  if (s.contains("align")) {
    const auto a = s["align"].is_string() ? StrokeAlignmentFromKey(s["align"].get<std::string>()) : std::nullopt;
    if (!a) return Field(source, "solver.align", "expected \"hold\", \"stretch\" or \"trim\"");
    settings.align = *a;
  }
  // What the fields allow one by one may still be refused together (beta and gamma both 0).
  if (const Status valid = ValidateSettings(scene.settings); !valid.ok()) {
    return Field(source, "solver", valid.message());
  }
  return Status::Ok();
}

// "stance": {"links": ["left_foot", ...], "friction": 0.7, "zmp_margin": 0.02, "balance": true}.
Expected<StanceSettings> ParseStance(const json& s, const std::string& source) {
  if (!s.is_object()) return Field(source, "collision.stance", "expected an object");
  StanceSettings out;
  for (auto it = s.begin(); it != s.end(); ++it) {
    const std::string& key = it.key();
    if (key != "links" && key != "friction" && key != "zmp_margin" && key != "balance") {
      return Field(source, "collision.stance",
                   "unknown key \"" + key + "\" (expected links, friction, zmp_margin, balance)");
    }
  }
  if (!s.contains("links") || !s["links"].is_array() || s["links"].empty()) {
    return Field(source, "collision.stance.links", "expected an array of link names");
  }
  for (const json& l : s["links"]) {
    if (!l.is_string() || l.get<std::string>().empty()) {
      return Field(source, "collision.stance.links", "expected link names, got " + Ellipsize(l.dump()));
    }
    out.links.push_back(l.get<std::string>());
  }
  for (auto [key, target] : {std::pair<const char*, double*>{"friction", &out.friction}, {"zmp_margin", &out.margin}}) {
    if (!s.contains(key)) continue;
    auto v = Number(s[key], source, std::string("collision.stance.") + key);
    if (!v.ok()) return v.status();
    *target = *v;
  }
  if (s.contains("balance")) {
    if (!s["balance"].is_boolean()) return Field(source, "collision.stance.balance", "expected true or false");
    out.balance = s["balance"].get<bool>();
  }
  if (Status st = ValidateStanceSettings(out); !st.ok()) return Field(source, "collision.stance", st.message());
  return out;
}

Expected<CollisionSettings> ParseCollision(const json& c, const std::string& source, const std::string& base_dir) {
  if (!c.is_object()) return Field(source, "collision", "expected an object");
  CollisionSettings out;
  for (auto it = c.begin(); it != c.end(); ++it) {
    const std::string& key = it.key();
    if (key != "self" && key != "floor" && key != "margin" && key != "obstacles" && key != "allow" && key != "stance") {
      return Field(source, "collision",
                   "unknown key \"" + key + "\" (expected self, floor, margin, obstacles, allow, stance)");
    }
  }
  for (auto [key, target] : {std::pair<const char*, bool*>{"self", &out.self}, {"floor", &out.floor}}) {
    if (!c.contains(key)) continue;
    if (!c[key].is_boolean()) return Field(source, std::string("collision.") + key, "expected true or false");
    *target = c[key].get<bool>();
  }
  if (c.contains("margin")) {
    auto v = Number(c["margin"], source, "collision.margin");
    if (!v.ok()) return v.status();
    if (!(*v >= 0.0 && *v <= 1.0)) return Field(source, "collision.margin", "must be in [0, 1] m");
    out.margin = *v;
  }
  if (c.contains("obstacles")) {
    auto obstacles = ObstaclesFromJson(c["obstacles"], source + ": collision", base_dir);
    if (!obstacles.ok()) return obstacles.status();
    out.obstacles = std::move(*obstacles);
  }
  if (c.contains("allow")) {
    const json& allow = c["allow"];
    if (!allow.is_array()) return Field(source, "collision.allow", "expected an array of [name, name] pairs");
    for (size_t i = 0; i < allow.size(); ++i) {
      const json& pair = allow[i];
      const std::string field = "collision.allow[" + std::to_string(i) + "]";
      if (!pair.is_array() || pair.size() != 2 || !pair[0].is_string() || !pair[1].is_string() ||
          pair[0].get<std::string>().empty() || pair[1].get<std::string>().empty()) {
        return Field(source, field, "expected two names, [\"link\", \"link or obstacle\"]");
      }
      out.allowed.push_back({pair[0].get<std::string>(), pair[1].get<std::string>(), "scene"});
    }
  }
  if (c.contains("stance")) {
    auto stance = ParseStance(c["stance"], source);
    if (!stance.ok()) return stance.status();
    out.stance = std::move(*stance);
  }
  return out;
}

Expected<SceneAudio> ParseAudio(const json& a, const std::string& source, const std::string& base_dir) {
  if (!a.is_object()) return Field(source, "audio", "expected an object");
  for (auto it = a.begin(); it != a.end(); ++it) {
    const std::string& key = it.key();
    if (key != "file" && key != "offset" && key != "bpm" && key != "beat_phase") {
      return Field(source, "audio", "unknown key \"" + key + "\" (expected file, offset, bpm, beat_phase)");
    }
  }
  SceneAudio audio;
  if (a.contains("file")) {
    if (!a["file"].is_string()) return Field(source, "audio.file", "expected the path of an audio file");
    audio.file = a["file"].get<std::string>();
    if (!audio.file.empty()) audio.file_resolved = Resolve(audio.file, base_dir);
  }
  for (auto [key, target] : {std::pair<const char*, double*>{"offset", &audio.offset}, {"bpm", &audio.beats.bpm},
                             {"beat_phase", &audio.beats.phase}}) {
    if (!a.contains(key)) continue;
    auto v = Number(a[key], source, std::string("audio.") + key);
    if (!v.ok()) return v.status();
    *target = *v;
  }
  if (!(std::abs(audio.offset) <= kMaxAudioSeconds)) {
    return Field(source, "audio.offset", "must be within " + std::to_string(static_cast<int>(kMaxAudioSeconds)) + " s");
  }
  if (!ValidateBeatGrid(audio.beats).ok()) {
    return Field(source, "audio.bpm", "must be 0 (no beat grid) or in [1, 1000] beats a minute");
  }
  return audio;
}

Expected<SceneCamera> ParseCamera(const json& c, const std::string& source) {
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
    auto v = Number(c[key], source, std::string("camera.") + key, std::string(key) == "distance" ? 1e5 : 1e3);
    if (!v.ok()) return v.status();
    *target = *v;
  }
  if (!(camera.distance > 0.0)) return Field(source, "camera.distance", "must be > 0");
  if (c.contains("orthographic")) {
    if (!c["orthographic"].is_boolean()) return Field(source, "camera.orthographic", "expected true or false");
    camera.orthographic = c["orthographic"].get<bool>();
  }
  return camera;
}

Expected<SceneResult> ParseResult(const json& r, const std::string& source) {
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
  const std::string kind = r.contains("kind") && r["kind"].is_string() ? r["kind"].get<std::string>() : "";
  if (r.contains("kind") && kind != "smooth" && kind != "piecewise_linear") {
    return Field(source, "result.kind", "expected \"smooth\" or \"piecewise_linear\", got " + ShownJson(r["kind"]));
  }
  if (kind == "smooth") {
    try {
      result.profile = r.at("profile").get<std::vector<double>>();
    } catch (const json::exception& e) {
      return Field(source, "result.profile", std::string("malformed (") + e.what() + ")");
    }
    for (double v : result.profile) {
      if (!std::isfinite(v) || v < 0.0) return Field(source, "result.profile", "values must be finite and >= 0");
    }
    if (result.profile.size() < static_cast<size_t>(kMinSmoothSegments)) {
      return Field(source, "result.profile", "needs at least " + std::to_string(kMinSmoothSegments) + " coefficients");
    }
    if (result.profile.size() + 1 != result.scaling.size()) {
      return Field(source, "result.profile", "needs one coefficient per segment of \"scaling\"");
    }
  }
  return result;
}

Expected<SceneFile> ParseSceneJsonUnguarded(const std::string& text, const std::string& source, const std::string& base_dir) {
  auto parsed = ParseJson(text, source);
  if (!parsed.ok()) return parsed.status();
  nlohmann::json doc = std::move(parsed).value();
  if (!doc.is_object()) return InvalidInput(source + ": expected a JSON object");
  if (doc.contains("format") && doc["format"] != "sketchmimic-scene") {
    return Field(source, "format", "expected \"sketchmimic-scene\", got " + ShownJson(doc["format"]));
  }
  SceneFile scene;
  if (!doc.contains("robot")) return Field(source, "robot", "missing (path of the robot's URDF)");
  if (!doc["robot"].is_string() || doc["robot"].get<std::string>().empty()) {
    return Field(source, "robot", "expected the path of the robot's URDF, got " + ShownJson(doc["robot"]));
  }
  scene.robot = doc["robot"].get<std::string>();
  scene.robot_resolved = Resolve(scene.robot, base_dir);
  if (doc.contains("limits")) {
    if (!doc["limits"].is_string()) return Field(source, "limits", "expected a file path");
    scene.limits = doc["limits"].get<std::string>();
    scene.limits_resolved = Resolve(scene.limits, base_dir);
  }
  std::vector<std::string> links;  // of the points, resolved once the robot is loaded
  if (doc.contains("points")) {
    if (!doc["points"].is_array()) return Field(source, "points", "expected an array");
    for (size_t i = 0; i < doc["points"].size(); ++i) {
      scene.points.emplace_back();
      links.emplace_back();
      const std::string f = "points[" + std::to_string(i) + "]";
      SM_RETURN_IF_ERROR(ParseScenePoint(doc["points"][i], source, static_cast<int>(i), scene, links.back()));
    }
  }
  if (doc.contains("solver")) SM_RETURN_IF_ERROR(ParseSolver(doc["solver"], source, scene));
  if (doc.contains("camera")) {
    auto camera = ParseCamera(doc["camera"], source);
    if (!camera.ok()) return camera.status();
    scene.camera = *camera;
  }
  if (doc.contains("collision")) {
    auto collision = ParseCollision(doc["collision"], source, base_dir);
    if (!collision.ok()) return collision.status();
    scene.collision = std::move(*collision);
  }
  if (doc.contains("audio")) {
    auto audio = ParseAudio(doc["audio"], source, base_dir);
    if (!audio.ok()) return audio.status();
    scene.audio = std::move(*audio);
  }
  if (doc.contains("timeline")) {
    const json& tl = doc["timeline"];
    if (!tl.is_object()) return Field(source, "timeline", "expected an object");
    for (auto it = tl.begin(); it != tl.end(); ++it) {
      if (it.key() != "frame_rate" && it.key() != "markers") {
        return Field(source, "timeline", "unknown key \"" + it.key() + "\" (expected frame_rate or markers)");
      }
    }
    if (tl.contains("markers")) SM_RETURN_IF_ERROR(ParseMarkers(tl["markers"], source, scene.markers));
    if (tl.contains("frame_rate")) {
      const json& fr = tl["frame_rate"];
      if (!fr.is_number_integer() || (fr != 24 && fr != 25 && fr != 30 && fr != 60)) {
        return Field(source, "timeline.frame_rate", "expected 24, 25, 30 or 60 frames a second, got " + ShownJson(fr));
      }
      scene.frame_rate = fr.get<int>();
    }
  }
  if (doc.contains("drawing_plane")) {
    const json& p = doc["drawing_plane"];
    if (!p.is_string() || (p != "camera" && p != "xy" && p != "xz" && p != "yz")) {
      return Field(source, "drawing_plane", "expected \"camera\", \"xy\", \"xz\" or \"yz\"");
    }
    scene.drawing_plane = p.get<std::string>();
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
    auto result = ParseResult(doc["result"], source);
    if (!result.ok()) return result.status();
    scene.result = *result;
  }
  SM_RETURN_IF_ERROR(LoadSceneRobot(source, links, scene));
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

Expected<std::string> FormatSceneJson(const SceneFile& scene) {
  if (!scene.points.empty() && !scene.model) return InvalidInput("a scene's points need its robot model");
  json doc;
  doc["format"] = "sketchmimic-scene";
  doc["version"] = 1;
  doc["robot"] = scene.robot;
  if (!scene.limits.empty()) doc["limits"] = scene.limits;
  json points = json::array();
  for (const MimicTarget& p : scene.points) {
    if (p.point.link < 0 || p.point.link >= static_cast<int>(scene.model->links().size())) {
      return InvalidInput("a scene point refers to link " + std::to_string(p.point.link) + ", which the robot lacks");
    }
    points.push_back(ScenePointToJson(scene, static_cast<int>(points.size())));
  }
  doc["points"] = points;
  const SolveSettings& settings = scene.settings;
  doc["solver"] = {{"alpha", settings.alpha}, {"beta", settings.beta}, {"gamma", settings.gamma},
                   {"control_points", settings.control_points}, {"limit_scale", settings.limit_scale},
                   {"jerk_limits", settings.jerk_limits}, {"tempo", TempoName(settings.tempo)},
                   {"align", StrokeAlignmentKey(settings.align)},
                   {"method", settings.time_aware ? "decoupled+" : "decoupled"}};
  if (scene.camera) {
    const SceneCamera& c = *scene.camera;
    doc["camera"] = {{"target", {c.target.x(), c.target.y(), c.target.z()}},
                     {"distance", c.distance},
                     {"yaw", c.yaw},
                     {"pitch", c.pitch}};
    if (c.orthographic) doc["camera"]["orthographic"] = true;
  }
  if (scene.drawing_plane) doc["drawing_plane"] = *scene.drawing_plane;
  if (scene.collision) {
    const CollisionSettings& c = *scene.collision;
    doc["collision"] = {{"self", c.self}, {"floor", c.floor}, {"margin", c.margin},
                        {"obstacles", ObstaclesToJson(c.obstacles)}};
    if (!c.allowed.empty()) {
      json allow = json::array();
      for (const DisabledPair& pair : c.allowed) allow.push_back({pair.link_a, pair.link_b});
      doc["collision"]["allow"] = allow;
    }
    if (c.stance.enabled()) {
      doc["collision"]["stance"] = {{"links", c.stance.links},
                                    {"friction", c.stance.friction},
                                    {"zmp_margin", c.stance.margin},
                                    {"balance", c.stance.balance}};
    }
  }
  if (scene.audio) {
    const SceneAudio& a = *scene.audio;
    doc["audio"] = {{"file", a.file}, {"offset", a.offset}, {"bpm", a.beats.bpm}, {"beat_phase", a.beats.phase}};
  }
  if (scene.frame_rate) doc["timeline"]["frame_rate"] = *scene.frame_rate;
  if (!scene.markers.empty()) {
    json markers = json::array();
    for (const TimelineMarker& m : scene.markers) markers.push_back({{"time", m.time}, {"name", m.name}});
    doc["timeline"]["markers"] = markers;
  }
  if (!scene.joints.empty()) doc["joints"] = scene.joints;
  if (scene.result) {
    const SceneResult& r = *scene.result;
    doc["result"] = {{"path", {{"joints", r.joints}, {"degree", 3}, {"knots", r.knots}, {"control_points", r.control_points}}},
                     {"scaling", r.scaling}};
    if (!r.profile.empty()) {
      doc["result"]["kind"] = "smooth";
      doc["result"]["profile"] = r.profile;
    }
  }
  return doc.dump(1) + "\n";
}

Status WriteSceneFile(const std::string& path, const SceneFile& scene) {
  return GuardApi("writing a scene", [&]() -> Status {
    auto text = FormatSceneJson(scene);
    if (!text.ok()) return text.status().WithContext("writing a scene");
    return WriteFileAtomic(path, *text);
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
  if (trajectory.scaling.smooth()) r.profile = trajectory.scaling.profile().coefficients();
  return r;
}

TimeScaling SceneScaling(const SceneResult& result) {
  if (!result.profile.empty()) return TimeScaling(SmoothProfile(result.profile));
  return TimeScaling(result.scaling);
}

Expected<Trajectory> SceneTrajectory(const SceneResult& result, const RobotModel& model) {
  if (static_cast<int>(result.joints.size()) != model.nq()) {
    return InvalidInput("the scene's result has " + std::to_string(result.joints.size()) + " joints, the robot " +
                        std::to_string(model.nq()));
  }
  auto basis = BSplineBasis::Create(result.knots);
  if (!basis.ok()) return basis.status();
  if (static_cast<int>(result.control_points.size()) != basis->num_control_points()) {
    return InvalidInput("the scene's result has " + std::to_string(result.control_points.size()) +
                        " control points where its knots make " + std::to_string(basis->num_control_points()));
  }
  JointPath path{*basis, Eigen::MatrixXd(basis->num_control_points(), model.nq())};
  for (int i = 0; i < path.control_points.rows(); ++i) {
    if (static_cast<int>(result.control_points[i].size()) != model.nq()) {
      return InvalidInput("the scene's result has a control point with " +
                          std::to_string(result.control_points[i].size()) + " joints, the robot " +
                          std::to_string(model.nq()));
    }
    for (int j = 0; j < model.nq(); ++j) path.control_points(i, j) = result.control_points[i][j];
  }
  return Trajectory{path, SceneScaling(result)};
}

}  // namespace sketchmimic
