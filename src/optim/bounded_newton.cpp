#include "optim/bounded_newton.hpp"

#include <algorithm>
#include <cmath>

extern "C" void dpbtrf_(const char* uplo, const int* n, const int* kd, double* ab, const int* ldab, int* info);
extern "C" void dpbtrs_(const char* uplo, const int* n, const int* kd, const int* nrhs, const double* ab,
                        const int* ldab, double* b, const int* ldb, int* info);

namespace sketchmimic {

Eigen::VectorXd BandMatrix::Multiply(const Eigen::VectorXd& x) const {
  Eigen::VectorXd y = Eigen::VectorXd::Zero(n_);
  for (int j = 0; j < n_; ++j) {
    for (int i = std::max(0, j - kd_); i <= j; ++i) {
      const double a = data_[static_cast<size_t>(kd_ + i - j) + static_cast<size_t>(j) * (kd_ + 1)];
      y[i] += a * x[j];
      if (i != j) y[j] += a * x[i];
    }
  }
  return y;
}

namespace {

Eigen::VectorXd Project(const Eigen::VectorXd& z, const Eigen::VectorXd& lower, const Eigen::VectorXd& upper) {
  return z.cwiseMax(lower).cwiseMin(upper);
}

}  // namespace

const char* BoundedNewtonStatusName(BoundedNewtonStatus status) {
  switch (status) {
    case BoundedNewtonStatus::kConverged: return "converged";
    case BoundedNewtonStatus::kIterationLimit: return "iteration_limit";
    case BoundedNewtonStatus::kCancelled: return "cancelled";
    case BoundedNewtonStatus::kEvaluationError: return "evaluation_error";
  }
  return "unknown";
}

BoundedNewtonResult SolveBoundedNewton(BandedObjective& objective, const Eigen::VectorXd& z0,
                                       const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                                       const BoundedNewtonOptions& options, SolveStage stage,
                                       const ProgressCallback& progress, const StopToken& stop) {
  BoundedNewtonResult result;
  const int n = objective.num_variables(), kd = std::min(objective.bandwidth(), std::max(0, n - 1));
  result.z = Project(z0, lower, upper);
  double f = 0.0;
  if (!objective.Value(result.z, f) || !std::isfinite(f)) {
    result.status = BoundedNewtonStatus::kEvaluationError;
    return result;
  }
  Eigen::VectorXd g(n), d(n);
  BandMatrix h(n, kd), work(n, kd);
  double lambda = 1e-6;
  double first_pg = -1.0;
  int stalled = 0;
  std::vector<char> held(n);
  const char uplo = 'U';
  const int ldab = kd + 1, nrhs = 1;
  int it = 0;
  for (; it < options.max_iterations; ++it) {
    if (stop.stop_requested()) {
      result.status = BoundedNewtonStatus::kCancelled;
      break;
    }
    h.SetZero();
    if (!objective.Derivatives(result.z, g, h) || !g.allFinite()) {
      result.status = BoundedNewtonStatus::kEvaluationError;
      break;
    }
    // Variables held at a bound: the gradient pushes them outwards.
    double pg = 0.0;
    for (int i = 0; i < n; ++i) {
      const bool at_lower = result.z[i] <= lower[i] && g[i] > 0.0;
      const bool at_upper = result.z[i] >= upper[i] && g[i] < 0.0;
      held[i] = at_lower || at_upper;
      if (!held[i]) pg = std::max(pg, std::abs(g[i]));
    }
    if (first_pg < 0.0) first_pg = std::max(pg, 1e-300);
    if (progress) progress(ProgressReport{stage, it, f, 0.0, {}});
    if (pg <= options.gradient_tolerance * first_pg || stalled >= 2) {
      result.status = BoundedNewtonStatus::kConverged;
      break;
    }
    bool stepped = false;
    for (int attempt = 0; attempt < 40 && !stepped; ++attempt) {
      // (H + lambda diag(H)) on the free variables; held ones get identity rows.
      work.raw() = h.raw();
      for (int j = 0; j < n; ++j) {
        for (int i = std::max(0, j - kd); i <= j; ++i) {
          double& a = work.raw()[static_cast<size_t>(kd + i - j) + static_cast<size_t>(j) * ldab];
          if (held[i] || held[j]) a = (i == j) ? 1.0 : 0.0;
          if (i == j && !held[i]) a += lambda * std::max(std::abs(h.Get(i, i)), 1e-12);
        }
      }
      for (int i = 0; i < n; ++i) d[i] = held[i] ? 0.0 : -g[i];
      int info = 0;
      dpbtrf_(&uplo, &n, &kd, work.raw().data(), &ldab, &info);
      if (info != 0) {
        lambda = std::max(lambda * 10.0, 1e-8);  // not positive definite: damp more
        continue;
      }
      dpbtrs_(&uplo, &n, &kd, &nrhs, work.raw().data(), &ldab, d.data(), &n, &info);
      const Eigen::VectorXd trial = Project(result.z + d, lower, upper);
      const Eigen::VectorXd step = trial - result.z;
      // Predicted decrease of the quadratic model along the projected step.
      const double predicted = -(g.dot(step) + 0.5 * step.dot(h.Multiply(step)));
      double f_trial = 0.0;
      if (!objective.Value(trial, f_trial) || !std::isfinite(f_trial)) {
        lambda = std::max(lambda * 10.0, 1e-8);
        continue;
      }
      const double actual = f - f_trial;
      const double rho = predicted > 0.0 ? actual / predicted : (actual > 0.0 ? 1.0 : -1.0);
      if (actual > 0.0 && rho > 1e-4) {
        stalled = actual <= options.objective_tolerance * std::abs(f) ? stalled + 1 : 0;
        result.z = trial;
        f = f_trial;
        stepped = true;
        if (rho > 0.75) lambda = std::max(lambda / 4.0, 1e-12);
        if (rho < 0.25) lambda *= 4.0;
      } else {
        if (step.lpNorm<Eigen::Infinity>() <= 1e-15 * (1.0 + result.z.lpNorm<Eigen::Infinity>())) {
          stalled = 2;  // no representable progress left
          stepped = true;
          break;
        }
        lambda = std::max(lambda * 8.0, 1e-8);
      }
    }
    if (!stepped) {
      result.status = BoundedNewtonStatus::kConverged;  // no descent found: a (local) minimum to working precision
      break;
    }
  }
  result.iterations = it;
  result.objective = f;
  return result;
}

}  // namespace sketchmimic
