#include "timing/constraints/path_constraints.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/text.hpp"
#include "robot/dynamics.hpp"
#include "robot/stance.hpp"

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
  if (!torque_) return Status::Ok();
  if (!balance()) return PathDynamics(*model_, *data, p.q, p.dq, p.ddq, p.a, p.b, p.c);
  PathWrench w;
  SM_RETURN_IF_ERROR(PathDynamics(*model_, *data, p.q, p.dq, p.ddq, p.a, p.b, p.c, &w));
  const Stance& stance = *model_->stance();
  const int rows = stance.num_rows();
  p.ba.resize(rows);
  p.bb.resize(rows);
  p.bc.resize(rows);
  const Eigen::Vector3d root = Eigen::Vector3d::Zero();
  BalanceRows(stance, AboutOrigin(stance, w.a, root), p.ba);
  BalanceRows(stance, AboutOrigin(stance, w.b, root), p.bb);
  BalanceRows(stance, AboutOrigin(stance, w.c, root), p.bc);
  return Status::Ok();
}

bool PathConstraints::balance() const {
  return torque_ && model_ && model_->stance() && model_->stance()->settings.balance && model_->has_inertials();
}

Status PathConstraints::CannotStandAtRest(int row, double s) const {
  const Stance& stance = *model_->stance();
  const int edges = static_cast<int>(stance.edge_normal.size());
  char buffer[320];
  if (row < edges) {
    std::snprintf(buffer, sizeof(buffer),
                  "the robot cannot stand on %s at s = %.3f: its centre of mass is outside the support polygon "
                  "shrunk by %.3g m even at rest",
                  Join(stance.settings.links, " and ").c_str(), s, stance.settings.margin);
  } else {
    std::snprintf(buffer, sizeof(buffer), "the robot cannot stand at s = %.3f: friction %.3g cannot hold it at rest",
                  s, stance.settings.friction);
  }
  return Status(StatusCode::kInfeasible, buffer);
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
