// The limits of the jerk-limited time scaling (timing/scaling/smooth_profile.hpp) as
// terms c_k(v) >= 0 in its K - 2 free parameters v (scaled by t_ref^2 like
// the piecewise-linear rows: v = c t_ref^2), for optim/segment_barrier.hpp.
//
// At a constraint point (segment m, lambda) the squared speed y and its
// derivatives y', y'' are linear in v, so with x = y / t_ref^2
//   velocity      q'^2 x <= V^2                            affine
//   acceleration  |q'' x + q' x'/2| <= A                    affine
//   torque        tau = a x'/2 + b x + c within +-E         affine
//   jerk          sqrt(x) |q' x''/2 + 3/2 q'' x' + q''' x| <= J
// The jerk limit is written J / sqrt(x) -+ L(v) >= 0 (one term per sign):
// convex in v, so the interior-point method keeps it by its linearization
// (below it) and converges to a point that satisfies it exactly. On the two
// end patches the jerk is x_h^(3/2) times a known factor, an upper bound on
// the patch's parameter. Joints without a jerk limit get no jerk terms.
#pragma once

#include <memory>
#include <vector>

#include "core/status.hpp"
#include "optim/segment_barrier.hpp"
#include "robot/robot_data.hpp"
#include "robot/robot_model.hpp"
#include "spline/bspline.hpp"
#include "timing/constraints/path_constraints.hpp"
#include "timing/scaling/smooth_profile.hpp"

namespace sketchmimic {

class SmoothTerms : public PathConstraints, public SegmentTimeModel {
 public:
  /// Velocity, acceleration and jerk are held this fraction inside their
  /// limits at the constraint points (overshoots between points are about
  /// that small, so the dense check rarely needs another round for them).
  static constexpr double kPointMargin = 3e-4;
  /// ScreenTerms activates the inactive terms an iterate uses this much:
  /// well before they bind, since each activation that finds a term broken
  /// costs the interior-point method an iteration (measured on the TX90L
  /// hello: 0.6 takes 56 iterations where 0.9 took 63-90).
  static constexpr double kScreenUsage = 0.6;


  /// Points at the middle and end of every segment (and the jerk alone at
  /// the start of each and on both sides of every knot of the path). t_ref > 0 is the time unit. Fails (kInfeasible)
  /// where the robot cannot hold the path at rest, (kInvalidInput) for
  /// K < 4.
  /// `speed_cap`: as PiecewiseRows::Create's (tempo "sketch").
  static Expected<SmoothTerms> Create(std::shared_ptr<const RobotModel> model, const JointPath& path,
                                      int segments, double t_ref, bool torque,
                                      std::vector<double> speed_cap = {});

  /// Adds every limit at (segment 1..K, lambda in [0, 1]) once.
  Status AddPoint(int segment, double lambda, RobotData& data) override;

  /// Every term built so far, active or not.
  int num_all_terms() const { return static_cast<int>(terms_.size()); }

  /// The solver sees only the active terms (the parameters' positivity
  /// always): a limit far from binding changes nothing but the cost of an
  /// iteration. Activates every inactive term whose use of its limit at v
  /// is at least `usage` (1: at the limit; an affine term's use is the
  /// share of its slack at rest taken, a jerk term's the jerk ratio), in the
  /// order found, after the active ones (so a warm start's multipliers stay
  /// aligned). Returns how many of them v violates.
  int Activate(const Eigen::VectorXd& v, double usage, int* added = nullptr);
  /// Activates every term (the Ipopt cross-check and tests).
  void ActivateAll();
  /// For every parameter, the largest factor phi in (0, 1] by which its
  /// window could be scaled with every term (active or not) still holding
  /// with `margin` to spare (the share of its slack at rest, or of its jerk
  /// limit), the minimum over the terms that touch it.
  Eigen::VectorXd LocalScales(const Eigen::VectorXd& v, double margin) const;
  /// The profile of free parameters v (scaled).
  SmoothProfile Profile(const Eigen::VectorXd& v) const;
  /// Free parameters of a profile (scaled).
  Eigen::VectorXd Free(const SmoothProfile& profile) const;

  // SegmentTimeModel
  int num_variables() const override { return k_ - 2; }
  int num_segments() const override { return k_; }
  VarWindow SegmentWindow(int m) const override { return segment_windows_[m]; }
  bool SegmentTime(const Eigen::VectorXd& v, int m, double& delta, WindowVector& gradient,
                   WindowMatrix* hess) const override;
  bool PartialSegmentTime(const Eigen::VectorXd& v, int m, double lambda, double& delta,
                          WindowVector& gradient) const override;
  int num_terms() const override { return static_cast<int>(active_.size()); }
  void TermValues(const Eigen::VectorXd& v, Eigen::VectorXd& values) const override;
  void TermGradients(const Eigen::VectorXd& v, std::vector<WindowVector>& gradients) const override;
  bool TermHessian(const Eigen::VectorXd& v, int k, WindowMatrix& hess) const override;
  /// For the Ipopt cross-check: active term k as the polynomial limit
  /// y(v) L(v)^2 <= 1 when it is a jerk term (false otherwise), with the
  /// weights of y and L on its window; `first` marks one of the limit's two
  /// terms (both are active together and give the same polynomial).
  bool JerkPolynomial(int k, VarWindow& window, std::array<double, 3>& y, std::array<double, 3>& l,
                      bool& first) const;
  /// Activates the terms an iterate uses at least 90 % of (or breaks).
  int ScreenTerms(const Eigen::VectorXd& v, bool& violated) override;
  /// Inactive records the scans have visited so far (blocks skipped whole are not visited).
  size_t records_visited() const { return records_visited_; }

