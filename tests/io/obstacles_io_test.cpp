// Obstacle files: every shape type with its values and defaults, planes
// normalized, rpy placement as URDF defines it, mesh obstacles as convex
// hulls, writing and reading back, and one exact line for every rejection.
#include "io/obstacles_io.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <tuple>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "io/rpy.hpp"
#include "io/scene_io.hpp"
#include "robot/mesh.hpp"
#include "support/test_support.hpp"

namespace sketchmimic {
namespace {

using testing::TempDir;
using Kind = CollisionShape::Kind;

// An ASCII STL of the box [-sx/2, sx/2] x [-sy/2, sy/2] x [-sz/2, sz/2]; with `flat`, all z = 0.
std::string BoxStl(const Eigen::Vector3d& size, bool flat = false) {
  const TriangleMesh mesh = MakeBoxMesh(size);
  std::string text = "solid box\n";
  for (size_t t = 0; t < mesh.num_triangles(); ++t) {
    text += "facet normal 0 0 0\n outer loop\n";
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3f& p = mesh.positions[mesh.indices[3 * t + k]];
      text += "  vertex " + std::to_string(p.x()) + " " + std::to_string(p.y()) + " " +
              std::to_string(flat ? 0.0f : p.z()) + "\n";
    }
    text += " endloop\nendfacet\n";
  }
  return text + "endsolid box\n";
}

Expected<ObstacleSet> Parse(const std::string& text, const std::string& base_dir = ".") {
  return ParseObstacles(text, "obs.json", base_dir);
}

// The one-line message for a document that must be rejected.
std::string Error(const std::string& text, const std::string& base_dir = ".") {
  return testing::RefusalMessage(Parse(text, base_dir));
}

// The message for a document with one obstacle entry.
std::string EntryError(const std::string& entry) { return Error(R"({"obstacles": [)" + entry + "]}"); }

TEST(ObstaclesIo, ParsesEveryTypeWithItsValues) {
  auto set = Parse(R"({"obstacles": [
    {"name": "floor", "type": "plane", "normal": [0, 0, 2], "offset": -0.5},
    {"name": "table", "type": "box", "size": [1.0, 0.6, 0.05], "xyz": [0.6, 0, 0.4], "rpy": [0, 0, 0]},
    {"type": "sphere", "radius": 0.1, "xyz": [0, 0, 1], "margin": 0.05},
    {"type": "cylinder", "radius": 0.1, "length": 0.5, "xyz": [1, 2, 3], "rpy": [0.1, 0.2, 0.3]},
    {"name": "post", "type": "capsule", "radius": 0.05, "length": 0.3}]})");
  ASSERT_TRUE(set.ok()) << set.status().message();
  EXPECT_EQ(set->source_path, "obs.json");
  ASSERT_EQ(set->obstacles.size(), 5u);
  const auto& o = set->obstacles;
  EXPECT_EQ(o[0].name, "floor");
  EXPECT_EQ(o[0].shape.kind, Kind::kPlane);
  EXPECT_EQ(o[0].shape.normal, Eigen::Vector3d(0, 0, 1)) << "the normal is normalized";
  EXPECT_EQ(o[0].shape.offset, -0.5);
  EXPECT_EQ(o[1].name, "table");
  EXPECT_EQ(o[1].shape.kind, Kind::kBox);
  EXPECT_EQ(o[1].shape.box_size, Eigen::Vector3d(1.0, 0.6, 0.05));
  EXPECT_EQ(o[1].shape.frame_from_shape.translation, Eigen::Vector3d(0.6, 0, 0.4));
  EXPECT_TRUE(o[1].shape.frame_from_shape.rotation.isIdentity(0.0));
  EXPECT_EQ(o[2].name, "obstacle 3") << "default names count from 1";
  EXPECT_EQ(o[2].shape.kind, Kind::kSphere);
  EXPECT_EQ(o[2].shape.radius, 0.1);
  EXPECT_EQ(o[2].shape.frame_from_shape.translation, Eigen::Vector3d(0, 0, 1));
  EXPECT_EQ(o[3].name, "obstacle 4");
  EXPECT_EQ(o[3].shape.kind, Kind::kCylinder);
  EXPECT_EQ(o[3].shape.radius, 0.1);
  EXPECT_EQ(o[3].shape.length, 0.5);
  EXPECT_EQ(o[3].shape.frame_from_shape.translation, Eigen::Vector3d(1, 2, 3));
  EXPECT_TRUE(o[3].shape.frame_from_shape.rotation.isApprox(RotationFromRpy(Eigen::Vector3d(0.1, 0.2, 0.3)), 1e-15));
  EXPECT_EQ(o[4].shape.kind, Kind::kCapsule);
  EXPECT_EQ(o[4].shape.length, 0.3);
  EXPECT_TRUE(o[4].shape.frame_from_shape.translation.isZero(0.0)) << "xyz defaults to 0";
  EXPECT_TRUE(o[4].shape.frame_from_shape.rotation.isIdentity(0.0)) << "rpy defaults to 0";
}

