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

// One damped step: (H + lambda diag(H)) d = -g on the free variables, fixed
// ones getting identity rows. A step that the bounds clip into a direction
// the model says goes uphill is re-solved with the clipped variables pinned
// to the bound they reached, the others solving for the rest. Keeps the
// factorization for the step's second-order correction.
class DampedStep {
 public:
  DampedStep(int n, int kd) : n_(n), kd_(kd), work_(n, kd), d_(n), pinned_(n), fixed_(n) {}

  /// False when the damped matrix is not positive definite.
  bool Solve(const BandMatrix& h, const Eigen::VectorXd& g, const std::vector<char>& held, double lambda,
             const Eigen::VectorXd& z, const Eigen::VectorXd& lower, const Eigen::VectorXd& upper) {
    fixed_ = held;
    pinned_.setZero();
    const int ldab = kd_ + 1;
    for (int pass = 0; pass < 4; ++pass) {
      work_.raw() = h.raw();
      for (int j = 0; j < n_; ++j) {
        for (int i = std::max(0, j - kd_); i <= j; ++i) {
          double& a = work_.raw()[static_cast<size_t>(kd_ + i - j) + static_cast<size_t>(j) * ldab];
          if (fixed_[i] || fixed_[j]) a = (i == j) ? 1.0 : 0.0;
          if (i == j && !fixed_[i]) a += lambda * std::max(std::abs(h.Get(i, i)), 1e-12);
        }
      }
      if (pass == 0) {
        for (int i = 0; i < n_; ++i) d_[i] = fixed_[i] ? 0.0 : -g[i];  // nothing pinned yet
      } else {
        const Eigen::VectorXd coupling = h.Multiply(pinned_);
        for (int i = 0; i < n_; ++i) d_[i] = fixed_[i] ? pinned_[i] : -g[i] - coupling[i];
      }
      int info = 0;
      dpbtrf_(&kUplo, &n_, &kd_, work_.raw().data(), &ldab, &info);
      if (info != 0) return false;
      BackSolve(d_);
      trial = Project(z + d_, lower, upper);
      step = trial - z;
      // Predicted decrease of the quadratic model along the projected step.
      predicted = -(g.dot(step) + 0.5 * step.dot(h.Multiply(step)));
      if (predicted > 0.0) break;
      bool clipped = false;
      for (int i = 0; i < n_; ++i) {
        if (!fixed_[i] && trial[i] != z[i] + d_[i]) {
          fixed_[i] = clipped = true;
          pinned_[i] = step[i];
        }
      }
      if (!clipped) break;
    }
    return true;
  }

  /// Second-order (geodesic) correction from c = 2 J^T (r(z + s) - r(z) -
  /// J s) at the current step s: where the residuals bend away from their
  /// linearization along it, bring them back with the same factorization, so
  /// that steps can follow a curved valley. The corrected step is the
  /// uncorrected one plus H^-1 c, so a second call with the corrected step's
  /// c iterates towards the fixed point s = d - H^-1 c(s) (the step whose
  /// model is right about where its residuals end). Kept only when no longer
  /// than max_ratio times the uncorrected step; false when not kept.
  bool Correct(Eigen::VectorXd& c, double max_ratio, const Eigen::VectorXd& z, const Eigen::VectorXd& lower,
               const Eigen::VectorXd& upper) {
    if (uncorrected_.size() != n_) uncorrected_ = step;
    for (int i = 0; i < n_; ++i) c[i] = fixed_[i] ? 0.0 : -c[i];
    BackSolve(c);
    if (c.norm() > max_ratio * uncorrected_.norm()) return false;
    trial = Project(z + uncorrected_ + c, lower, upper);
    step = trial - z;
    return true;
  }
  /// The step Solve made is the uncorrected one of the Correct calls that follow.
  void StartCorrections() { uncorrected_.resize(0); }

  Eigen::VectorXd trial, step;
  double predicted = 0.0;

 private:
  void BackSolve(Eigen::VectorXd& x) const {
    const int ldab = kd_ + 1, nrhs = 1;
    int info = 0;
    dpbtrs_(&kUplo, &n_, &kd_, &nrhs, work_.raw().data(), &ldab, x.data(), &n_, &info);
  }

  static constexpr char kUplo = 'U';
  int n_, kd_;
  BandMatrix work_;
  Eigen::VectorXd d_, pinned_, uncorrected_;
  std::vector<char> fixed_;
};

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
  Eigen::VectorXd g(n), correction(n);
  BandMatrix h(n, kd);
  DampedStep damped(n, kd);
  double lambda = 1e-6;
  double first_pg = -1.0;
  int stalled = 0;
  std::vector<double> history;
  std::vector<char> held(n);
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
    if (first_pg < 0.0) {
      result.first_gradient = pg;
      first_pg = options.reference_gradient > 0.0 ? options.reference_gradient : std::max(pg, 1e-300);
    }
    if (progress) progress(ProgressReport{stage, it, f, 0.0, {}});
    history.push_back(f);
    const size_t window = static_cast<size_t>(std::max(options.settle_window, 1));
    const bool settled = options.settle_tolerance > 0.0 && history.size() > window &&
                         history[history.size() - 1 - window] - f <= options.settle_tolerance * std::abs(f);
    if (pg <= options.gradient_tolerance * first_pg || stalled >= 2 || settled) {
      result.status = BoundedNewtonStatus::kConverged;
      break;
    }
    bool stepped = false;
    for (int attempt = 0; attempt < 40 && !stepped; ++attempt) {
      if (!damped.Solve(h, g, held, lambda, result.z, lower, upper)) {
        lambda = std::max(lambda * 10.0, 1e-8);  // not positive definite: damp more
        continue;
      }
      damped.StartCorrections();
      for (int pass = 0; pass < options.correction_passes && options.max_correction > 0.0; ++pass) {
        if (!objective.StepCorrection(result.z, damped.step, correction)) break;
        if (!damped.Correct(correction, options.max_correction, result.z, lower, upper)) break;
      }
      const Eigen::VectorXd& trial = damped.trial;
      const Eigen::VectorXd& step = damped.step;
      const double predicted = damped.predicted;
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
