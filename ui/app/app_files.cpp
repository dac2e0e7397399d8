// The editor's file actions: scenes, exports through the one export pipeline,
// sketch and motion-capture imports, points added by name.
#include <filesystem>
#include <future>
#include <tuple>

#include "app/app.hpp"
#include "io/path_io.hpp"
#include "io/sketch_io.hpp"
#include "io/trajectory_io.hpp"
#include "state/scene_document.hpp"
#include "solve/export.hpp"

namespace sketchmimic::ui {

Status App::SaveScene(const std::string& path) {
  if (!state_.model()) return InvalidInput("no robot to save a scene of");
  SceneFile scene = SceneFromDocument(state_.doc(), state_.robot().model, path);
  const OrbitCamera& c = viewport_.camera;
  scene.camera = SceneCamera{c.target, c.distance, c.yaw, c.pitch, c.orthographic};
  scene.joints.assign(q_.data(), q_.data() + q_.size());
  if (has_current_result()) scene.result = MakeSceneResult(state_.model()->DofNames(), state_.view()->result.trajectory);
  const Status written = WriteSceneFile(path, scene);
  if (written.ok() && !(autosave_.enabled() && path == autosave_.path())) {
    clean_revision_ = state_.revision();
    SetSceneFile(path);
  }
  return written;
}

Status App::ExportTrajectory(const std::string& path, const std::string& format, double rate_hz) {
  return StartExportTrajectory(path, format, rate_hz).get();
}

std::shared_future<Status> App::StartExportTrajectory(const std::string& path, const std::string& format_name,
                                                      double rate_hz) {
  const auto ready = [](Status s) {
    std::promise<Status> p;
    p.set_value(std::move(s));
    return p.get_future().share();
  };
  if (!has_current_result()) return ready(InvalidInput("no current result to export (solve first)"));
  auto format = ParseTrajectoryFormat(format_name);
  if (!format.ok()) return ready(format.status());
  ExportOptions options;
  options.rate_hz = rate_hz;
  options.origin = "sketchmimic trajectory (editor export)";
  std::tie(options.section_from, options.section_to) = ExportSection();
  // The result shown and its robot, kept alive by the thread: an edit or a
  // new result meanwhile does not change what is written.
  std::shared_ptr<const ResultView> view = state_.shared_view();
  std::shared_ptr<const RobotModel> model = state_.robot().model;
  return std::async(std::launch::async, [view, model, options, path, format = *format]() -> Status {
           const SolveResult& result = view->result;
           auto samples = ExportSamples(*model, result.trajectory, result.metrics, options);
           if (!samples.ok()) return samples.status();
           return WriteTrajectory(path, *samples, format);
         })
      .share();
}

Status App::ExportPath(const std::string& path) {
  if (!has_current_result()) return InvalidInput("no current result to export (solve first)");
  return WritePathJson(path, state_.view()->result.trajectory.path, state_.model()->DofNames());
}

Status App::AddPoint(const std::string& link, const Eigen::Vector3d& offset) {
  const RobotModel* model = state_.model();
  const auto index = model ? model->FindLink(link) : std::nullopt;
  if (!index) return InvalidInput("robot has no link '" + link + "'");
  if (model->links()[*index].body == 0) return InvalidInput("link '" + link + "' is fixed to the robot's base");
  Document& doc = state_.edit();
  doc.points.push_back(MimicTarget{RobotPoint{*index, offset}, Sketch{}, 1.0});
  doc.active_point = static_cast<int>(doc.points.size()) - 1;
  state_.CommitEdit();
  return Status::Ok();
}

Status App::ImportSketch(const std::string& path) {
  auto sketch = ReadSketchCsv(path);
  if (!sketch.ok()) return sketch.status();
  if (state_.doc().active_point < 0) return InvalidInput("pick a point on the robot first");
  Document& doc = state_.edit();
  doc.SetStroke(doc.active_point, *sketch);
  state_.CommitEdit();
  return Status::Ok();
}

Status App::OpenBvh(const std::string& path) {
  const Status s = mocap_.Open(path);
  if (!s.ok()) SetMessage(s.message(), true);
  return s;
}

}  // namespace sketchmimic::ui
