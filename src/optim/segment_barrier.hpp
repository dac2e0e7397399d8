// A primal-dual interior-point method (Mehrotra predictor-corrector) for
// time scalings whose segment times each depend on a few consecutive
// variables: the jerk-limited profile of timing/scaling/smooth_profile.hpp.
//
//   min  F(tau) = b sum_{i<K} h (tau_i - c_i tau_K)^2 + g tau_K,
//        tau_i = sum_{m<=i} delta_m(v),
//   s.t. c_k(v) >= 0 for every term k,
//
// where delta_m is convex and depends on a window of at most three
// consecutive variables, and every term is affine or convex in v and touches
// at most three consecutive variables. A convex term (a jerk limit written as
// J / sqrt(x) - L(v) >= 0) is kept positive by the fraction-to-boundary rule
// on its linearization, which lies below it; its curvature is left out of the
// Newton matrix, so each Newton step is that of the problem with every term
// linearized at the current point (a sequential convex step).
//
// With b > 0 the Newton matrix is banded plus J^T (L^T D L) J (J = d delta /
// dv, L the prefix sums) and a rank-2 term for the tau_K coupling; the first
// is solved through the banded augmented system [A J^T; J -E] with
// E = (L^T D L)^-1 tridiagonal, the second by Woodbury: O(K) per iteration,
// as in optim/barrier_solver.hpp.
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "core/progress.hpp"
#include "optim/barrier_solver.hpp"

namespace sketchmimic {

/// Up to three consecutive variables [first, first + count).
struct VarWindow {
  int first = 0;
  int count = 0;
};

/// A gradient (or a row) on a window.
struct WindowVector {
  VarWindow window;
  std::array<double, 3> g{};
  double Dot(const Eigen::VectorXd& v) const {
    double s = 0.0;
    for (int j = 0; j < window.count; ++j) s += g[j] * v[window.first + j];
    return s;
  }
};

/// Row-major 3 x 3 block on a window.
using WindowMatrix = std::array<double, 9>;

class SegmentTimeModel {
 public:
  virtual ~SegmentTimeModel() = default;
  virtual int num_variables() const = 0;
  virtual int num_segments() const = 0;
  /// The variables segment m (0-based) depends on.
  virtual VarWindow SegmentWindow(int m) const = 0;
  /// delta_m(v) with its gradient and (when hess is given) Hessian on the
  /// window. False where it is not finite.
  virtual bool SegmentTime(const Eigen::VectorXd& v, int m, double& delta, WindowVector& gradient,
                           WindowMatrix* hess) const = 0;
  /// The time from segment m's start to the fraction lambda in [0, 1] of
  /// it, with its gradient on the segment's window (what a pin needs).
  /// False where it is not finite or the model has no such time.
  virtual bool PartialSegmentTime(const Eigen::VectorXd& v, int m, double lambda, double& delta,
                                  WindowVector& gradient) const {
    return false;
  }
  virtual int num_terms() const = 0;
  /// Every term c_k(v); v is feasible where all are >= 0.
  virtual void TermValues(const Eigen::VectorXd& v, Eigen::VectorXd& values) const = 0;
  /// Their gradients at v (a term's window never changes).
  virtual void TermGradients(const Eigen::VectorXd& v, std::vector<WindowVector>& gradients) const = 0;
  /// The Hessian of term k (false: the term is affine).
  virtual bool TermHessian(const Eigen::VectorXd& v, int k, WindowMatrix& hess) const { return false; }
  /// A model may leave terms far from binding out of num_terms(): called
  /// with every new iterate, it appends those the iterate comes near (after
  /// the present ones) and returns how many; `violated` is set if the
  /// iterate breaks one of them (the method then shortens its step to keep
  /// them too, from where it was, which holds them strictly). The default
  /// has no such terms.
  virtual int ScreenTerms(const Eigen::VectorXd& v, bool& violated) {
    violated = false;
    return 0;
  }
};

/// A pin: the time at fraction lambda of segment m (0-based) is `time`.
struct SegmentPin {
  int segment = 0;
  double lambda = 0.0;
  double time = 0.0;
};

/// The weights of F: b (> 0 adds the temporal term), g, the node weight h
/// and the normalized sketch times c at nodes 0..K (needed when b > 0).
///
/// Pins are equalities tau(pin) = time, held by the method of multipliers
/// (an augmented Lagrangian): each solve minimizes
///   F + (rho / 2) sum_p (tau_p - time_p + shift_p)^2
/// (shift_p = lambda_p / rho), then shifts the targets by the residuals and
/// solves again from where it ended, raising rho tenfold where a residual
/// did not fall fourfold, until every pin is within pin_tolerance or
/// pin_rounds solves have run. The pins' Gauss-Newton terms rho g_p g_p^T
/// (g_p = d tau_p / dv, dense) join the Newton matrix through Woodbury.
struct SegmentObjective {
  double beta = 0.0;
  double gamma = 1.0;
  double h = 0.0;
  std::vector<double> c;
  std::vector<SegmentPin> pins;
  std::vector<double> pin_shift;  ///< shift_p (empty: 0); SolveSegmentBarrier sets its own.
  double pin_weight = 1e3;        ///< rho at the first solve.
  double pin_tolerance = 1e-4;    ///< In the model's time unit.
  int pin_rounds = 12;
};

/// tau at each pin of `objective` for v (+inf where not finite).
std::vector<double> SegmentPinTimes(const SegmentTimeModel& model, const SegmentObjective& objective,
                                    const Eigen::VectorXd& v);

/// Minimizes from a strictly feasible v0 (every term > 0); with pins, the
/// result is the augmented Lagrangian's last solve (its iterations summed).
/// z0 (optional):
/// multipliers of a previous solve over the same terms (a warm start).
/// The result's y holds v.
BarrierResult SolveSegmentBarrier(SegmentTimeModel& model, const SegmentObjective& objective,
                                  const Eigen::VectorXd& v0, const BarrierOptions& options,
                                  const ProgressCallback& progress, const StopToken& stop,
                                  const Eigen::VectorXd* z0 = nullptr);

/// F(v) of the problem (tests and cross-checks); +inf where a segment time is not finite.
double SegmentObjectiveValue(const SegmentTimeModel& model, const SegmentObjective& objective,
                             const Eigen::VectorXd& v);

/// For tests: the gradient of F and the direction of the Gauss-Newton
/// Newton system without constraint terms, so the banded/Woodbury solve can
/// be checked against a dense matrix. Returns {grad, rhs, dy}.
NewtonCheck SegmentNewtonDirectionForTesting(const SegmentTimeModel& model, const SegmentObjective& objective,
                                             const Eigen::VectorXd& v);

}  // namespace sketchmimic