TEST(ObstaclesIo, PlaneOffsetDefaultsToZeroAndNormalIsUnit) {
  auto set = Parse(R"({"obstacles": [{"type": "plane", "normal": [3, 0, -4]}], "comment": "free text"})");
  ASSERT_TRUE(set.ok()) << set.status().message();
  const CollisionShape& plane = set->obstacles[0].shape;
  EXPECT_EQ(plane.offset, 0.0);
  EXPECT_NEAR((plane.normal - Eigen::Vector3d(0.6, 0, -0.8)).norm(), 0.0, 1e-15);
}

TEST(ObstaclesIo, EmptyListIsValid) {
  auto set = Parse(R"({"obstacles": []})");
  ASSERT_TRUE(set.ok()) << set.status().message();
  EXPECT_TRUE(set->obstacles.empty());
}

// URDF's rpy: fixed axes x, then y, then z, i.e. R = Rz(yaw) Ry(pitch) Rx(roll).
TEST(ObstaclesIo, RpyPlacesShapesAsUrdfDoes) {
  auto set = Parse(R"({"obstacles": [{"type": "box", "size": [1, 1, 1], "xyz": [1, 0, 0], "rpy": [0, 0, 1.5707963267948966]},
                                     {"type": "box", "size": [1, 1, 1], "rpy": [1.5707963267948966, 0, 0]},
                                     {"type": "box", "size": [1, 1, 1], "rpy": [0.3, -0.4, 2.0]}]})");
  ASSERT_TRUE(set.ok()) << set.status().message();
  // Yaw 90 degrees: the shape's x axis points along world y, then the offset applies.
  const Transform& yaw = set->obstacles[0].shape.frame_from_shape;
  EXPECT_NEAR((yaw * Eigen::Vector3d(1, 0, 0) - Eigen::Vector3d(1, 1, 0)).norm(), 0.0, 1e-15);
  // Roll 90 degrees: the shape's y axis points along world z.
  const Transform& roll = set->obstacles[1].shape.frame_from_shape;
  EXPECT_NEAR((roll * Eigen::Vector3d(0, 1, 0) - Eigen::Vector3d(0, 0, 1)).norm(), 0.0, 1e-15);
  // Fixed axes x, y, z = moving axes z, y', x''.
  const Eigen::Matrix3d expected = (Eigen::AngleAxisd(2.0, Eigen::Vector3d::UnitZ()) *
                                    Eigen::AngleAxisd(-0.4, Eigen::Vector3d::UnitY()) *
                                    Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()))
                                       .toRotationMatrix();
  EXPECT_TRUE(set->obstacles[2].shape.frame_from_shape.rotation.isApprox(expected, 1e-15));
}

TEST(ObstaclesIo, RpyFromRotationInvertsRotationFromRpy) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> angle(-3.1, 3.1), pitch(-1.5, 1.5);
  for (int k = 0; k < 200; ++k) {
    const Eigen::Vector3d rpy(angle(rng), pitch(rng), angle(rng));
    EXPECT_NEAR((RpyFromRotation(RotationFromRpy(rpy)) - rpy).norm(), 0.0, 1e-12) << rpy.transpose();
  }
  // Gimbal lock: the angles differ but the rotation is the same.
  for (const double p : {M_PI / 2, -M_PI / 2}) {
    const Eigen::Matrix3d r = RotationFromRpy(Eigen::Vector3d(0.7, p, -0.2));
    EXPECT_TRUE(RotationFromRpy(RpyFromRotation(r)).isApprox(r, 1e-12)) << "pitch " << p;
  }
}

