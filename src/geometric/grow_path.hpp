// Stage 1's starting point for a stroke that grew while it was being drawn
// (the editor fits the stroke as it is drawn): the fit of its first part,
// continued by inverse kinematics along the part drawn since.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/status.hpp"
#include "robot/kinematics.hpp"
#include "sketch/parameterization.hpp"
#include "sketch/target.hpp"
#include "spline/bspline.hpp"

namespace sketchmimic {

/// Control points on `basis` for `targets` (the grown strokes, parameterized
/// by `sketch`). At each of 4 x (control points) parameters, the sketch time
/// there picks the configuration: the earlier path's at the same sketch time
/// where the earlier, shorter sketch covers it, else IK continued from the
/// configuration before. The control points are their least-squares fit,
/// clamped into the joint limits. Joints the targets do not move keep the
/// earlier path's values (IK does not move them).
Expected<Eigen::MatrixXd> GrowControlPoints(const RobotModel& model, const std::vector<MimicTarget>& targets,
                                            const SketchParameterization& sketch, const BSplineBasis& basis,
                                            const JointPath& earlier, const SketchParameterization& earlier_sketch);

}  // namespace sketchmimic
