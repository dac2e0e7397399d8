// Stage 1's starting point (paper IV-B): IK-seeded control points, and the
// geometric error f_g that picks the best of several seeds.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "collision/collision_world.hpp"
#include "core/status.hpp"
#include "robot/kinematics.hpp"
#include "sketch/parameterization.hpp"
#include "sketch/target.hpp"
#include "spline/bspline.hpp"

namespace sketchmimic {

/// Initial control points (paper IV-B): p_1 = IK(seed, x(0)),
/// p_i = IK(p_{i-1}, x(argmax N_i)), for several seeds; keeps the path
/// closest to the sketch. Target k follows sketch k of `sketch`. With a
/// collision world, twice the seeds are tried and a path is scored by its
/// error plus 10 x its mean depth below the margin (m), so the seed that
/// stays clear wins: the penalty of stage 1 cannot pull an arm that starts
/// deep in the floor out of it when the depth is stationary there.
Expected<Eigen::MatrixXd> InitialControlPoints(const RobotModel& model, const std::vector<MimicTarget>& targets,
                                               const SketchParameterization& sketch, const BSplineBasis& basis,
                                               int num_seeds, unsigned seed, const CollisionWorld* world = nullptr);

/// f_g of a path at `samples` uniform parameters with trapezoid weights (m^2, weighted).
double GeometricError(const RobotModel& model, RobotData& data, const std::vector<MimicTarget>& targets,
                      const SketchParameterization& sketch, const JointPath& path, int samples);

/// Control points on `basis` whose path passes closest (least squares) to
/// configurations `q` (one row per parameter in `s`), clamped into the joint limits.
Eigen::MatrixXd FitControlPointsToConfigurations(const RobotModel& model, const BSplineBasis& basis,
                                                 const std::vector<double>& s, const Eigen::MatrixXd& q);

/// Trapezoid weights of m uniform samples on [0, 1] (they sum to 1).
std::vector<double> TrapezoidWeights(int m);

}  // namespace sketchmimic