TEST(ObstaclesIo, MeshBecomesTheConvexHullOfItsScaledVerticesPlacedByXyzRpy) {
  TempDir dir;
  dir.Write("part.stl", BoxStl(Eigen::Vector3d(1, 2, 3)));
  const std::string path = dir.Write("scene.obstacles.json", R"({"obstacles": [
    {"name": "part", "type": "mesh", "file": "part.stl", "scale": [2, 1, 0.5], "xyz": [0, 0, 1], "rpy": [0, 0, 0.5]},
    {"type": "mesh", "file": "part.stl"}]})");
  auto set = ReadObstaclesFile(path);
  ASSERT_TRUE(set.ok()) << set.status().message();
  const Obstacle& part = set->obstacles[0];
  EXPECT_EQ(part.mesh_file, "part.stl");
  EXPECT_EQ(part.mesh_scale, Eigen::Vector3d(2, 1, 0.5));
  EXPECT_EQ(part.shape.kind, Kind::kConvex);
  ASSERT_EQ(part.shape.vertices.size(), 8u) << "a box's hull has its 8 corners";
  for (const Eigen::Vector3d& v : part.shape.vertices) {
    EXPECT_NEAR(std::abs(v.x()), 1.0, 1e-6) << "x scaled by 2: " << v.transpose();
    EXPECT_NEAR(std::abs(v.y()), 1.0, 1e-6) << v.transpose();
    EXPECT_NEAR(std::abs(v.z()), 0.75, 1e-6) << "z scaled by 0.5: " << v.transpose();
  }
  EXPECT_EQ(part.shape.faces.size(), 12u * 4u) << "12 triangles, each with its count";
  EXPECT_EQ(part.shape.frame_from_shape.translation, Eigen::Vector3d(0, 0, 1));
  EXPECT_TRUE(part.shape.frame_from_shape.rotation.isApprox(RotationFromRpy(Eigen::Vector3d(0, 0, 0.5)), 1e-15));
  EXPECT_EQ(set->obstacles[1].mesh_scale, Eigen::Vector3d::Ones()) << "scale defaults to 1";
}

TEST(ObstaclesIo, WriteThenReadGivesTheSameObstacles) {
  TempDir dir;
  dir.Write("part.stl", BoxStl(Eigen::Vector3d(1, 2, 3)));
  const std::string original = dir.Write("a.obstacles.json", R"({"obstacles": [
    {"name": "floor", "type": "plane", "normal": [0, 1, 1], "offset": 0.25},
    {"name": "table", "type": "box", "size": [1.0, 0.6, 0.05], "xyz": [0.6, 0, 0.4], "rpy": [0.1, -0.2, 3.0]},
    {"type": "sphere", "radius": 0.1, "xyz": [0, 0, 1], "margin": 0.05},
    {"type": "cylinder", "radius": 0.1, "length": 0.5, "xyz": [1, 2, 3], "rpy": [0.1, 0.2, 0.3]},
    {"type": "capsule", "radius": 0.2, "length": 0.7, "rpy": [0, 1.5707963267948966, 0.4]},
    {"name": "part", "type": "mesh", "file": "part.stl", "scale": [2, 1, 0.5], "xyz": [0, 0, 1], "rpy": [0, 0, 0.5]}]})");
  auto first = ReadObstaclesFile(original);
  ASSERT_TRUE(first.ok()) << first.status().message();
  const std::string copy = dir.path() + "/b.obstacles.json";
  ASSERT_TRUE(WriteObstaclesFile(*first, copy).ok());
  auto second = ReadObstaclesFile(copy);
  ASSERT_TRUE(second.ok()) << second.status().message() << "\n" << ObstaclesToJsonText(*first);
  ASSERT_EQ(second->obstacles.size(), first->obstacles.size());
  for (size_t i = 0; i < first->obstacles.size(); ++i) {
    const Obstacle& a = first->obstacles[i];
    const Obstacle& b = second->obstacles[i];
    const std::string where = "obstacle " + std::to_string(i + 1) + " ('" + a.name + "')";
    EXPECT_EQ(b.name, a.name) << where;
    EXPECT_EQ(b.shape.kind, a.shape.kind) << where;
    EXPECT_EQ(b.shape.box_size, a.shape.box_size) << where;
    EXPECT_EQ(b.shape.radius, a.shape.radius) << where;
    EXPECT_EQ(b.shape.length, a.shape.length) << where;
    EXPECT_NEAR((b.shape.normal - a.shape.normal).norm(), 0.0, 1e-15) << where;
    EXPECT_EQ(b.shape.offset, a.shape.offset) << where;
    EXPECT_EQ(b.shape.frame_from_shape.translation, a.shape.frame_from_shape.translation) << where;
    EXPECT_TRUE(b.shape.frame_from_shape.rotation.isApprox(a.shape.frame_from_shape.rotation, 1e-11)) << where;
    EXPECT_EQ(b.shape.vertices.size(), a.shape.vertices.size()) << where;
    EXPECT_EQ(b.mesh_file, a.mesh_file) << where;
    EXPECT_EQ(b.mesh_scale, a.mesh_scale) << where;
    EXPECT_EQ(b.margin, a.margin) << where;
  }
  EXPECT_EQ(first->obstacles[2].margin, 0.05);  // its own margin
  EXPECT_FALSE(first->obstacles[3].margin);     // the scene's
  // Written once more, the text is the same: nothing drifts, and angles are written as given.
  EXPECT_EQ(ObstaclesToJsonText(*second), ObstaclesToJsonText(*first));
  EXPECT_THAT(ObstaclesToJsonText(*first), ::testing::HasSubstr("\"rpy\":[0.1,-0.2,3.0]"));
}

