// Stage 1's starting point (paper IV-B): IK-seeded control points, and the
// geometric error f_g that picks the best of several seeds.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/status.hpp"
#include "robot/kinematics.hpp"
#include "sketch/parameterization.hpp"
#include "sketch/target.hpp"
#include "spline/bspline.hpp"

namespace sketchmimic {

/// Initial control points (paper IV-B): p_1 = IK(seed, x(0)),
/// p_i = IK(p_{i-1}, x(argmax N_i)), for several seeds; keeps the path
/// closest to the sketch. Target k follows sketch k of `sketch`.
Expected<Eigen::MatrixXd> InitialControlPoints(const RobotModel& model, const std::vector<MimicTarget>& targets,
                                               const SketchParameterization& sketch, const BSplineBasis& basis,
                                               int num_seeds, unsigned seed);

/// f_g of a path at `samples` uniform parameters with trapezoid weights (m^2, weighted).
double GeometricError(const RobotModel& model, RobotData& data, const std::vector<MimicTarget>& targets,
                      const SketchParameterization& sketch, const JointPath& path, int samples);

/// Trapezoid weights of m uniform samples on [0, 1] (they sum to 1).
std::vector<double> TrapezoidWeights(int m);

}  // namespace sketchmimic
