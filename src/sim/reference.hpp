// The motion a tracking controller follows, between a trajectory file's
// samples: quintic Hermite on each interval through the samples' positions,
// velocities and accelerations (the three agree at the samples, and the
// reference is twice differentiable), held at the last pose after the end.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/status.hpp"
#include "robot/robot_model.hpp"
#include "timing/sampling.hpp"

namespace sketchmimic {

/// The same motion `factor` times as fast: times divided by it, velocities
/// times it, accelerations by its square, jerks by its cube; torques dropped
/// (they do not scale). factor 2 is "retimed to 0.5x its duration".
SampledTrajectory SpeedUp(const SampledTrajectory& samples, double factor);

class TrackingReference {
 public:
  /// From samples with the model's joints (by name, any order). A file
  /// without velocities or accelerations has them derived from its
  /// positions (central differences). At least two samples, times increasing.
  static Expected<TrackingReference> Create(const RobotModel& model, const SampledTrajectory& samples);

  double duration() const { return t_.back() - t_.front(); }
  /// At `time` seconds from the start (clamped: before 0 the first sample,
  /// after the end the last pose at rest).
  void Evaluate(double time, Eigen::VectorXd& q, Eigen::VectorXd& qd, Eigen::VectorXd& qdd) const;

 private:
  std::vector<double> t_;         // from 0
  Eigen::MatrixXd q_, qd_, qdd_;  // samples x model joints
  mutable int segment_ = 0;       // last segment used (times mostly increase)
};

}  // namespace sketchmimic
