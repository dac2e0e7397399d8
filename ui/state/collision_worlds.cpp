#include "state/collision_worlds.hpp"

#include <utility>

#include "io/collision_io.hpp"

namespace sketchmimic::ui {

namespace {

constexpr size_t kKept = 8;  // worlds kept: a few undo steps of collision edits

}  // namespace

CollisionWorlds::CollisionWorlds() : thread_([this] { Run(); }) {}

CollisionWorlds::~CollisionWorlds() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    quit_ = true;
    // A solve waiting on a world that will not be built stops waiting.
    for (Job& job : jobs_) job.promise.set_value(Status(StatusCode::kCancelled, "the editor is closing"));
    jobs_.clear();
  }
  wake_.notify_all();
  thread_.join();
}

std::shared_future<BuiltWorld> CollisionWorlds::Request(std::shared_ptr<const RobotModel> model,
                                                        std::shared_ptr<const RobotCollision> collision,
                                                        const CollisionSettings& settings) {
  std::lock_guard<std::mutex> lock(mutex_);
  for (size_t i = 0; i < entries_.size(); ++i) {
    if (entries_[i].model == model && entries_[i].settings == settings) {
      Entry found = entries_[i];  // the most recently asked for stays longest
      entries_.erase(entries_.begin() + static_cast<long>(i));
      entries_.push_back(found);
      return found.world;
    }
  }
  Job job{model, std::move(collision), settings, {}};
  Entry entry{std::move(model), settings, job.promise.get_future().share()};
  jobs_.push_front(std::move(job));  // the newest settings first: a dragged margin queues many
  entries_.push_back(entry);
  if (entries_.size() > kKept) entries_.erase(entries_.begin());
  wake_.notify_all();
  return entry.world;
}

void CollisionWorlds::WaitIdle() {
  std::unique_lock<std::mutex> lock(mutex_);
  idle_.wait(lock, [this] { return jobs_.empty() && !building_; });
}

int CollisionWorlds::builds() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return builds_;
}

void CollisionWorlds::Run() {
  for (;;) {
    Job job;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [this] { return quit_ || !jobs_.empty(); });
      if (quit_) return;
      job = std::move(jobs_.front());
      jobs_.pop_front();
      building_ = true;
    }
    BuiltWorld world = std::shared_ptr<const CollisionWorld>();
    if (!job.collision) {
      world = Status(StatusCode::kInvalidInput, "the robot's collision geometry is not loaded");
    } else if (!job.collision->error.empty()) {
      world = Status(StatusCode::kInvalidInput, job.collision->error);
    } else {
      world = SceneCollisionWorld(*job.model, job.collision->shapes, job.collision->pairs, job.settings);
    }
    job.promise.set_value(std::move(world));
    {
      std::lock_guard<std::mutex> lock(mutex_);
      building_ = false;
      ++builds_;
    }
    idle_.notify_all();
  }
}

}  // namespace sketchmimic::ui
