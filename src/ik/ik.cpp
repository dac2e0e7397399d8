#include "ik/ik.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

namespace sketchmimic {

Eigen::VectorXd ClampToLimits(const RobotModel& model, const Eigen::VectorXd& q) {
  Eigen::VectorXd out = q;
  for (int i = 0; i < model.nq(); ++i) out[i] = std::clamp(out[i], model.limits()[i].lower, model.limits()[i].upper);
  return out;
}

Eigen::MatrixXd ClampRowsToLimits(const RobotModel& model, const Eigen::MatrixXd& rows) {
  Eigen::MatrixXd out = rows;
  for (int r = 0; r < out.rows(); ++r) out.row(r) = ClampToLimits(model, out.row(r).transpose()).transpose();
  return out;
}

namespace {

// Weighted squared error sum_k w_k ||p_k(q) - x_k||^2; FK must be done.
double SquaredError(const RobotModel& model, const RobotData& data, const std::vector<IkTarget>& targets) {
  double e = 0.0;
  for (const IkTarget& t : targets) e += t.weight * (PointPosition(model, data, t.point) - t.position).squaredNorm();
  return e;
}

}  // namespace

Expected<IkResult> SolveIk(const RobotModel& model, RobotData& data, const std::vector<IkTarget>& targets,
                           const Eigen::VectorXd& seed, const IkOptions& options) {
  const int n = model.nq();
  if (seed.size() != n) return InvalidInput("IK seed has size " + std::to_string(seed.size()) + ", expected " + std::to_string(n));
  if (targets.empty()) return InvalidInput("IK needs at least one target");
  double weight_sum = 0.0;
  for (const IkTarget& t : targets) {
    SM_RETURN_IF_ERROR(ValidatePoint(model, t.point));
    if (!t.position.allFinite()) return InvalidInput("IK target position is not finite");
    if (!(t.weight >= 0.0)) return InvalidInput("IK target weight must be >= 0");
    weight_sum += t.weight;
  }
  if (!(weight_sum > 0.0)) return InvalidInput("IK targets need a positive total weight");

  IkResult result;
  result.q = ClampToLimits(model, seed);
  SM_RETURN_IF_ERROR(ForwardKinematics(model, data, result.q));
  double error = SquaredError(model, data, targets);
  const double tol2 = options.tolerance * options.tolerance * weight_sum;
  double lambda = options.initial_damping;
  Eigen::Matrix3Xd jacobian(3, n);
  Eigen::MatrixXd jtj(n, n);
  Eigen::VectorXd jte(n), step(n), candidate(n);
  const Eigen::VectorXd lower = model.LowerLimits(), upper = model.UpperLimits();
  int it = 0;
  for (; it < options.max_iterations && error > tol2; ++it) {
    jtj.setZero();
    jte.setZero();
    for (const IkTarget& t : targets) {
      SM_RETURN_IF_ERROR(PointJacobian(model, data, t.point, jacobian));
      const Eigen::Vector3d r = t.position - PointPosition(model, data, t.point);
      jtj.noalias() += t.weight * jacobian.transpose() * jacobian;
      jte.noalias() += t.weight * jacobian.transpose() * r;
    }
    // Joints at a limit whose descent direction points outwards are held.
    for (int i = 0; i < n; ++i) {
      const bool at_lower = result.q[i] <= lower[i] + 1e-12 && jte[i] < 0.0;
      const bool at_upper = result.q[i] >= upper[i] - 1e-12 && jte[i] > 0.0;
      if (at_lower || at_upper) {
        jtj.row(i).setZero();
        jtj.col(i).setZero();
        jtj(i, i) = 1.0;
        jte[i] = 0.0;
      }
    }
    const double scale = std::max(1e-12, jtj.diagonal().maxCoeff());
    bool improved = false;
    for (int attempt = 0; attempt < 12; ++attempt) {
      Eigen::MatrixXd damped = jtj;
      damped.diagonal().array() += lambda * scale;
      step = damped.ldlt().solve(jte);
      const double biggest = step.cwiseAbs().maxCoeff();
      if (biggest > options.max_step) step *= options.max_step / biggest;
      candidate = (result.q + step).cwiseMax(lower).cwiseMin(upper);
      SM_RETURN_IF_ERROR(ForwardKinematics(model, data, candidate));
      const double candidate_error = SquaredError(model, data, targets);
      if (candidate_error < error) {
        result.q = candidate;
        const double gain = error - candidate_error;
        error = candidate_error;
        lambda = std::max(lambda * 0.3, 1e-9);
        improved = true;
        if (gain < 1e-14 * (1.0 + error)) it = options.max_iterations;  // stagnated
        break;
      }
      lambda *= 10.0;
    }
    if (!improved) {
      SM_RETURN_IF_ERROR(ForwardKinematics(model, data, result.q));
      break;  // no descent possible: closest configuration found
    }
  }
  SM_RETURN_IF_ERROR(ForwardKinematics(model, data, result.q));
  result.iterations = it;
  result.error = std::sqrt(error / weight_sum);
  result.converged = error <= tol2;
  return result;
}

}  // namespace sketchmimic
