// `sketchmimic validate FILE...`: reads each file with the reader the rest of
// the tool uses and says what it found, or the one-line error (exit 2).
#include <cstdio>
#include <filesystem>

#include "cli/cli_util.hpp"
#include "cli/commands.hpp"
#include "io/collision_io.hpp"
#include "core/file_util.hpp"
#include "core/text.hpp"
#include "io/mesh_loader.hpp"
#include "io/path_io.hpp"
#include "io/collision_pairs_io.hpp"
#include "io/obstacles_io.hpp"
#include "io/robot_loader.hpp"
#include "io/audio.hpp"
#include "io/scene_io.hpp"
#include "io/trajectory_io.hpp"
#include "io/bvh_io.hpp"
#include "io/sketch_io.hpp"

namespace sketchmimic::cli {

namespace {

namespace fs = std::filesystem;

std::string Lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// The kind of a file from its name (and, for CSV, its header).
std::string GuessKind(const std::string& path) {
  const std::string name = Lower(fs::path(path).filename().string());
  if (EndsWith(name, ".urdf")) return "urdf";
  if (EndsWith(name, ".limits.json")) return "limits";
  if (EndsWith(name, ".scene.json")) return "scene";
  if (EndsWith(name, ".obstacles.json")) return "obstacles";
  if (EndsWith(name, ".collision.json")) return "collision";
  if (EndsWith(name, ".json")) return "path";
  if (EndsWith(name, ".bvh")) return "bvh";
  for (const char* ext : {".wav", ".flac", ".ogg", ".opus", ".aiff", ".aif", ".mp3"}) {
    if (EndsWith(name, ext)) return "audio";
  }
  for (const char* ext : {".stl", ".dae", ".obj", ".ply", ".off", ".3ds", ".fbx"}) {
    if (EndsWith(name, ext)) return "mesh";
  }
  if (EndsWith(name, ".csv")) {
    auto text = ReadFile(path, size_t(1) << 16);
    if (text.ok() && text->find("qd_") != std::string::npos) return "trajectory";
    return "sketch";
  }
  return "";
}

struct ValidateArgs {
  std::vector<std::string> files;
  std::string kind, robot, limits;
};

// Validates one file; prints a summary line on success.
Status ValidateOne(const std::string& path, const std::string& forced_kind, const ValidateArgs& a) {
  const std::string kind = forced_kind.empty() ? GuessKind(path) : forced_kind;
  const auto robot = [&]() -> Expected<std::shared_ptr<const RobotModel>> {
    if (a.robot.empty()) return InvalidInput(path + ": a " + kind + " file needs --robot to be checked against");
    RobotLoadOptions o;
    o.limits_path = a.limits;
    return LoadRobot(a.robot, o);
  };
  if (kind == "urdf") {
    RobotLoadOptions o;
    o.limits_path = a.limits;
    auto m = LoadRobot(path, o);
    if (!m.ok()) return m.status();
    std::printf("%s: ok (robot '%s', %d degrees of freedom)\n", path.c_str(), (*m)->name().c_str(), (*m)->nq());
    for (const std::string& w : (*m)->warnings()) std::printf("warning: %s\n", w.c_str());
    return Status::Ok();
  }
  if (kind == "limits") {
    if (a.robot.empty()) return InvalidInput(path + ": a limits file needs --robot to be checked against");
    RobotLoadOptions o;
    o.limits_path = path;
    auto m = LoadRobot(a.robot, o);
    if (!m.ok()) return m.status();
    std::printf("%s: ok (limits for robot '%s')\n", path.c_str(), (*m)->name().c_str());
    return Status::Ok();
  }
  if (kind == "sketch") {
    auto s = ReadSketchCsv(path);
    if (!s.ok()) return s.status();
    std::printf("%s: ok (sketch, %zu samples, %.3f m in %.3f s)\n", path.c_str(), s->size(), s->Length(), s->duration());
    return Status::Ok();
  }
  if (kind == "path") {
    auto m = robot();
    if (!m.ok()) return m.status();
    auto p = ReadPathJson(path, **m, (*m)->NeutralConfiguration());
    if (!p.ok()) return p.status();
    std::printf("%s: ok (joint path, %d control points)\n", path.c_str(), p->basis.num_control_points());
    return Status::Ok();
  }
  if (kind == "trajectory") {
    auto m = robot();
    if (!m.ok()) return m.status();
    auto t = ReadTrajectoryFile(path, **m, (*m)->NeutralConfiguration());
    if (!t.ok()) return t.status();
    std::printf("%s: ok (trajectory, %d samples over %.3f s)\n", path.c_str(), t->samples(),
                t->samples() ? t->t.back() - t->t.front() : 0.0);
    return Status::Ok();
  }
  if (kind == "scene") {
    // What the editor checks before it replaces the open scene: the robot loads and has every point's link.
    auto s = ReadSceneFile(path);
    if (!s.ok()) return s.status();
    if (s->audio && !s->audio->file_resolved.empty()) {
      auto music = ReadAudioFile(s->audio->file_resolved);
      if (!music.ok()) return Status(music.status().code(), path + ": audio.file: " + music.status().message());
    }
    std::printf("%s: ok (scene, robot '%s', %zu points)\n", path.c_str(), s->model->name().c_str(), s->points.size());
    return Status::Ok();
  }
  if (kind == "audio") {
    auto a = ReadAudioFile(path);
    if (!a.ok()) return a.status();
    std::printf("%s: ok (audio, %.3f s, %d Hz, %d channels)\n", path.c_str(), a->duration(), a->sample_rate, a->channels);
    return Status::Ok();
  }
  if (kind == "obstacles") {
    auto o = ReadObstaclesFile(path);
    if (!o.ok()) return o.status();
    if (!a.robot.empty()) {
      // Placed around the robot: names that are the robot's own, and a robot
      // inside an obstacle (no pose keeps clear of it), are what solve refuses.
      auto m = robot();
      if (!m.ok()) return m.status();
      std::vector<std::string> warnings;
      auto world = LoadCollisionWorld(**m, *o, CollisionOptions{}, &warnings);
      if (!world.ok()) return world.status();
      if (*world) SM_RETURN_IF_ERROR((*world)->AlwaysCollidingStatus().WithContext(path));
    }
    std::printf("%s: ok (%zu obstacles)\n", path.c_str(), o->obstacles.size());
    return Status::Ok();
  }
  if (kind == "collision") {
    auto m = robot();
    if (!m.ok()) return m.status();
    auto pairs = ReadCollisionPairsFile(path);
    if (!pairs.ok()) return pairs.status();
    SM_RETURN_IF_ERROR(CheckCollisionPairs(*pairs, **m));
    std::printf("%s: ok (%zu pairs never checked, for robot '%s')\n", path.c_str(), pairs->disabled.size(),
                (*m)->name().c_str());
    return Status::Ok();
  }
  if (kind == "bvh") {
    auto b = ReadBvh(path);
    if (!b.ok()) return b.status();
    std::printf("%s: ok (BVH, %zu joints, %d frames)\n", path.c_str(), b->joints.size(), b->num_frames());
    return Status::Ok();
  }
  if (kind == "mesh") {
    auto mesh = LoadMesh(path);
    if (!mesh.ok()) return mesh.status();
    std::printf("%s: ok (mesh, %zu triangles)\n", path.c_str(), mesh->num_triangles());
    return Status::Ok();
  }
  return InvalidInput(path + ": cannot tell what kind of file this is (give --kind)");
}

int RunValidate(const ValidateArgs& a) {
  int worst = kExitOk;
  for (const std::string& f : a.files) {
    const Status s = ValidateOne(f, a.kind, a);
    if (!s.ok()) worst = std::max(worst, ReportError(s));
  }
  return worst;
}

}  // namespace

void RegisterValidateCommand(CLI::App& app, int& exit_code) {
  static ValidateArgs args;
  CLI::App* v = app.add_subcommand("validate", "Read files with sketchmimic's readers and report what is wrong");
  v->add_option("files", args.files, "Files: .urdf, .limits.json, sketch or trajectory .csv, path .json, "
                                     ".scene.json, .obstacles.json, .collision.json, .bvh, meshes, audio")
      ->required();
  v->add_option("--kind", args.kind, "Force the kind")
      ->check(CLI::IsMember({"urdf", "limits", "sketch", "path", "trajectory", "scene", "bvh", "mesh", "obstacles",
                             "collision", "audio"}));
  v->add_option("--robot", args.robot, "Robot to check limits, paths and trajectories against");
  v->add_option("--limits", args.limits, "Limits JSON for --robot");
  v->callback([&exit_code] { exit_code = RunValidate(args); });
}

}  // namespace sketchmimic::cli
