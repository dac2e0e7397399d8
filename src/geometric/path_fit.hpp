// Stage 1: fit a clamped cubic B-spline joint path to the sketch (paper eq. 5)
//
//   min_P  f_g(P) + alpha f_c(P)   s.t.  q_min <= P_i <= q_max
//
// f_g = sum_i w_i sum_k W_k ||FK_k(p(s_i)) - x_k(s_i)||^2 over collocation
// points s_i (trapezoid weights w_i summing to 1, so f_g approximates the
// integral of eq. 3), and f_c = integral_0^1 ||p''(s)||^2 ds computed exactly.
// The box constraints on control points keep the whole path within the joint
// limits (convex-hull property). Target k follows sketch k of the
// parameterization (sketch/target.hpp's ParameterizeTargets). The initial
// path is in geometric/initial_path.hpp.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "collision/collision_world.hpp"
#include "core/progress.hpp"
#include "core/status.hpp"
#include "robot/kinematics.hpp"
#include "sketch/parameterization.hpp"
#include "sketch/target.hpp"
#include "spline/bspline.hpp"
#include "spline/knots.hpp"

namespace sketchmimic {

enum class HessianMode {
  kExact,          ///< Exact Hessian: J^T J plus the residual-weighted second derivatives of FK.
  kGaussNewton,    ///< J^T J only (plus the exact smoothing term).
  kLimitedMemory,  ///< Ipopt's L-BFGS.
};

enum class GeometricSolver {
  kBoundedNewton,  ///< Banded bound-constrained Newton / Levenberg-Marquardt (optim/bounded_newton.hpp).
  kIpopt,          ///< Ipopt (the cross-check).
};

/// GeometricOptions::control_points: as many as the strokes need (geometric/resolution.hpp).
inline constexpr int kAutomaticControlPoints = 0;

/// Far more than a sketch needs; bounds memory (dense Hessians are n_cp x n per block).
inline constexpr int kMaxControlPoints = 1000;

/// The settle tolerance of a step of stage 1's penalty continuation: a
/// clearance round (the weight raised tenfold) or a refit after the dense
/// check (collision points added). Each starts from a fit and moves it a
/// little; run to the first solve's 1e-5 they spent most of their 200
/// iterations on the redundant arms' slide (docs/performance.md: the G1 golf
/// scene 5.0 -> 1.9 s, RMS within 0.8 %, duration within 1.8 %).
inline constexpr double kContinuationSettle = 1e-3;

struct GeometricOptions {
  double alpha = 0.0;              ///< Smoothing weight.
  /// kAutomaticControlPoints: from the strokes' turning (AutomaticControlPoints).
  int control_points = kAutomaticControlPoints;
  int collocation_points = 0;      ///< 0: max(100, 8 * control_points).
  KnotOptions knots;
  bool curvature_knots = true;     ///< false: uniform knots.
  int ik_seeds = 4;                ///< Initial paths tried (neutral pose + seeded random poses).
  unsigned seed = 1;               ///< Random seed for the re-seeds.
  HessianMode hessian = HessianMode::kExact;
  GeometricSolver solver = GeometricSolver::kBoundedNewton;
  int max_iterations = 200;
  double tolerance = 1e-9;         ///< Relative to the initial objective.
  /// Pairs that keep `margin` apart (null or empty: no clearance term, and
  /// stage 1 costs what it costs without collisions).
  std::shared_ptr<const CollisionWorld> collision;
  /// The clearance penalty's first weight (raised tenfold until the margin holds).
  double collision_weight = 1e3;
  /// Stop once ten Newton iterations gain less than this share of the
  /// objective (BoundedNewtonOptions::settle_tolerance). The clearance
  /// rounds and the dense check's refits use at least kContinuationSettle.
  double settle_tolerance = 1e-5;

