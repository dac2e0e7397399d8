#include "timing/solvers/smooth_rounds.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "core/text.hpp"
#include "optim/nlp.hpp"
#include "optim/segment_barrier.hpp"
#include "timing/solvers/coarse_start.hpp"

namespace sketchmimic {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

bool StrictlyInside(const SmoothTerms& rows, const Eigen::VectorXd& v, Eigen::VectorXd& values) {
  rows.TermValues(v, values);
  return values.size() == 0 || values.minCoeff() > 0.0;
}

// Ipopt on the jerk-limited problem with beta = 0: min sum delta_m(v) s.t.
// every affine term >= 0 (positivity as bounds) and every jerk limit as the
// polynomial y L^2 <= 1 (smooth everywhere, unlike J / sqrt(x) - L >= 0).
class SmoothTimingNlp : public NlpProblem {
 public:
  SmoothTimingNlp(const SmoothTerms& rows, const Eigen::VectorXd& start) : rows_(rows), start_(start) {
    n_ = rows.num_variables();
    rows.TermGradients(start, grads_);
    for (int k = n_; k < rows.num_terms(); ++k) {  // the first n terms are v_i >= 0
      Row r;
      r.term = k;
      bool first = false;
      r.jerk = rows.JerkPolynomial(k, r.window, r.y, r.l, first);
      if (r.jerk && !first) continue;
      if (!r.jerk) r.window = grads_[k].window;
      rows_of_.push_back(r);
    }
  }
  int num_variables() const override { return n_; }
  int num_constraints() const override { return static_cast<int>(rows_of_.size()); }
  void Bounds(Vec xl, Vec xu, Vec gl, Vec gu) const override {
    xl.setConstant(1e-12);
    xu.setConstant(kInf);
    for (size_t r = 0; r < rows_of_.size(); ++r) {
      gl[r] = rows_of_[r].jerk ? -kInf : 0.0;
      gu[r] = rows_of_[r].jerk ? 1.0 : kInf;
    }
  }
  void InitialPoint(Vec x) const override { x = start_; }
  bool Objective(ConstVec x, double& f) override {
    const Eigen::VectorXd v = x;
    f = 0.0;
    WindowVector g;
    for (int m = 0; m < rows_.num_segments(); ++m) {
      double d = 0.0;
      if (!rows_.SegmentTime(v, m, d, g, nullptr)) return false;
      f += d;
    }
    return true;
  }
  bool Gradient(ConstVec x, Vec grad) override {
    const Eigen::VectorXd v = x;
    grad.setZero();
    WindowVector g;
    for (int m = 0; m < rows_.num_segments(); ++m) {
      double d = 0.0;
      if (!rows_.SegmentTime(v, m, d, g, nullptr)) return false;
      for (int j = 0; j < g.window.count; ++j) grad[g.window.first + j] += g.g[j];
    }
    return true;
  }
  bool Constraints(ConstVec x, Vec g) override {
    const Eigen::VectorXd v = x;
    rows_.TermValues(v, values_);
    for (size_t r = 0; r < rows_of_.size(); ++r) {
      const Row& row = rows_of_[r];
      if (!row.jerk) {
        g[r] = values_[row.term];
        continue;
      }
      const auto [y, l] = Parts(row, v);
      g[r] = y * l * l;
    }
    return g.allFinite();
  }
  void JacobianStructure(std::vector<int>& r, std::vector<int>& c) const override {
    for (size_t i = 0; i < rows_of_.size(); ++i) {
      for (int j = 0; j < rows_of_[i].window.count; ++j) {
        r.push_back(static_cast<int>(i));
        c.push_back(rows_of_[i].window.first + j);
      }
    }
  }
  bool JacobianValues(ConstVec x, Vec values) override {
    const Eigen::VectorXd v = x;
    rows_.TermGradients(v, grads_);
    int e = 0;
    for (const Row& row : rows_of_) {
      if (!row.jerk) {
        for (int j = 0; j < row.window.count; ++j) values[e++] = grads_[row.term].g[j];
        continue;
      }
      const auto [y, l] = Parts(row, v);
      for (int j = 0; j < row.window.count; ++j) values[e++] = l * l * row.y[j] + 2.0 * y * l * row.l[j];
    }
    return values.allFinite();
  }
  bool HasHessian() const override { return true; }
  // Lower triangle of the band: (i, i - d) for d = 0..2.
  void HessianStructure(std::vector<int>& r, std::vector<int>& c) const override {
    for (int i = 0; i < n_; ++i) {
      for (int d = 0; d <= 2 && i - d >= 0; ++d) {
        r.push_back(i);
        c.push_back(i - d);
      }
    }
  }
  bool HessianValues(ConstVec x, double obj_factor, ConstVec lambda, Vec values) override {
    const Eigen::VectorXd v = x;
    Eigen::MatrixXd band = Eigen::MatrixXd::Zero(n_, 3);  // band(i, d) = H(i, i - d)
    const auto add = [&](const VarWindow& w, const WindowMatrix& h, double scale) {
      for (int a = 0; a < w.count; ++a) {
        for (int b = 0; b <= a; ++b) band(w.first + a, a - b) += scale * h[3 * a + b];
      }
    };
    WindowVector g;
    WindowMatrix h;
    for (int m = 0; m < rows_.num_segments(); ++m) {
      double d = 0.0;
      if (!rows_.SegmentTime(v, m, d, g, &h)) return false;
      add(g.window, h, obj_factor);
    }
    for (size_t r = 0; r < rows_of_.size(); ++r) {
      const Row& row = rows_of_[r];
      if (!row.jerk || lambda[r] == 0.0) continue;
      const auto [y, l] = Parts(row, v);
      for (int a = 0; a < row.window.count; ++a) {
        for (int b = 0; b < row.window.count; ++b) {
          h[3 * a + b] = 2.0 * l * (row.y[a] * row.l[b] + row.l[a] * row.y[b]) + 2.0 * y * row.l[a] * row.l[b];
        }
      }
      add(row.window, h, lambda[r]);
    }
    int e = 0;
    for (int i = 0; i < n_; ++i) {
      for (int d = 0; d <= 2 && i - d >= 0; ++d) values[e++] = band(i, d);
    }
    return values.allFinite();
  }