TEST(ObstaclesIo, RejectsBadDocuments) {
  EXPECT_EQ(Error(""), "obs.json: parse error at line 1, column 1: syntax error while parsing value - unexpected end "
                       "of input; expected '[', '{', or a literal");
  EXPECT_EQ(Error("[]"), "obs.json: expected a JSON object at the top level");
  EXPECT_EQ(Error("{}"), "obs.json: missing the \"obstacles\" array");
  EXPECT_EQ(Error(R"({"obstacles": {}})"), "obs.json: \"obstacles\" must be an array, got {}");
  EXPECT_EQ(Error(R"({"obstacles": [], "robot": "x"})"), "obs.json: unknown key \"robot\" (expected obstacles)");
  EXPECT_EQ(Error(R"({"obstacles": [], "obstacles": []})"), "obs.json: duplicate key \"obstacles\"");
  EXPECT_EQ(Error(R"({"obstacles": [{"type": "sphere", "radius": 1e999}]})"), "obs.json: number 1e999 is out of range");
  EXPECT_EQ(Error(R"({"obstacles": [[]]})"), "obs.json: obstacle 1: expected an object, got []");
  EXPECT_EQ(Error(R"({"obstacles": [{"type": "sphere", "radius": 1, "name": "a"},
                                    {"type": "sphere", "radius": 1, "name": "a"}]})"),
            "obs.json: obstacle 2: name 'a' is already used by obstacle 1");
  EXPECT_EQ(Error(R"({"obstacles": [{"type": "sphere", "radius": 1, "name": "obstacle 2"},
                                    {"type": "sphere", "radius": 1}]})"),
            "obs.json: obstacle 2: name 'obstacle 2' is already used by obstacle 1");
}

