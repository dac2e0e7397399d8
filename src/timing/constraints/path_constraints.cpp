#include "timing/constraints/path_constraints.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "robot/dynamics.hpp"

namespace sketchmimic {

double SpeedCapAt(const std::vector<double>& cap, double u) {
  if (cap.size() < 2) return std::numeric_limits<double>::infinity();
  const int k = static_cast<int>(cap.size()) - 1;
  u = std::clamp(u, 0.0, static_cast<double>(k));
  const int i = std::min(static_cast<int>(u), k - 1);
  const double w = u - i;
  return (1.0 - w) * cap[i] + w * cap[i + 1];
}

Status PathConstraints::Init(std::shared_ptr<const RobotModel> model, const JointPath& path, int segments,
                             double t_ref, bool torque, std::vector<double> speed_cap) {
  if (!speed_cap.empty() && static_cast<int>(speed_cap.size()) != segments + 1) {
    return Internal("the speed cap needs one value per node");
  }
  model_ = std::move(model);
  path_ = path;
  k_ = segments;
  h_ = 1.0 / segments;
  t_ref_ = t_ref;
  torque_ = torque;
  speed_cap_ = std::move(speed_cap);
  return Status::Ok();
}

Status PathConstraints::EvaluatePoint(PathPoint& p, bool third, RobotData* data) const {
  path_.Evaluate(ParamOf(p.segment, p.lambda), &p.q, &p.dq, &p.ddq, third ? &p.dddq : nullptr);
  if (!data) return Status::Ok();
  const int n = model_->nq();
  p.a.setZero(n);
  p.b.setZero(n);
  p.c.setZero(n);
  if (torque_) SM_RETURN_IF_ERROR(PathDynamics(*model_, *data, p.q, p.dq, p.ddq, p.a, p.b, p.c));
  return Status::Ok();
}

std::pair<int, long> PathConstraints::PointKey(int segment, double lambda) {
  return {segment, std::lround(lambda * 1e9)};
}

Status PathConstraints::CannotHoldAtRest(int joint, double s, const char* what) const {
  char buffer[256];
  std::snprintf(buffer, sizeof(buffer),
                "joint '%s' cannot hold the path at s = %.3f against gravity: the %s needed at rest exceeds its limit",
                model_->DofName(joint).c_str(), s, what);
  return Status(StatusCode::kInfeasible, buffer);
}

}  // namespace sketchmimic