 private:
  struct Row {
    int term = 0;
    bool jerk = false;
    VarWindow window;
    std::array<double, 3> y{}, l{};
  };
  static std::pair<double, double> Parts(const Row& row, const Eigen::VectorXd& v) {
    double y = 0.0, l = 0.0;
    for (int j = 0; j < row.window.count; ++j) {
      y += row.y[j] * v[row.window.first + j];
      l += row.l[j] * v[row.window.first + j];
    }
    return {y, l};
  }

  const SmoothTerms& rows_;
  Eigen::VectorXd start_;
  int n_ = 0;
  std::vector<Row> rows_of_;
  std::vector<WindowVector> grads_;
  Eigen::VectorXd values_;
};

}  // namespace

Expected<Eigen::VectorXd> ShrinkToInterior(const SmoothTerms& rows, Eigen::VectorXd v) {
  const int n = rows.num_variables();
  if (v.size() != n) return Internal("smooth profile start has the wrong size");
  const double top = v.size() ? v.cwiseAbs().maxCoeff() : 0.0;
  const double floor = std::max(top, 1e-6) * 1e-6;
  for (int i = 0; i < n; ++i) v[i] = std::isfinite(v[i]) ? std::max(v[i], floor) : floor;
  Eigen::VectorXd values;
  if (StrictlyInside(rows, v, values)) return v;
  // Coarse steps towards rest until inside, then bisect back out.
  double inside = 1.0, outside = 1.0;
  bool found = false;
  for (int step = 0; step < 120; ++step) {
    inside *= 0.7;
    if (StrictlyInside(rows, inside * v, values)) {
      found = true;
      break;
    }
    outside = inside;
  }
  if (!found) {
    return Status(StatusCode::kInfeasible,
                  "no jerk-limited timing exists for this path: its limits do not hold even at a crawl");
  }
  for (int it = 0; it < 20 && outside - inside > 1e-5 * inside; ++it) {
    const double mid = 0.5 * (inside + outside);
    (StrictlyInside(rows, mid * v, values) ? inside : outside) = mid;
  }
  return Eigen::VectorXd(inside * v);
}