  bool operator==(const GeometricOptions& other) const = default;
};

/// Checks the ranges of control points, iterations, collocation points and alpha.
Status ValidateGeometricOptions(const GeometricOptions& options);

/// How stage 1's solver ended (failures are error statuses).
enum class PathFitStatus {
  kConverged,       ///< The solver met its tolerance.
  kIterationLimit,  ///< It stopped at max_iterations; the path is the last iterate.
};
const char* PathFitStatusName(PathFitStatus status);

struct GeometricResult {
  JointPath path;
  double objective = 0.0;          ///< f_g + alpha f_c at the solution.
  double geometric_error = 0.0;    ///< f_g (m^2, weighted).
  double smoothness = 0.0;         ///< f_c.
  double initial_geometric_error = 0.0;
  int iterations = 0;
  /// The projected gradient (max norm, unscaled) the tolerance was relative
  /// to: the start's for a cold fit, the one passed in for a warm start.
  double reference_gradient = 0.0;
  double init_ms = 0.0;            ///< Knots and IK-seeded initial path.
  double solve_ms = 0.0;           ///< The solver (bounded Newton or Ipopt).
  PathFitStatus status = PathFitStatus::kConverged;
  /// With a collision world: the closest pair at the collision points, the
  /// penalty weight that held the margin and the re-solves it took.
  bool collision_checked = false;
  double clearance = 0.0;
  double clearance_s = 0.0;
  std::string clearance_pair;
  double collision_weight = 0.0;
  int collision_rounds = 0;
  int collision_points = 0;
  /// Standing (model.stance()): the resting centre of mass's smallest margin
  /// inside the shrunk support polygon at the collocation points (m; < 0
  /// outside), where, the balance term's weight and its re-solves.
  bool balance_checked = false;
  double com_margin = 0.0;
  double com_margin_s = 0.0;
  double balance_weight = 0.0;
  int balance_rounds = 0;
};

/// Where a fit starts and what earlier fits of the same strokes left: the
/// solver's own state (SketchSolver keeps it), not an option a user sets.
struct FitStart {
  /// A path with the same number of control points (e.g. the previous
  /// result when only alpha changed): its knots and control points are the
  /// starting point and no IK is run. Null: IK-seeded.
  const JointPath* path = nullptr;
  /// Extra collision points beyond the collocation points (from the dense
  /// check's refinement), in [0, 1].
  std::vector<double> collision_points;
  /// Stage 1's tolerance is relative to this projected gradient of f_g +
  /// alpha f_c (0: the start's). A warm start passes its cold fit's
  /// (GeometricResult::reference_gradient) so it stops as early as that did.
  double reference_gradient = 0.0;
};

/// Runs stage 1 from `start`.
Expected<GeometricResult> FitPath(const RobotModel& model, const std::vector<MimicTarget>& targets,
                                  const SketchParameterization& sketch, const GeometricOptions& options,
                                  const FitStart& start, const ProgressCallback& progress = {},
                                  const StopToken& stop = {});
/// Runs stage 1, cold or from `warm_start` (FitStart::path).
Expected<GeometricResult> FitPath(const RobotModel& model, const std::vector<MimicTarget>& targets,
                                  const SketchParameterization& sketch, const GeometricOptions& options,
                                  const JointPath* warm_start = nullptr, const ProgressCallback& progress = {},
                                  const StopToken& stop = {});

/// The knots stage 1 puts on these strokes: curvature-based (or uniform) with
/// the configured count, or the automatic count (AutomaticControlPoints).
BSplineBasis PathBasis(const std::vector<MimicTarget>& targets, const SketchParameterization& sketch,
                       const GeometricOptions& options);

/// Joints on no mimicked point's chain from the root (a humanoid's legs and
/// other arm under one hand's stroke): stage 1 holds them at the neutral pose.
std::vector<bool> UnusedJoints(const RobotModel& model, const std::vector<MimicTarget>& targets);

/// Control points (n_cp x nq) as one vector z[a * nq + j] = P(a, j), the
/// order of stage 1's variables (PathFitEvaluation), and back.
Eigen::VectorXd FlattenControlPoints(const Eigen::MatrixXd& control_points);
Eigen::MatrixXd UnflattenControlPoints(const Eigen::Ref<const Eigen::VectorXd>& z, int num_control_points, int nq);

/// The stage-1 objective f_g + alpha f_c, its gradient and its (dense) exact or
/// Gauss-Newton Hessian at a path's control points (for tests and diagnostics).
struct PathFitEvaluation {
  double objective = 0.0;
  Eigen::VectorXd gradient;   ///< d/dz, z[a * nq + j] = P(a, j).
  Eigen::MatrixXd hessian;    ///< Rows and columns of held joints are zero (the solvers fix them).
  Eigen::MatrixXd ipopt_hessian;  ///< The same entries as Ipopt is given them (lower triangle mirrored).
};
/// `held` (optional, one per dof): joints held as a solve holds them (UnusedJoints).
Expected<PathFitEvaluation> EvaluatePathFit(const RobotModel& model, const std::vector<MimicTarget>& targets,
                                            const SketchParameterization& sketch, const JointPath& path, double alpha,
                                            int collocation_points, HessianMode hessian,
                                            const std::vector<bool>& held = {});


}  // namespace sketchmimic
