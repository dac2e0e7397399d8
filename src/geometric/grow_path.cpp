#include "geometric/grow_path.hpp"

#include <algorithm>

#include "geometric/initial_path.hpp"
#include "ik/ik.hpp"

namespace sketchmimic {

Expected<Eigen::MatrixXd> GrowControlPoints(const RobotModel& model, const std::vector<MimicTarget>& targets,
                                            const SketchParameterization& sketch, const BSplineBasis& basis,
                                            const JointPath& earlier, const SketchParameterization& earlier_sketch) {
  SM_RETURN_IF_ERROR(CheckHasJoints(model));
  SM_RETURN_IF_ERROR(ValidateTargets(model, targets));
  if (static_cast<int>(targets.size()) != sketch.num_sketches()) return InvalidInput("one sketch per target is needed");
  if (earlier.nq() != model.nq() || earlier.basis.num_control_points() < BSplineBasis::kOrder) {
    return InvalidInput("the earlier path is not a path of this robot");
  }
  RobotData data(model);
  const int ncp = basis.num_control_points();
  const int m = 4 * ncp;
  const std::vector<double> s = UniformParameters(m);
  Eigen::MatrixXd q_samples(m, model.nq());
  std::vector<IkTarget> ik_targets(targets.size());
  const double earlier_end = earlier_sketch.start_time() + earlier_sketch.duration();
  Eigen::VectorXd q = earlier.Position(0.0);
  for (int i = 0; i < m; ++i) {
    const double time = sketch.start_time() + sketch.TimeAt(s[i]);
    if (time <= earlier_end) {
      const double t = std::max(0.0, time - earlier_sketch.start_time());
      q = earlier.Position(std::clamp(earlier_sketch.ParameterAtTime(t), 0.0, 1.0));
    } else {
      for (size_t k = 0; k < targets.size(); ++k) {
        ik_targets[k] = IkTarget{targets[k].point, sketch.PositionAt(static_cast<int>(k), s[i]), sketch.weights()[k]};
      }
      IkOptions options;
      options.max_iterations = 30;
      auto ik = SolveIk(model, data, ik_targets, q, options);
      if (!ik.ok()) return ik.status();
      q = ik->q;
    }
    q_samples.row(i) = q.transpose();
  }
  return FitControlPointsToConfigurations(model, basis, s, q_samples);
}

}  // namespace sketchmimic
