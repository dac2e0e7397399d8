#include "solve/profiles.hpp"

#include <algorithm>

#include "robot/robot_data.hpp"

namespace sketchmimic {

Expected<SpeedProfile> PointSpeedProfile(const RobotModel& model, const SketchParameterization& param, int index,
                                         const RobotPoint& point, const Trajectory& trajectory, int samples) {
  if (index < 0 || index >= param.num_sketches()) return InvalidInput("speed profile: no sketch " + std::to_string(index));
  if (samples < 1) return InvalidInput("speed profile: need at least one sample");
  RobotData data(model);
  Eigen::Matrix3Xd jac(3, model.nq());
  SpeedProfile profile;
  Eigen::VectorXd q, dq;
  for (int k = 0; k <= samples; ++k) {
    const double s = static_cast<double>(k) / samples, h = 0.004;
    const double lo = std::max(0.0, s - h), hi = std::min(1.0, s + h);
    const double dt = param.TimeAt(hi) - param.TimeAt(lo);
    const double dx = (param.PositionAt(index, hi) - param.PositionAt(index, lo)).norm();
    trajectory.path.Evaluate(s, &q, &dq);
    SM_RETURN_IF_ERROR(ForwardKinematics(model, data, q));
    SM_RETURN_IF_ERROR(PointJacobian(model, data, point, jac));
    profile.s.push_back(s);
    profile.desired.push_back(dt > 0 ? dx / dt : 0.0);
    profile.executed.push_back((jac * dq).norm() * trajectory.scaling.AtParameter(s).sd);
  }
  return profile;
}

}  // namespace sketchmimic
