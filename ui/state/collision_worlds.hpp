// The collision worlds of the document's robot and collision settings, built
// on a thread of their own. Building one tests every pair in 200 random
// configurations for the ones always within the margin
// (CollisionWorld::Create): 11 ms on the G1 (21 ms the first time), a frame
// lost on every margin or obstacle edit were it on the UI thread. Each robot
// and settings are built once (the last few are kept), the newest asked for
// first; the solve worker waits for the world its request names, the UI draws
// with the last one ready.
#pragma once

#include <condition_variable>
#include <deque>
#include <future>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "collision/collision_world.hpp"
#include "core/status.hpp"
#include "robot/robot_model.hpp"
#include "state/robot_geometry.hpp"
#include "solve/settings.hpp"

namespace sketchmimic::ui {

/// A world, or why there is none (null: the settings check nothing).
using BuiltWorld = Expected<std::shared_ptr<const CollisionWorld>>;

class CollisionWorlds {
 public:
  CollisionWorlds();
  ~CollisionWorlds();
  CollisionWorlds(const CollisionWorlds&) = delete;
  CollisionWorlds& operator=(const CollisionWorlds&) = delete;

  /// The world of `model` with its shapes and pairs under `settings`,
  /// building it (behind any build queued before) unless it is built or
  /// being built. Never blocks.
  std::shared_future<BuiltWorld> Request(std::shared_ptr<const RobotModel> model,
                                         std::shared_ptr<const RobotCollision> collision,
                                         const CollisionSettings& settings);
  /// Blocks until nothing is queued or building (for scripts and tests).
  void WaitIdle();
  /// Worlds built so far (each robot and settings once).
  int builds() const;

 private:
  struct Entry {
    std::shared_ptr<const RobotModel> model;  // held: a later robot never takes its address
    CollisionSettings settings;
    std::shared_future<BuiltWorld> world;
  };
  struct Job {
    std::shared_ptr<const RobotModel> model;
    std::shared_ptr<const RobotCollision> collision;
    CollisionSettings settings;
    std::promise<BuiltWorld> promise;
  };
  void Run();

  mutable std::mutex mutex_;
  std::condition_variable wake_, idle_;
  std::vector<Entry> entries_;  // newest last
  std::deque<Job> jobs_;
  bool building_ = false, quit_ = false;
  int builds_ = 0;
  std::thread thread_;
};

}  // namespace sketchmimic::ui
