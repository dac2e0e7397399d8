#include "io/robot_loader.hpp"

#include "core/file_util.hpp"
#include "core/guard.hpp"

namespace sketchmimic {

Expected<std::shared_ptr<const RobotModel>> LoadRobot(const std::string& urdf_path, const RobotLoadOptions& options) {
  return GuardApi("loading a robot", [&]() -> Expected<std::shared_ptr<const RobotModel>> {
    auto text = ReadFile(urdf_path, size_t(256) << 20);
    if (!text.ok()) return text.status();
    auto model = ParseUrdf(*text, urdf_path, DirectoryOf(urdf_path));
    if (!model.ok()) return model.status();
    std::string limits_path = options.limits_path;
    if (limits_path.empty() && options.use_sidecar) {
      const std::string sidecar = SidecarLimitsPath(urdf_path);
      if (FileExists(sidecar)) limits_path = sidecar;
    }
    RobotDescription d = model->description();
    d.source_path = urdf_path;
    if (!limits_path.empty()) {
      auto limited = ApplyLimitsFile(RobotModel(std::move(d)), limits_path);
      if (!limited.ok()) return limited.status();
      return std::shared_ptr<const RobotModel>(std::make_shared<RobotModel>(std::move(limited).value()));
    }
    if (model->nq() > 0) {
      d.warnings.push_back("no limits file (" + SidecarLimitsPath(urdf_path) +
                           "): acceleration limits are missing, so trajectories cannot be planned");
    }
    return std::shared_ptr<const RobotModel>(std::make_shared<RobotModel>(std::move(d)));
  });
}

}  // namespace sketchmimic
