// Robots and scenes are read on a background thread (URDF, limits and meshes
// through assimp can take seconds for a humanoid), and every robot loaded in a
// session stays cached, so that undoing a robot switch is instantaneous. The
// UI polls for finished loads once per frame and uploads meshes to the GPU.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "core/status.hpp"
#include "io/scene_io.hpp"
#include "state/result_view.hpp"
#include "state/robot_geometry.hpp"

namespace sketchmimic::ui {

/// A robot as the editor uses it: the model and its visual geometry.
struct LoadedRobot {
  std::string path;    ///< URDF as opened.
  std::string limits;  ///< Limits file given ("" for the sidecar).
  std::shared_ptr<const RobotModel> model;
  std::shared_ptr<const RobotGeometry> geometry;
  std::shared_ptr<const RobotCollision> collision;
};

struct LoadOutcome {
  uint64_t id = 0;
  Status status;
  std::optional<LoadedRobot> robot;
  std::optional<SceneFile> scene;                  ///< For scene loads.
  std::string scene_path;                          ///< The scene file read (scene loads).
  std::shared_ptr<const ResultView> restored;      ///< A scene's saved result, checked against today's limits.
};

class RobotLibrary {
 public:
  RobotLibrary();
  ~RobotLibrary();
  RobotLibrary(const RobotLibrary&) = delete;
  RobotLibrary& operator=(const RobotLibrary&) = delete;

  /// Starts loading a robot (or a scene and its robot); returns the job's id.
  uint64_t LoadRobot(const std::string& urdf, const std::string& limits);
  uint64_t LoadScene(const std::string& path);
  /// A finished load, if any (non-blocking). Loaded robots are cached by then.
  std::optional<LoadOutcome> Poll();
  /// Blocks until no load is queued or running.
  void WaitIdle();
  /// What is being loaded ("" when idle), for the progress panel.
  std::string Busy() const;
  /// A robot loaded earlier in this session.
  std::optional<LoadedRobot> Find(const std::string& urdf, const std::string& limits) const;
  /// Keeps a robot loaded elsewhere (unless one of its path and limits is
  /// kept already), so that an undo back to it never loads it again.
  void Keep(const LoadedRobot& robot);

 private:
  struct Job {
    uint64_t id = 0;
    std::string robot, limits, scene;
  };
  void Run();
  LoadOutcome Execute(const Job& job);

  mutable std::mutex mutex_;
  std::condition_variable wake_, idle_;
  std::deque<Job> jobs_;
  std::deque<LoadOutcome> outcomes_;
  std::map<std::pair<std::string, std::string>, LoadedRobot> cache_;
  std::string busy_;
  uint64_t next_id_ = 1;
  bool quit_ = false;
  std::thread thread_;
};

}  // namespace sketchmimic::ui