TEST(ObstaclesIo, RejectsBadEntriesNamingTheObstacle) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {R"({"name": "table", "type": "box", "size": [1.0, -0.6, 0.05]})",
       "obs.json: obstacle 1 ('table'): size must be three positive numbers, got [1.0,-0.6,0.05]"},
      {R"({"type": "box", "size": [1, 0, 1]})", "obs.json: obstacle 1: size must be three positive numbers, got [1,0,1]"},
      {R"({"type": "box", "size": [1, 1]})", "obs.json: obstacle 1: size must be three positive numbers, got [1,1]"},
      {R"({"type": "box", "size": [1, "1", 1]})",
       "obs.json: obstacle 1: size must be three positive numbers, got [1,\"1\",1]"},
      {R"({"type": "box", "size": [1, 1, 1e5]})", "obs.json: obstacle 1: size value 100000 is out of range (|v| <= 10000)"},
      {R"({"type": "box"})", "obs.json: obstacle 1: a box needs \"size\""},
      {R"({"type": "sphere", "radius": 0})", "obs.json: obstacle 1: radius must be a positive number, got 0"},
      {R"({"type": "sphere", "radius": -0.1})", "obs.json: obstacle 1: radius must be a positive number, got -0.1"},
      {R"({"type": "sphere", "radius": true})", "obs.json: obstacle 1: radius must be a positive number, got true"},
      {R"({"type": "sphere", "radius": null})", "obs.json: obstacle 1: radius must be a positive number, got null"},
      {R"({"type": "cylinder", "radius": 0.1})", "obs.json: obstacle 1: a cylinder needs \"length\""},
      {R"({"type": "cylinder", "radius": 0.1, "length": 0})",
       "obs.json: obstacle 1: length must be a positive number, got 0"},
      {R"({"type": "capsule", "radius": -1, "length": 1})",
       "obs.json: obstacle 1: radius must be a positive number, got -1"},
      {R"({"type": "sphere", "radius": 1, "xyz": [0, 0]})", "obs.json: obstacle 1: xyz must be three numbers, got [0,0]"},
      {R"({"type": "sphere", "radius": 1, "xyz": "origin"})",
       "obs.json: obstacle 1: xyz must be three numbers, got \"origin\""},
      {R"({"type": "sphere", "radius": 1, "xyz": [0, 0, -2e4]})",
       "obs.json: obstacle 1: xyz value -20000 is out of range (|v| <= 10000)"},
      {R"({"type": "box", "size": [1, 1, 1], "rpy": [0, 0, 0, 0]})",
       "obs.json: obstacle 1: rpy must be three numbers, got [0,0,0,0]"},
      {R"({"name": "floor", "type": "plane", "normal": [0, 0, 0]})",
       "obs.json: obstacle 1 ('floor'): normal must not be zero, got [0,0,0]"},
      {R"({"type": "plane", "normal": [0, 0]})", "obs.json: obstacle 1: normal must be three numbers, got [0,0]"},
      {R"({"type": "plane", "normal": [0, 0, 1], "offset": "low"})",
       "obs.json: obstacle 1: offset must be a number, got \"low\""},
      {R"({"type": "plane"})", "obs.json: obstacle 1: a plane needs \"normal\""},
      {R"({"type": "sphere", "radius": 1, "margin": 2})",
       "obs.json: obstacle 1: \"margin\" must be a number of metres in [0, 1] (what the robot keeps from it), got 2"},
      {R"({"type": "plane", "normal": [0, 0, 1], "xyz": [0, 0, 0]})",
       "obs.json: obstacle 1: unknown key \"xyz\" (a plane has name, type, normal, offset, support, margin)"},
      {R"({"name": "table", "type": "box", "size": [1, 1, 1], "colour": "red"})",
       "obs.json: obstacle 1 ('table'): unknown key \"colour\" (a box has name, type, size, xyz, rpy, support, margin)"},
      {R"({"type": "sphere", "radius": 1, "length": 1})",
       "obs.json: obstacle 1: unknown key \"length\" (a sphere has name, type, radius, xyz, rpy, support, margin)"},
      {R"({"type": "cone", "radius": 1})",
       "obs.json: obstacle 1: unknown type \"cone\" (expected plane, box, sphere, cylinder, capsule or mesh)"},
      {R"({"type": 3})",
       "obs.json: obstacle 1: unknown type 3 (expected plane, box, sphere, cylinder, capsule or mesh)"},
      {R"({"radius": 1})", "obs.json: obstacle 1: missing \"type\" (plane, box, sphere, cylinder, capsule or mesh)"},
      {R"({"name": "", "type": "sphere", "radius": 1})",
       "obs.json: obstacle 1: name must be one line of 1 to 200 characters, got \"\""},
      {R"({"name": "two\nlines", "type": "sphere", "radius": 1})",
       "obs.json: obstacle 1: name must be one line of 1 to 200 characters, got \"two\\nlines\""},
      {R"({"name": 7, "type": "sphere", "radius": 1})",
       "obs.json: obstacle 1: name must be one line of 1 to 200 characters, got 7"},
      {R"({"type": "mesh", "file": 7})", "obs.json: obstacle 1: file must be a mesh file name, got 7"},
      {R"({"type": "mesh", "file": "part.stl", "scale": [1, 0, 1]})",
       "obs.json: obstacle 1: scale must be three positive numbers, got [1,0,1]"},
      {R"({"type": "mesh"})", "obs.json: obstacle 1: a mesh needs \"file\""},
  };
  for (const auto& [entry, expected] : cases) EXPECT_EQ(EntryError(entry), expected) << entry;
}

