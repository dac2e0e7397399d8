#include "state/robot_library.hpp"

#include "io/collision_io.hpp"
#include "io/robot_loader.hpp"
#include "solve/collision_check.hpp"
#include "solve/pins.hpp"
#include "state/scene_document.hpp"

namespace sketchmimic::ui {

namespace {

// A scene's saved result, checked against the robot's current limits at 1 kHz
// (and, for a standing scene, its balance on the scene's stance: a stance
// that cannot be built restores nothing; the solve says why).
std::shared_ptr<const ResultView> RestoreResult(const SceneFile& scene, std::shared_ptr<const RobotModel> robot,
                                                const Document& doc, const RobotCollision* collision) {
  if (!scene.result) return nullptr;
  if (doc.collision.stance.enabled()) {
    auto standing = StandingModel(robot, doc.collision.stance,
                                  collision && collision->error.empty() ? &collision->shapes : nullptr);
    if (!standing.ok()) return nullptr;
    robot = *standing;
  }
  const RobotModel& model = *robot;
  auto trajectory = SceneTrajectory(*scene.result, model);
  if (!trajectory.ok()) return nullptr;
  const std::vector<MimicTarget> targets = doc.DrawnTargets();
  if (targets.empty() || !ValidateTargets(model, targets).ok()) return nullptr;
  auto param = ParameterizeTargets(targets);
  if (!param.ok()) return nullptr;
  SolveResult r;
  r.trajectory = std::move(trajectory).value();
  // Checked against the limits the scene planned with; ratios to the full limits.
  const auto planning = PlanningModel(robot, doc.settings);
  // J with the scene's weights, as a solve reports it (restored results said J 0).
  r.metrics = WithObjective(
      OfFullLimits(ComputeMetrics(*planning, targets, *param, r.trajectory, true, 1e-3), doc.settings.limit_scale),
      doc.settings.beta, doc.settings.gamma);
  // When the restored motion passes the scene's pins (when the limits would
  // allow them is the solve's to say).
  const std::vector<PosePin> pins = doc.DrawnPins();
  if (auto on_path = PinsOnPath(model, targets, *param, pins); on_path.ok()) {
    r.metrics.pins = PinOutcomes(model, targets, pins, *on_path, r.trajectory.scaling, {});
    for (std::string& w : PinWarnings(model, targets, r.metrics.pins)) r.metrics.warnings.push_back(std::move(w));
  }
  // Against the scene's obstacles, floor and self pairs, as a solve's result
  // is (a saved result restored unchecked said "collisions not checked",
  // even where an obstacle added since stands in its way).
  std::shared_ptr<const CollisionWorld> world;
  if (collision && collision->error.empty()) {
    auto built = SceneCollisionWorld(model, collision->shapes, collision->pairs, doc.collision);
    if (built.ok()) world = *built;
  }
  if (world) r.metrics.clearance = CheckTrajectoryClearance(model, *world, r.trajectory, nullptr);
  return BuildResultView(model, doc.points, doc.active_point, std::move(r), 0, world.get());
}

}  // namespace

RobotLibrary::RobotLibrary() : thread_([this] { Run(); }) {}

RobotLibrary::~RobotLibrary() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    quit_ = true;
    jobs_.clear();
  }
  wake_.notify_all();
  thread_.join();
}

uint64_t RobotLibrary::LoadRobot(const std::string& urdf, const std::string& limits) {
  std::lock_guard<std::mutex> lock(mutex_);
  const uint64_t id = next_id_++;
  jobs_.push_back(Job{id, urdf, limits, ""});
  wake_.notify_all();
  return id;
}

uint64_t RobotLibrary::LoadScene(const std::string& path) {
  std::lock_guard<std::mutex> lock(mutex_);
  const uint64_t id = next_id_++;
  jobs_.push_back(Job{id, "", "", path});
  wake_.notify_all();
  return id;
}

std::optional<LoadOutcome> RobotLibrary::Poll() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (outcomes_.empty()) return std::nullopt;
  LoadOutcome out = std::move(outcomes_.front());
  outcomes_.pop_front();
  return out;
}

void RobotLibrary::WaitIdle() {
  std::unique_lock<std::mutex> lock(mutex_);
  idle_.wait(lock, [this] { return jobs_.empty() && busy_.empty(); });
}

std::string RobotLibrary::Busy() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return busy_;
}

void RobotLibrary::Keep(const LoadedRobot& robot) {
  if (!robot.model) return;
  std::lock_guard<std::mutex> lock(mutex_);
  cache_.emplace(std::make_pair(robot.path, robot.limits), robot);
}

std::optional<LoadedRobot> RobotLibrary::Find(const std::string& urdf, const std::string& limits) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = cache_.find({urdf, limits});
  if (it == cache_.end()) return std::nullopt;
  return it->second;
}

void RobotLibrary::Run() {
  for (;;) {
    Job job;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [this] { return quit_ || !jobs_.empty(); });
      if (quit_) return;
      job = jobs_.front();
      jobs_.pop_front();
      busy_ = "loading " + (job.scene.empty() ? job.robot : job.scene);
    }
    LoadOutcome outcome = Execute(job);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (outcome.robot) cache_[{outcome.robot->path, outcome.robot->limits}] = *outcome.robot;
      outcomes_.push_back(std::move(outcome));
      busy_.clear();
    }
    idle_.notify_all();
  }
}

LoadOutcome RobotLibrary::Execute(const Job& job) {
  LoadOutcome out;
  out.id = job.id;
  LoadedRobot robot;
  std::optional<SceneFile> scene;
  if (!job.scene.empty()) {
    // Reading the scene loads its robot and resolves its points' links.
    auto read = ReadSceneFile(job.scene);
    if (!read.ok()) {
      out.status = read.status();
      return out;
    }
    scene = std::move(read).value();
    robot.path = scene->robot_resolved;
    robot.limits = scene->limits_resolved;
    robot.model = scene->model;
  } else {
    RobotLoadOptions load;
    load.limits_path = job.limits;
    auto model = sketchmimic::LoadRobot(job.robot, load);
    if (!model.ok()) {
      out.status = model.status();
      return out;
    }
    robot.path = job.robot;
    robot.limits = job.limits;
    robot.model = *model;
  }
  if (const auto cached = Find(robot.path, robot.limits)) {
    robot.geometry = cached->geometry;
    robot.collision = cached->collision;
  } else {
    robot.geometry = std::make_shared<const RobotGeometry>(LoadRobotGeometry(*robot.model));
    robot.collision = LoadRobotCollision(*robot.model);
  }
  if (scene) {
    out.restored = RestoreResult(*scene, robot.model, DocumentFromScene(*scene), robot.collision.get());
    out.scene = std::move(scene).value();
    out.scene_path = job.scene;
  }
  out.robot = robot;
  return out;
}

}  // namespace sketchmimic::ui