// A cold start far outside the jerk limits (a jerk-free profile switches its
// acceleration at once) is slowed where it breaks them, not everywhere: each
// parameter by the factor its terms need (LocalScales), eroded and averaged
// over a few neighbours so the slowdown itself adds little acceleration or
// jerk, repeated while terms still break; the rest is a uniform shrink.
Expected<Eigen::VectorXd> ShrinkLocallyToInterior(SmoothTerms& rows, Eigen::VectorXd v, double usage) {
  const int n = rows.num_variables();
  if (v.size() != n) return Internal("smooth profile start has the wrong size");
  constexpr int kRadius = 2, kRounds = 6;
  constexpr double kMargin = 0.05;
  for (int i = 0; i < n; ++i) v[i] = std::isfinite(v[i]) ? std::max(v[i], 0.0) : 0.0;
  for (int round = 0; round < kRounds; ++round) {
    const Eigen::VectorXd phi = rows.LocalScales(v, kMargin);
    if (phi.size() == 0 || phi.minCoeff() >= 1.0) break;
    Eigen::VectorXd eroded(n), smooth(n);
    for (int i = 0; i < n; ++i) {
      const int lo = std::max(0, i - kRadius), hi = std::min(n, i + kRadius + 1);
      eroded[i] = phi.segment(lo, hi - lo).minCoeff();
    }
    for (int i = 0; i < n; ++i) {
      const int lo = std::max(0, i - kRadius), hi = std::min(n, i + kRadius + 1);
      smooth[i] = eroded.segment(lo, hi - lo).mean();  // <= phi[i]: every eroded value in reach covers i
    }
    v = v.cwiseProduct(smooth);
  }
  // Terms the new shape comes near join before the uniform shrink.
  rows.Activate(v, usage);
  return ShrinkToInterior(rows, v);
}

Eigen::VectorXd SmoothStartFromNodes(const SmoothTerms& rows, const Eigen::VectorXd& node_y) {
  const int k = rows.segments();
  const auto y = [&](int node) {
    return node >= 1 && node <= k - 1 && node - 1 < node_y.size() ? std::max(0.0, node_y[node - 1]) : 0.0;
  };
  std::vector<double> c(k, 0.0);
  for (int m = 1; m <= k; ++m) c[m - 1] = 0.5 * (y(m - 1) + y(m));
  c[0] = y(1) / 3.0;  // x_h = x(h)
  c[k - 1] = y(k - 1) / 3.0;
  // The coefficients are scaled like y: read them back as such.
  const std::vector<double> free = SmoothProfile(std::move(c)).Free();
  return Eigen::Map<const Eigen::VectorXd>(free.data(), static_cast<Eigen::Index>(free.size()));
}