TEST(ObstaclesIo, LaterEntriesAreNamedByTheirNumber) {
  EXPECT_EQ(Error(R"({"obstacles": [{"type": "sphere", "radius": 1},
                                    {"name": "table", "type": "box", "size": [1, 1, 0]}]})"),
            "obs.json: obstacle 2 ('table'): size must be three positive numbers, got [1,1,0]");
}

TEST(ObstaclesIo, UnknownKeysWithControlCharactersStayOnOneLine) {
  EXPECT_EQ(Error(R"({"obstacles": [], "a\nb": 1})"), "obs.json: unknown key \"a\\nb\" (expected obstacles)");
}

TEST(ObstaclesIo, DeepNestingIsRefused) {
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  EXPECT_EQ(Error(R"({"obstacles": )" + deep + "}"), "obs.json: nested deeper than the reader's limit of 16 levels");
}

TEST(ObstaclesIo, TooManyObstaclesAreRefused) {
  std::string text = R"({"obstacles": [)";
  for (int i = 0; i < 10001; ++i) text += std::string(i ? "," : "") + "{}";
  EXPECT_EQ(Error(text + "]}"), "obs.json: 10001 obstacles is more than the 10000 a file may hold");
}

TEST(ObstaclesIo, MeshProblemsNameTheObstacleAndTheFile) {
  TempDir dir;
  dir.Write("flat.stl", BoxStl(Eigen::Vector3d(1, 1, 1), true));
  dir.Write("garbage.stl", "this is not a mesh");
  const std::string missing = dir.Write("missing.json", R"({"obstacles": [{"name": "m", "type": "mesh", "file": "nowhere.stl"}]})");
  auto set = ReadObstaclesFile(missing);
  ASSERT_FALSE(set.ok());
  EXPECT_EQ(set.status().code(), StatusCode::kNotFound);
  EXPECT_EQ(set.status().message(), missing + ": obstacle 1 ('m'): " + dir.path() + "/nowhere.stl: mesh file not found");

  const std::string flat = dir.Write("flat.json", R"({"obstacles": [{"type": "mesh", "file": "flat.stl"}]})");
  set = ReadObstaclesFile(flat);
  ASSERT_FALSE(set.ok());
  EXPECT_EQ(set.status().code(), StatusCode::kInvalidInput);
  EXPECT_THAT(set.status().message(),
              ::testing::StartsWith(flat + ": obstacle 1: mesh 'flat.stl': has no volume (its vertices are flat or "
                                           "coincide), so it has no convex hull"));
  EXPECT_EQ(set.status().message().find('\n'), std::string::npos);

  const std::string garbage = dir.Write("garbage.json", R"({"obstacles": [{"type": "mesh", "file": "garbage.stl"}]})");
  set = ReadObstaclesFile(garbage);
  ASSERT_FALSE(set.ok());
  EXPECT_THAT(set.status().message(),
              ::testing::StartsWith(garbage + ": obstacle 1: " + dir.path() + "/garbage.stl: cannot read mesh"));
}

TEST(ObstaclesIo, MissingFileIsNotFound) {
  auto set = ReadObstaclesFile("/nonexistent/scene.obstacles.json");
  ASSERT_FALSE(set.ok());
  EXPECT_EQ(set.status().code(), StatusCode::kNotFound);
  EXPECT_THAT(set.status().message(), ::testing::HasSubstr("/nonexistent/scene.obstacles.json"));
}


