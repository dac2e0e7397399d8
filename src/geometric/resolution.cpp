#include "geometric/resolution.hpp"

#include <algorithm>
#include <cmath>

#include "core/text.hpp"
#include "geometric/path_fit.hpp"
#include "ik/ik.hpp"
#include "robot/robot_data.hpp"

namespace sketchmimic {

int AutomaticControlPoints(const std::vector<MimicTarget>& targets) {
  double turns = 0.0;
  for (const MimicTarget& t : targets) turns = std::max(turns, StrokeTurns(t.stroke));
  const int count = static_cast<int>(std::lround(8.0 + 6.0 * turns));
  return std::clamp(count, kMinAutomaticControlPoints, kMaxAutomaticControlPoints);
}

namespace {

double Extent(const std::vector<MimicTarget>& targets) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  for (const MimicTarget& t : targets) {
    for (const Eigen::Vector3d& x : t.stroke.x) {
      lo = lo.cwiseMin(x);
      hi = hi.cwiseMax(x);
    }
  }
  return (hi - lo).norm();
}

}  // namespace

double ReachableRms(const RobotModel& model, const std::vector<MimicTarget>& targets,
                    const SketchParameterization& param, const JointPath& path, int samples,
                    const CollisionWorld* world) {
  constexpr double kTolerance = 1e-4;  // m below the margin still counted as keeping it
  RobotData data(model);
  IkOptions ik;
  ik.max_iterations = 60;
  ik.tolerance = 1e-4;
  double weight_sum = 0.0, reach_sq = 0.0;
  for (const double w : param.weights()) weight_sum += w;
  for (int i = 0; i < samples; ++i) {
    const double s = samples > 1 ? static_cast<double>(i) / (samples - 1) : 0.0;
    std::vector<IkTarget> goals;
    for (size_t k = 0; k < targets.size(); ++k) {
      goals.push_back(IkTarget{targets[k].point, param.PositionAt(static_cast<int>(k), s),
                               param.weights()[k] / std::max(weight_sum, 1e-300)});
    }
    auto reached = SolveIk(model, data, goals, path.Position(s), ik);
    if (!reached.ok()) continue;
    double error = reached->error;
    if (world && !world->empty() && ForwardKinematics(model, data, reached->q).ok() &&
        world->Closest(model, data).distance < world->options().margin - kTolerance &&
        ForwardKinematics(model, data, path.Position(s)).ok()) {
      // Not a place the robot may go: the path's own distance there (as IK weighs it).
      double path_sq = 0.0;
      for (const IkTarget& g : goals) path_sq += g.weight * (PointPosition(model, data, g.point) - g.position).squaredNorm();
      error = std::max(error, std::sqrt(path_sq));
    }
    reach_sq += error * error;
  }
  return std::sqrt(reach_sq / std::max(samples, 1));
}

std::string ReachWarning(const RobotModel& model, const std::vector<MimicTarget>& targets,
                         const SketchParameterization& param, const JointPath& path, double geometric_mse,
                         const CollisionWorld* world) {
  const double rms = std::sqrt(geometric_mse), extent = Extent(targets);
  if (!(rms > std::max(0.01, 0.02 * extent))) return {};
  constexpr int kSamples = 60;
  const double reach = ReachableRms(model, targets, param, path, kSamples);
  const int count = path.basis.num_control_points();
  const bool clear = world && !world->empty();
  const double reach_clear = clear ? ReachableRms(model, targets, param, path, kSamples, world) : reach;
  // The robot could follow the stroke but not without breaking the margin:
  // the collision world, not the control points, keeps it away.
  if (reach < rms / 3.0 && !(reach_clear < rms / 3.0)) return {};
  // Inverse kinematics gets to within a third of the path's distance (and
  // keeps clear there): the robot can follow the stroke, the path cannot bend
  // often enough.
  if (reach_clear < rms / 3.0) {
    const int suggest = std::min(kMaxControlPoints, 2 * count);
    return StrFormat(
        "the path stays %.3g m (RMS) from the sketch, though the robot can reach it to %.3g m: %d control points "
        "are too few for this stroke (try %d)",
        rms, reach_clear, count, suggest);
  }
  if (!(rms > std::max(0.05, 0.1 * extent))) return {};
  return StrFormat("the robot stays %.3g m (RMS) from the sketch, which spans %.3g m: much of it is out of reach "
                   "(inverse kinematics gets no closer than %.3g m)",
                   rms, extent, reach);
}

}  // namespace sketchmimic