namespace {

// Terms far from their limits are left out of the solve: those used at least
// `start` by the start, then those used `solution` by a solution (passes
// repeat while a solution breaks a left-out term). The interior-point method
// also screens every iterate (SmoothTerms::ScreenTerms), so one pass is
// the rule; Ipopt cannot, so it starts with more.
struct Usage {
  double start = 0.5, solution = 0.9;
};
constexpr Usage kInteriorPointUsage{SmoothTerms::kScreenUsage, 0.9};
constexpr Usage kIpoptUsage{0.2, 0.6};
constexpr int kMaxActivationRounds = 12;

struct InnerSolve {
  Eigen::VectorXd v, z;
  int iterations = 0;
  bool converged = false;
  std::string detail;
};

// Solves on the active terms, activates the terms the solution breaks (or
// nearly uses) and solves again from there until none is broken: the result
// is then a solution of the problem with every term.
template <typename Solve>
Expected<TimingRound> SolveWithActiveTerms(SmoothTerms& rows, const Eigen::VectorXd& candidate,
                                           SmoothWarmStart& warm, Usage usage, const Solve& solve) {
  rows.Activate(candidate, usage.start);
  Eigen::VectorXd from = candidate, z = warm.valid ? warm.z : Eigen::VectorXd();
  TimingRound round;
  InnerSolve inner;
  int activations = 0, passes = 0;
  for (int pass = 0;; ++pass) {
    ++passes;
    auto start =
        pass == 0 && !warm.valid ? ShrinkLocallyToInterior(rows, from, usage.start) : ShrinkToInterior(rows, from);
    if (!start.ok()) return start.status();
    auto solved = solve(*start, z, warm.valid || pass > 0);
    if (!solved.ok()) {
      warm.valid = false;
      return solved.status();
    }
    inner = std::move(solved).value();
    round.iterations += inner.iterations;
    const int before = rows.num_terms();
    const int violated = rows.Activate(inner.v, usage.solution);
    activations += rows.num_terms() - before;
    if (violated == 0 || pass + 1 >= kMaxActivationRounds) break;
    from = inner.v;
    z = inner.z;
  }
  warm.valid = true;
  warm.v = inner.v;
  warm.z = inner.z;
  round.y = inner.v;
  round.status = inner.converged ? TimingStatus::kConverged : TimingStatus::kNotConverged;
  round.detail = StrFormat("%s: %d variables, %d of %d terms active (%d activated in %d passes), %d iterations",
                           inner.detail.c_str(), rows.num_variables(), rows.num_terms(), rows.num_all_terms(),
                           activations, passes, round.iterations);
  return round;
}

// Multipliers for the current terms: the previous ones where they exist.
Eigen::VectorXd PaddedMultipliers(const Eigen::VectorXd& z, int terms) {
  Eigen::VectorXd out = Eigen::VectorXd::Constant(terms, std::numeric_limits<double>::quiet_NaN());
  const Eigen::Index keep = std::min<Eigen::Index>(z.size(), terms);
  out.head(keep) = z.head(keep);
  return out;
}

}  // namespace

Expected<TimingRound> SolveSmoothRound(SmoothTerms& rows, const SketchTiming& timing,
                                       const RoundSettings& settings, const Eigen::VectorXd& cold_start,
                                       SmoothWarmStart& warm, const ProgressCallback& progress,
                                       const StopToken& stop) {
  const double t_ref = rows.t_ref();
  SegmentObjective objective;
  const bool temporal = settings.beta > 0.0 && !timing.normalized.empty();
  const double scale = temporal ? 1.0 / (settings.gamma * t_ref + settings.beta * t_ref * t_ref) : 1.0;
  objective.beta = temporal ? scale * settings.beta * t_ref * t_ref : 0.0;
  objective.gamma = temporal ? scale * settings.gamma * t_ref : 1.0;
  objective.h = rows.ds();
  if (temporal) objective.c = timing.normalized;
  const int k = rows.num_segments();
  for (const TimePin& pin : timing.pins) {
    const int m = std::clamp(static_cast<int>(std::floor(pin.s * k)), 0, k - 1);
    objective.pins.push_back(SegmentPin{m, std::clamp(pin.s * k - m, 0.0, 1.0), pin.time / t_ref});
  }
  objective.pin_tolerance = 0.2 * kPinTolerance / t_ref;
  const auto solve = [&](const Eigen::VectorXd& v0, const Eigen::VectorXd& z_prev,
                         bool warm_started) -> Expected<InnerSolve> {
    BarrierOptions bo;
    bo.mu_initial = warm_started ? 1e-6 : 1e-3;  // re-tunes: as fast as 1e-5 (bench, same run), and no slower than cold
    bo.objective_tolerance = settings.objective_tolerance;
    bo.max_iterations = settings.max_iterations;
    const Eigen::VectorXd z0 = PaddedMultipliers(z_prev, rows.num_terms());
    const BarrierResult br =
        SolveSegmentBarrier(rows, objective, v0, bo, progress, stop, z_prev.size() > 0 ? &z0 : nullptr);
    if (br.status == BarrierStatus::kCancelled) return Status(StatusCode::kCancelled, "solve cancelled");
    if (!br.started() || !br.y.allFinite()) {
      return Status(StatusCode::kNotConverged, "jerk-limited time scaling failed (no strictly feasible start found)");
    }
    return InnerSolve{br.y, br.z, br.iterations, br.status == BarrierStatus::kConverged,
                      StrFormat("jerk-limited interior point (%s)", BarrierStatusName(br.status))};
  };
  return SolveWithActiveTerms(rows, warm.valid ? warm.v : cold_start, warm, kInteriorPointUsage, solve);
}

