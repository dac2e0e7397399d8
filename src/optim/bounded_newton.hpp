// A bound-constrained Newton method with Levenberg-Marquardt damping for
// smooth objectives whose Hessian is banded (stage 1's control points
// interact only with their 3 neighbours). Beside Ipopt, which costs ~0.6 ms
// per iteration on these problems through MUMPS.
//
// Each iteration fixes the variables held at a bound by the gradient, solves
// (H + lambda diag(H)) d = -g on the rest with LAPACK's banded Cholesky
// (an indefinite H raises lambda until it factors), projects the step onto the
// bounds (a step the bounds clip uphill is re-solved with the clipped
// variables fixed too) and adapts lambda from the ratio of actual to
// predicted decrease. For least-squares objectives each step gets a
// second-order ("geodesic acceleration", Transtrum & Sethna 2012) correction
// from the residuals at its end, which lets it follow curved valleys: on
// bench/strokes a third to a half of the iterations. The correction is
// iterated (correction_passes, each from the residuals where the last one
// ended): a redundant arm's self-motion manifold curves, and a single
// correction left the steps along it short (stage 1 slid for 100+
// iterations; 3 passes halve the median iteration count).
#pragma once

#include <Eigen/Core>
#include <functional>
#include <vector>

#include "core/progress.hpp"

namespace sketchmimic {

/// Symmetric band matrix (upper storage): entry (i, j), i <= j <= i + kd.
class BandMatrix {
 public:
  BandMatrix() = default;
  BandMatrix(int n, int kd) { Resize(n, kd); }
  void Resize(int n, int kd) {
    n_ = n;
    kd_ = kd;
    data_.assign(static_cast<size_t>(kd + 1) * n, 0.0);
  }
  void SetZero() { std::fill(data_.begin(), data_.end(), 0.0); }
  int n() const { return n_; }
  int kd() const { return kd_; }
  /// Adds to (i, j) and implicitly (j, i); |i - j| must be <= kd.
  void Add(int i, int j, double value) {
    if (i > j) std::swap(i, j);
    data_[static_cast<size_t>(kd_ + i - j) + static_cast<size_t>(j) * (kd_ + 1)] += value;
  }
  double Get(int i, int j) const {
    if (i > j) std::swap(i, j);
    if (j - i > kd_) return 0.0;
    return data_[static_cast<size_t>(kd_ + i - j) + static_cast<size_t>(j) * (kd_ + 1)];
  }
  /// y = A x.
  Eigen::VectorXd Multiply(const Eigen::VectorXd& x) const;
  std::vector<double>& raw() { return data_; }
  const std::vector<double>& raw() const { return data_; }

 private:
  int n_ = 0, kd_ = 0;
  std::vector<double> data_;
};

class BandedObjective {
 public:
  virtual ~BandedObjective() = default;
  virtual int num_variables() const = 0;
  virtual int bandwidth() const = 0;  ///< kd: Hessian entries (i, j) vanish for |i - j| > kd.
  /// Objective value; false if it cannot be evaluated.
  virtual bool Value(const Eigen::VectorXd& z, double& f) = 0;
  /// Gradient and Hessian (the band is zeroed by the caller).
  virtual bool Derivatives(const Eigen::VectorXd& z, Eigen::VectorXd& gradient, BandMatrix& hessian) = 0;
  /// For a least-squares objective f = ||r||^2 + ..., the gradient-like
  /// 2 J^T (r(z + step) - r(z) - J step): the second-order (geodesic) correction
  /// of a step. False: not available, and steps are taken uncorrected.
  virtual bool StepCorrection(const Eigen::VectorXd& z, const Eigen::VectorXd& step, Eigen::VectorXd& c) {
    return false;
  }
};

struct BoundedNewtonOptions {
  int max_iterations = 200;
  double gradient_tolerance = 1e-9;  ///< On the projected gradient, relative to the first one.
  /// The projected gradient gradient_tolerance is relative to (0: the first
  /// one). A warm start passes its cold solve's: relative to its own, already
  /// small first gradient it would have to converge far tighter than the
  /// cold solve did.
  double reference_gradient = 0.0;
  double objective_tolerance = 1e-12;///< Stop when f decreases less than this (relative) twice running.
  /// Stop when the last settle_window iterations together decreased f by
  /// less than settle_tolerance times f (0: never). Where the damping climbs
  /// at a kink (a hull pair's closest features switching) the steps shrink
  /// and gain 1e-7 of f per iteration for a hundred iterations and more; on
  /// the 96 bench strokes 1e-5 over 10 left every final objective within
  /// 0.04 % and took the G1's worst solve from 7.1 to 5.1 s.
  double settle_tolerance = 1e-5;
  int settle_window = 10;
  /// The second-order correction (BandedObjective::StepCorrection) is kept
  /// when no longer than this times the step (0: never corrected).
  double max_correction = 0.5;
  /// Corrections per step, each from the residuals at the last corrected
  /// trial point (one FK pass each). On the bench strokes 3 passes took the
  /// median iterations from 89 / 62 / 120 to 50 / 32 / 68 (planar4 / TX90L /
  /// G1) at the same objectives (median ratio 1.0000); 2 and 4 were slower.
  int correction_passes = 3;
};

/// How a bounded Newton solve ended.
enum class BoundedNewtonStatus {
  kConverged,        ///< Projected gradient small, objective settled, or no descent left.
  kIterationLimit,   ///< Stopped at max_iterations; z is the last iterate.
  kCancelled,        ///< The stop token was set.
  kEvaluationError,  ///< The objective or its derivatives could not be evaluated.
};
const char* BoundedNewtonStatusName(BoundedNewtonStatus status);

struct BoundedNewtonResult {
  Eigen::VectorXd z;
  double objective = 0.0;
  int iterations = 0;
  double first_gradient = 0.0;  ///< Projected gradient (max norm) at the start.
  BoundedNewtonStatus status = BoundedNewtonStatus::kIterationLimit;
};

BoundedNewtonResult SolveBoundedNewton(BandedObjective& objective, const Eigen::VectorXd& z0,
                                       const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                                       const BoundedNewtonOptions& options, SolveStage stage,
                                       const ProgressCallback& progress, const StopToken& stop);

}  // namespace sketchmimic
