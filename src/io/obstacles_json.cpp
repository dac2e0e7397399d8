#include "io/obstacles_json.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <map>

#include "collision/convex_hull.hpp"
#include "core/file_util.hpp"
#include "core/text.hpp"
#include "io/json_util.hpp"
#include "io/mesh_loader.hpp"
#include "io/rpy.hpp"

namespace sketchmimic {

namespace {

using nlohmann::json;
using Kind = CollisionShape::Kind;

constexpr double kMaxMagnitude = 1e4;    // m for lengths and positions, rad for angles
constexpr size_t kMaxObstacles = 10000;  // a hand-made or exported scene has a few dozen
constexpr size_t kMaxNameChars = 200;

// One obstacle type: its keys besides "name" and "type", the required ones first.
struct TypeSpec {
  const char* name;
  Kind kind;
  std::vector<std::string> required, optional;
};

const std::vector<TypeSpec>& Types() {
  static const std::vector<TypeSpec> types = {
      {"plane", Kind::kPlane, {"normal"}, {"offset"}},
      {"box", Kind::kBox, {"size"}, {"xyz", "rpy"}},
      {"sphere", Kind::kSphere, {"radius"}, {"xyz", "rpy"}},
      {"cylinder", Kind::kCylinder, {"radius", "length"}, {"xyz", "rpy"}},
      {"capsule", Kind::kCapsule, {"radius", "length"}, {"xyz", "rpy"}},
      {"mesh", Kind::kConvex, {"file"}, {"scale", "xyz", "rpy"}},
  };
  return types;
}

// "a box has name, type, size, xyz, rpy"
std::string KeysOf(const TypeSpec& type) {
  std::string keys = std::string("a ") + type.name + " has name, type";
  for (const auto* list : {&type.required, &type.optional}) {
    for (const std::string& k : *list) keys += ", " + k;
  }
  return keys + ", support, margin";
}

Status Problem(const std::string& where, const std::string& problem) { return InvalidInput(where + ": " + problem); }

Status OutOfRange(const std::string& where, const std::string& key, double value) {
  return Problem(where, key + " value " + FormatNumber(value) + " is out of range (|v| <= " +
                            FormatNumber(kMaxMagnitude) + ")");
}

// Three finite numbers (each > 0 when `positive`) within kMaxMagnitude.
Expected<Eigen::Vector3d> Triple(const json& v, const std::string& where, const std::string& key, bool positive) {
  bool ok = v.is_array() && v.size() == 3;
  Eigen::Vector3d out = Eigen::Vector3d::Zero();
  for (size_t i = 0; ok && i < 3; ++i) {
    ok = v[i].is_number();
    if (ok) out[i] = v[i].get<double>();
    ok = ok && std::isfinite(out[i]) && (!positive || out[i] > 0.0);
  }
  if (!ok) {
    return Problem(where, key + " must be three " + (positive ? "positive " : "") + "numbers, got " + ShownJson(v));
  }
  for (int i = 0; i < 3; ++i) {
    if (std::abs(out[i]) > kMaxMagnitude) return OutOfRange(where, key, out[i]);
  }
  return out;
}

// One finite number (> 0 when `positive`) within kMaxMagnitude.
Expected<double> Scalar(const json& v, const std::string& where, const std::string& key, bool positive) {
  const double x = v.is_number() ? v.get<double>() : 0.0;
  if (!v.is_number() || !std::isfinite(x) || (positive && !(x > 0.0))) {
    return Problem(where, key + " must be a " + (positive ? "positive " : "") + "number, got " + ShownJson(v));
  }
  if (std::abs(x) > kMaxMagnitude) return OutOfRange(where, key, x);
  return x;
}

// The mesh file's convex hull, in the mesh's (scaled) frame.
Expected<CollisionShape> MeshHull(const json& e, const std::string& where, const std::string& base_dir,
                                  Obstacle& obstacle) {
  if (!IsOneLineName(e["file"], 4096)) return Problem(where, "file must be a mesh file name, got " + ShownJson(e["file"]));
  obstacle.mesh_file = e["file"].get<std::string>();
  if (e.contains("scale")) {
    auto scale = Triple(e["scale"], where, "scale", true);
    if (!scale.ok()) return scale.status();
    obstacle.mesh_scale = *scale;
  }
  auto mesh = LoadMesh(JoinPath(base_dir, obstacle.mesh_file), obstacle.mesh_scale);
  if (!mesh.ok()) return Status(mesh.status().code(), where + ": " + mesh.status().message());
  std::vector<Eigen::Vector3d> points;
  points.reserve(mesh->positions.size());
  for (const Eigen::Vector3f& p : mesh->positions) points.push_back(p.cast<double>());
  auto hull = ConvexHullShape(points, "mesh '" + obstacle.mesh_file + "'");
  if (!hull.ok()) return Status(hull.status().code(), where + ": " + hull.status().message());
  return hull;
}

// The shape of one entry whose keys were checked, before its placement.
Expected<CollisionShape> EntryShape(const json& e, const TypeSpec& type, const std::string& where,
                                    const std::string& base_dir, Obstacle& obstacle) {
  CollisionShape shape;
  shape.kind = type.kind;
  switch (type.kind) {
    case Kind::kPlane: {
      auto normal = Triple(e["normal"], where, "normal", false);
      if (!normal.ok()) return normal.status();
      const double norm = normal->stableNorm();
      if (!(norm > 0.0)) return Problem(where, "normal must not be zero, got " + ShownJson(e["normal"]));
      shape.normal = *normal / norm;
      if (e.contains("offset")) {
        auto offset = Scalar(e["offset"], where, "offset", false);
        if (!offset.ok()) return offset.status();
        shape.offset = *offset;
      }
      return shape;
    }
    case Kind::kBox: {
      auto size = Triple(e["size"], where, "size", true);
      if (!size.ok()) return size.status();
      shape.box_size = *size;
      return shape;
    }
    case Kind::kSphere:
    case Kind::kCylinder:
    case Kind::kCapsule: {
      auto radius = Scalar(e["radius"], where, "radius", true);
      if (!radius.ok()) return radius.status();
      shape.radius = *radius;
      if (type.kind == Kind::kSphere) return shape;
      auto length = Scalar(e["length"], where, "length", true);
      if (!length.ok()) return length.status();
      shape.length = *length;
      return shape;
    }
    case Kind::kConvex:
      return MeshHull(e, where, base_dir, obstacle);
  }
  return Internal(where + ": unhandled obstacle type");
}

// Entry `index` (0-based) of the array.
Expected<Obstacle> ParseEntry(const json& e, size_t index, const std::string& source, const std::string& base_dir) {
  std::string where = source + ": obstacle " + std::to_string(index + 1);
  if (!e.is_object()) return Problem(where, "expected an object, got " + ShownJson(e));
  Obstacle obstacle;
  obstacle.name = "obstacle " + std::to_string(index + 1);
  if (e.contains("name")) {
    if (!IsOneLineName(e["name"], kMaxNameChars)) {
      return Problem(where, "name must be one line of 1 to " + std::to_string(kMaxNameChars) + " characters, got " +
                                ShownJson(e["name"]));
    }
    obstacle.name = e["name"].get<std::string>();
    where += " ('" + obstacle.name + "')";
  }
  if (!e.contains("type")) return Problem(where, "missing \"type\" (plane, box, sphere, cylinder, capsule or mesh)");
  const TypeSpec* type = nullptr;
  for (const TypeSpec& t : Types()) {
    if (e["type"] == t.name) type = &t;
  }
  if (!type) {
    return Problem(where, "unknown type " + ShownJson(e["type"]) +
                              " (expected plane, box, sphere, cylinder, capsule or mesh)");
  }
  for (auto it = e.begin(); it != e.end(); ++it) {
    const std::string& key = it.key();
    const bool known = key == "name" || key == "type" || key == "support" || key == "margin" || IsFreeTextKey(key) ||
                       std::count(type->required.begin(), type->required.end(), key) ||
                       std::count(type->optional.begin(), type->optional.end(), key);
    if (!known) return Problem(where, "unknown key " + ShownJson(key) + " (" + KeysOf(*type) + ")");
  }
  for (const std::string& key : type->required) {
    if (!e.contains(key)) return Problem(where, std::string("a ") + type->name + " needs \"" + key + "\"");
  }
  // The placement first, so that a bad one is reported before a mesh is loaded.
  Eigen::Vector3d xyz = Eigen::Vector3d::Zero(), rpy = Eigen::Vector3d::Zero();
  for (auto [key, target] : {std::pair<const char*, Eigen::Vector3d*>{"xyz", &xyz}, {"rpy", &rpy}}) {
    if (!e.contains(key)) continue;  // never for a plane: its keys were checked
    auto v = Triple(e[key], where, key, false);
    if (!v.ok()) return v.status();
    *target = *v;
  }
  if (e.contains("support")) {
    if (!e["support"].is_boolean()) {
      return Problem(where, "\"support\" must be true or false (the robot stands on it), got " + ShownJson(e["support"]));
    }
    obstacle.support = e["support"].get<bool>();
  }
  if (e.contains("margin")) {
    // Its own distance for the robot to keep (m), instead of the scene's margin.
    auto margin = Scalar(e["margin"], where, "margin", false);
    if (!margin.ok()) return margin.status();
    if (!(*margin >= 0.0 && *margin <= 1.0)) {
      return Problem(where, "\"margin\" must be a number of metres in [0, 1] (what the robot keeps from it), got " +
                                ShownJson(e["margin"]));
    }
    obstacle.margin = *margin;
  }
  auto shape = EntryShape(e, *type, where, base_dir, obstacle);
  if (!shape.ok()) return shape.status();
  obstacle.shape = std::move(shape).value();
  if (type->kind != Kind::kPlane) obstacle.shape.frame_from_shape = Transform{RotationFromRpy(rpy), xyz};
  return obstacle;
}

json Array3(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }

// Angles recovered from a rotation, to 1e-12 rad (and no -0): the rotation
// they give differs from it by about as much, and a file read and written
// again keeps its text instead of changing in the last digits.
json Angles(const Eigen::Matrix3d& rotation) {
  const Eigen::Vector3d rpy = RpyFromRotation(rotation);
  Eigen::Vector3d rounded;
  for (int i = 0; i < 3; ++i) rounded[i] = std::round(rpy[i] * 1e12) / 1e12 + 0.0;
  return Array3(rounded);
}

const char* TypeName(Kind kind) {
  for (const TypeSpec& t : Types()) {
    if (t.kind == kind) return t.name;
  }
  return "?";
}

}  // namespace

Expected<std::vector<Obstacle>> ObstaclesFromJson(const json& obstacles, const std::string& source,
                                                  const std::string& base_dir) {
  if (!obstacles.is_array()) return InvalidInput(source + ": \"obstacles\" must be an array, got " + ShownJson(obstacles));
  if (obstacles.size() > kMaxObstacles) {
    return InvalidInput(source + ": " + std::to_string(obstacles.size()) + " obstacles is more than the " +
                        std::to_string(kMaxObstacles) + " a file may hold");
  }
  std::vector<Obstacle> out;
  std::map<std::string, size_t> index_of_name;
  for (size_t i = 0; i < obstacles.size(); ++i) {
    auto obstacle = ParseEntry(obstacles[i], i, source, base_dir);
    if (!obstacle.ok()) return obstacle.status();
    const auto [it, inserted] = index_of_name.emplace(obstacle->name, i);
    if (!inserted) {
      return InvalidInput(source + ": obstacle " + std::to_string(i + 1) + ": name '" + obstacle->name +
                          "' is already used by obstacle " + std::to_string(it->second + 1));
    }
    out.push_back(std::move(obstacle).value());
  }
  return out;
}

json ObstaclesToJson(const std::vector<Obstacle>& obstacles) {
  json list = json::array();
  for (const Obstacle& o : obstacles) {
    const CollisionShape& s = o.shape;
    json e = {{"name", o.name}, {"type", TypeName(s.kind)}};
    if (o.support) e["support"] = true;
    if (o.margin) e["margin"] = *o.margin;
    switch (s.kind) {
      case Kind::kPlane:
        e["normal"] = Array3(s.normal);
        e["offset"] = s.offset;
        break;
      case Kind::kBox:
        e["size"] = Array3(s.box_size);
        break;
      case Kind::kSphere:
        e["radius"] = s.radius;
        break;
      case Kind::kCylinder:
      case Kind::kCapsule:
        e["radius"] = s.radius;
        e["length"] = s.length;
        break;
      case Kind::kConvex:
        assert(!o.mesh_file.empty() && "a convex obstacle is written as its mesh file");
        e["file"] = o.mesh_file;
        e["scale"] = Array3(o.mesh_scale);
        break;
    }
    if (s.kind != Kind::kPlane) {
      e["xyz"] = Array3(s.frame_from_shape.translation);
      e["rpy"] = Angles(s.frame_from_shape.rotation);
    }
    list.push_back(std::move(e));
  }
  return list;
}

}  // namespace sketchmimic