  /// The partial derivative, with v held, of sum_k w_k c_k(v) over the
  /// active terms (w: one weight per active term in activation order, e.g. a
  /// solve's multipliers; missing entries count as 0) in the path's control
  /// points (n_cp x nq). Each constraint point's terms are linear in the
  /// path's q', q'', q''' and the torque coefficients a, b, c there (the
  /// velocity and end-patch jerk bounds smoothly nonlinear), so their
  /// derivatives in those are taken by central differences of the terms'
  /// construction; a, b, c are chained to q, q', q'' through PathDynamics
  /// the same way, and q, q', q'', q''' to the control points through the
  /// B-spline basis (exact). Terms whose weight is below `drop` times the
  /// largest are left out.
  Expected<Eigen::MatrixXd> WeightedTermPathGradient(const Eigen::VectorXd& v, const Eigen::VectorXd& w,
                                                     double drop = 1e-9);

 private:
  SmoothTerms() = default;
  // c = offset + a.v + (y.v)^(-1/2) when has_root (a jerk term).
  struct Term {
    VarWindow window;
    std::array<double, 3> a{}, y{};
    double offset = 0.0;
    bool has_root = false;
    bool always = false;  // velocity limits: they bound every parameter, so always active
    int pair = 0;         // jerk terms: +1 the first of a limit's two sides, -1 the second
  };
  using Point = PathPoint;
  // One call of a term builder at a point: terms [first, first + count).
  enum class BuildKind { kVelocity, kLimits, kJerk };
  struct Build {
    BuildKind kind = BuildKind::kLimits;
    Point point;
    int first = 0, count = 0;
  };
  /// Runs a builder and records it (WeightedTermPathGradient rebuilds it).
  Status RunBuild(BuildKind kind, const Point& p);
  /// The builder's terms of a (perturbed) point into `out`, not into terms_.
  Status Rebuild(BuildKind kind, const Point& p, std::vector<Term>& out);
  /// sum_i w[first + i] c_i(v) over a rebuild of `b` at point p (NaN if it fails or differs).
  double WeightedBuildValue(const Build& b, const Point& p, const Eigen::VectorXd& v,
                            const std::vector<double>& w);
  std::vector<Build> builds_;
  std::vector<Term>* sink_ = nullptr;  // set while rebuilding
  Status Setup(RobotData& data);
  // The jerk limits alone at one point (where only the jerk jumps), and the
  // velocity limit too when `velocity`.
  Status AddJerkPoint(int segment, double lambda, bool velocity = false);
  void AddVelocityTerm(const Point& p);
  /// The scaled velocity bound on y at a point: the joints' limits and the speed cap.
  double VelocityBoundY(const Point& p) const;
  Status BuildTerms(const Point& p, bool jerk_only);
  Status BuildPatchTerms(const Point& p);
  // Weights of the coefficients of segment m (1-based) on its window.
  void InteriorWindowWeights(int m, double lambda, std::array<double, 3>& wx, std::array<double, 3>& wdx,
                             std::array<double, 3>& wddx) const;
  VarWindow WindowOfSegment(int m) const;
  Status ZeroJerk(int joint) const;
  Status CheckAtRest(double lower, double upper, const char* what, int joint, double s) const;

  std::vector<DofLimits> limits_;  // the model's, velocity, acceleration and jerk a hair tighter
  std::vector<VarWindow> segment_windows_;
  // Coefficient weights of x at the quadrature nodes of each segment
  // (interior only), by window position then node, so that SegmentTime's
  // passes over the nodes vectorize; positions past a window's count are 0.
  std::vector<std::array<std::array<double, ProfileQuadrature::kPoints>, 3>> quad_weights_;
  void AddTerm(const Term& t);
  void ActivateTerm(int k);
  double Value(const Term& t, const Eigen::VectorXd& v, double* y_out = nullptr) const;
  std::vector<Term> terms_;
  std::vector<int> active_;        // indices into terms_, in activation order
  std::vector<Term> active_terms_; // their copies, contiguous for the solver's passes
  std::vector<char> is_active_;
  // Screening skips what cannot have come near: moved_ sums each parameter's
  // changes between scanned iterates, and an inactive term needs no look
  // while the sum of moved_ over its window stays below its recheck_at
  // (that sum at its last look plus its distance from activation there).
  // The inactive terms' records are kept apart and compact, so that a scan
  // streams 16 bytes per term rather than the terms themselves.
  // A jerk limit's two sides (consecutive terms) share one record (sides 2).
  struct Inactive {
    double recheck_at = 0.0;
    int term = 0;
    short first = 0;
    char count = 0, sides = 1;
  };
  std::vector<Inactive> inactive_;  // a record's term is -1 once it is activated (until compacted)
  // Consecutive records in blocks: a block is skipped whole while the
  // parameters its records touch ([lo, hi)) have moved, in sum, less since
  // its last look (moved_then) than its records' least distance (slack).
  struct InactiveBlock {
    int begin = 0, end = 0, lo = 0, hi = 0;
    double moved_then = 0.0, slack = 0.0;
  };
  static constexpr size_t kBlockRecords = 32;
  std::vector<InactiveBlock> blocks_;
  size_t dead_records_ = 0;
  size_t records_visited_ = 0;
  void BlockRecords();
  void CompactRecords();
  Eigen::VectorXd last_screened_, moved_, moved_prefix_;
  int Scan(const Eigen::VectorXd& v, double usage, bool screening, int* added);
  // A term's value and use of its limit at v and (when asked) how far v can
  // move before it could reach kScreenUsage (smooth_terms_screen.cpp).
  void Look(const Term& t, int sides, const Eigen::VectorXd& v, double value[2], double use[2], double& reach) const;
  // point_keys_' flag: the point has only its jerk terms (and velocity's).
};

}  // namespace sketchmimic
