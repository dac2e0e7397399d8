#include "solve/settings.hpp"

#include "core/text.hpp"
#include "geometric/path_fit.hpp"

namespace sketchmimic {

Status ValidateSettings(const SolveSettings& s) {
  GeometricOptions geometric;
  geometric.alpha = s.alpha;
  geometric.control_points = s.control_points;
  SM_RETURN_IF_ERROR(ValidateGeometricOptions(geometric));
  SM_RETURN_IF_ERROR(ValidateTimingWeights(s.beta, s.gamma));
  if (!(s.limit_scale > 0.0 && s.limit_scale <= 1.0)) {
    return InvalidInput("the limit scale must be in (0, 1], got " + FormatNumber(s.limit_scale));
  }
  return Status::Ok();
}

SolveOptions ApplySettings(const SolveSettings& s, SolveOptions base) {
  base.geometric.alpha = s.alpha;
  base.geometric.control_points = s.control_points;
  base.timing.beta = s.beta;
  base.timing.gamma = s.gamma;
  base.timing.tempo = s.tempo;
  return base;
}

std::shared_ptr<const RobotModel> PlanningModel(std::shared_ptr<const RobotModel> robot, const SolveSettings& s) {
  if (robot && !s.jerk_limits && robot->has_jerk_limits()) {
    robot = std::make_shared<const RobotModel>(WithoutJerkLimits(*robot));
  }
  if (robot && s.limit_scale > 0.0 && s.limit_scale < 1.0) {
    robot = std::make_shared<const RobotModel>(ScaleLimits(*robot, s.limit_scale));
  }
  return robot;
}

}  // namespace sketchmimic