// A scene keeps its collision settings, allowed contacts included, through a
// write and a read.
TEST(SceneCollisionIo, AllowedContactsSurviveAWriteAndARead) {
  const std::string dir = testing::SourcePath("assets/scenes");
  auto scene = ReadSceneFile(dir + "/planar4_loops.scene.json");
  ASSERT_TRUE(scene.ok()) << scene.status().message();
  CollisionSettings c;
  c.self = true;
  c.floor = false;
  c.margin = 0.02;
  Obstacle anvil;
  anvil.name = "anvil";
  anvil.shape.kind = CollisionShape::Kind::kBox;
  anvil.shape.box_size = Eigen::Vector3d(0.5, 0.5, 0.5);
  anvil.shape.frame_from_shape.translation = Eigen::Vector3d(4.0, 0.0, -1.0);
  c.obstacles = {anvil};
  c.allowed = {{"tip", "anvil", "scene"}, {"link1", "link3", "scene"}};
  scene->collision = c;
  auto text = FormatSceneJson(*scene);
  ASSERT_TRUE(text.ok()) << text.status().message();
  EXPECT_NE(text->find("\"allow\""), std::string::npos);
  auto again = ParseSceneJson(*text, "again.scene.json", dir);
  ASSERT_TRUE(again.ok()) << again.status().message();
  ASSERT_TRUE(again->collision.has_value());
  EXPECT_EQ(*again->collision, c);
  // A contact naming nothing in the scene is refused, as the CLI refuses it.
  c.obstacles.clear();
  scene->collision = c;
  auto orphan = ParseSceneJson(*FormatSceneJson(*scene), "orphan.scene.json", dir);
  ASSERT_FALSE(orphan.ok());
  EXPECT_THAT(orphan.status().message(), ::testing::HasSubstr("orphan.scene.json: collision.allow[0]: robot 'planar4' "
                                                              "has no link and the scene no obstacle named 'anvil'"));
}

// The tempo, the strokes' alignment and the orthographic camera come back
// as saved (issue 14: everything the user set); a bad value names its field.
TEST(SceneTimelineIo, TempoAlignmentAndProjectionSurviveAWriteAndARead) {
  const std::string dir = testing::SourcePath("assets/scenes");
  auto scene = ReadSceneFile(dir + "/planar4_loops.scene.json");
  ASSERT_TRUE(scene.ok()) << scene.status().message();
  EXPECT_EQ(scene->settings.tempo, Tempo::kRelative) << "older scenes: the paper's tempo";
  EXPECT_EQ(scene->settings.align, StrokeAlignment::kHold);
  scene->settings.tempo = Tempo::kSketch;
  scene->settings.align = StrokeAlignment::kTrim;
  SceneCamera camera;
  camera.orthographic = true;
  scene->camera = camera;
  auto text = FormatSceneJson(*scene);
  ASSERT_TRUE(text.ok()) << text.status().message();
  auto again = ParseSceneJson(*text, "again.scene.json", dir);
  ASSERT_TRUE(again.ok()) << again.status().message();
  EXPECT_EQ(again->settings.tempo, Tempo::kSketch);
  EXPECT_EQ(again->settings.align, StrokeAlignment::kTrim);
  ASSERT_TRUE(again->camera.has_value());
  EXPECT_TRUE(again->camera->orthographic);
  for (const auto& [from, to, field] : {std::tuple<std::string, std::string, std::string>{
                                            "\"tempo\": \"sketch\"", "\"tempo\": \"fast\"", "solver.tempo"},
                                        {"\"align\": \"trim\"", "\"align\": 3", "solver.align"},
                                        {"\"orthographic\": true", "\"orthographic\": 1", "camera.orthographic"}}) {
    std::string bad = *text;
    const size_t at = bad.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    bad.replace(at, from.size(), to);
    auto refused = ParseSceneJson(bad, "bad.scene.json", dir);
    ASSERT_FALSE(refused.ok()) << to;
    EXPECT_THAT(refused.status().message(), ::testing::HasSubstr("bad.scene.json"));
    EXPECT_THAT(refused.status().message(), ::testing::HasSubstr(field));
  }
}

}  // namespace
}  // namespace sketchmimic