Expected<TimingRound> SolveSmoothIpoptRound(SmoothTerms& rows, const RoundSettings& settings,
                                            const Eigen::VectorXd& cold_start, SmoothWarmStart& warm,
                                            const ProgressCallback& progress, const StopToken& stop) {
  if (settings.beta > 0.0) {
    return InvalidInput("the Ipopt cross-check of the jerk-limited time scaling solves beta = 0 only");
  }
  const auto solve = [&](const Eigen::VectorXd& v0, const Eigen::VectorXd&, bool warm_started) -> Expected<InnerSolve> {
    SmoothTimingNlp nlp(rows, v0);
    NlpOptions options;
    if (warm_started) options.mu_init = 1e-4;
    options.max_iterations = settings.max_iterations;
    options.max_seconds = 600.0;
    options.tolerance = 1e-9;
    options.constraint_tolerance = 1e-9;
    options.mu_strategy = "adaptive";
    const NlpResult r = SolveNlp(nlp, options, nullptr, SolveStage::kTiming, progress, stop);
    if (r.status == NlpStatus::kCancelled) return Status(StatusCode::kCancelled, "solve cancelled");
    if (r.status != NlpStatus::kSolved && r.status != NlpStatus::kAcceptable &&
        r.status != NlpStatus::kIterationLimit) {
      return Status(StatusCode::kNotConverged, "Ipopt failed on the jerk-limited time scaling: " + r.message);
    }
    // Ipopt may end a hair outside a term: pull the result strictly inside.
    auto inside = ShrinkToInterior(rows, r.point.x);
    if (!inside.ok()) return inside.status();
    return InnerSolve{*inside, Eigen::VectorXd(), r.iterations, r.status != NlpStatus::kIterationLimit,
                      StrFormat("ipopt, jerk-limited (%s)", NlpStatusName(r.status))};
  };
  return SolveWithActiveTerms(rows, warm.valid ? warm.v : cold_start, warm, kIpoptUsage, solve);
}

Expected<TimingRound> SmoothRounds::Solve(const RoundSettings& settings, const ProgressCallback& progress,
                                          const StopToken& stop) {
  if (fastest_.size() == 0) fastest_ = reach_.TimeOptimal();
  SM_RETURN_IF_ERROR(CheckMinimumDuration(fastest_, rows_.t_ref(), settings.max_duration));
  const bool ipopt = settings.beta > 0.0 ? choice_.ipopt_temporal : choice_.ipopt_time_optimal;
  Eigen::VectorXd cold;
  int coarse_iterations = 0;
  if (!warm_.valid) {
    const Eigen::VectorXd nodes = settings.beta > 0.0 ? SketchTimingGuess(rows_, reach_, timing_) : fastest_;
    if (choice_.coarse_start && !ipopt) {
      // The interior-point method starts next to the optimum from the
      // coarser grids' solution (solvers/coarse_start.hpp).
      const FineProblem fine{terms_.model(), &terms_.path(), terms_.torque(), terms_.speed_cap(), &timing_};
      auto coarse = SolveOnCoarserGrids(fine, terms_, nodes, settings, stop);
      if (coarse.ok()) {
        warm_.valid = true;
        warm_.v = coarse->v;
        warm_.z.resize(0);
        coarse_iterations = coarse->iterations;
      } else if (coarse.status().code() == StatusCode::kCancelled) {
        return coarse.status();
      }
    }
    if (!warm_.valid) cold = SmoothStartFromNodes(terms_, nodes);
  }
  if (ipopt && !timing_.pins.empty()) return InvalidInput("the Ipopt cross-check of the time scaling takes no pins");
  if (ipopt) return SolveSmoothIpoptRound(terms_, settings, cold, warm_, progress, stop);
  auto round = SolveSmoothRound(terms_, timing_, settings, cold, warm_, progress, stop);
  if (round.ok()) round->iterations += coarse_iterations;
  return round;
}

}  // namespace sketchmimic
