#include "optim/segment_barrier.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>

#include "optim/banded_lu.hpp"


namespace sketchmimic {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Segment times, node times and the objective's derivatives at one v.
struct Evaluation {
  std::vector<double> delta;
  std::vector<WindowVector> grads;  // d delta_m / dv
  std::vector<WindowMatrix> hess;   // d2 delta_m / dv2
  Eigen::VectorXd tau, dF_dtau, suffix, grad;
  std::vector<WindowVector> pin_partial;  // d (time into the pin's segment) / dv
  std::vector<double> pin_residual;       // tau_p - time_p + shift_p
  double objective = kInf;
  bool finite = false;
};

class Solver {
 public:
  Solver(const SegmentTimeModel& model, const SegmentObjective& obj)
      : model_(model), obj_(obj), k_(model.num_segments()), n_(model.num_variables()),
        temporal_(obj.beta > 0.0 && static_cast<int>(obj.c.size()) == model.num_segments() + 1),
        low_rank_(temporal_ || !obj.pins.empty()) {
    Layout();
  }

  int num_terms() const { return model_.num_terms(); }

  void Evaluate(const Eigen::VectorXd& v, Evaluation& e) const {
    e.delta.resize(k_);
    e.grads.resize(k_);
    e.hess.resize(k_);
    e.finite = true;
    for (int m = 0; m < k_; ++m) {
      if (!model_.SegmentTime(v, m, e.delta[m], e.grads[m], &e.hess[m]) || !std::isfinite(e.delta[m])) {
        e.finite = false;
        e.objective = kInf;
        return;
      }
    }
    e.tau.resize(k_);
    double t = 0.0;
    for (int m = 0; m < k_; ++m) e.tau[m] = (t += e.delta[m]);
    const double tk = e.tau[k_ - 1];
    e.dF_dtau.setZero(k_);
    double f = 0.0;
    if (temporal_) {
      const double w = 2.0 * obj_.beta * obj_.h;
      double cross = 0.0;
      for (int i = 1; i < k_; ++i) {
        const double r = e.tau[i - 1] - obj_.c[i] * tk;
        f += obj_.beta * obj_.h * r * r;
        e.dF_dtau[i - 1] = w * r;
        cross += w * r * obj_.c[i];
      }
      e.dF_dtau[k_ - 1] = obj_.gamma - cross;
    } else {
      e.dF_dtau[k_ - 1] = obj_.gamma;
    }
    const double rho = obj_.pin_weight;
    const size_t np = obj_.pins.size();
    e.pin_partial.resize(np);
    e.pin_residual.resize(np);
    for (size_t p = 0; p < np; ++p) {
      const SegmentPin& pin = obj_.pins[p];
      double part = 0.0;
      if (!model_.PartialSegmentTime(v, pin.segment, pin.lambda, part, e.pin_partial[p]) || !std::isfinite(part)) {
        e.finite = false;
        e.objective = kInf;
        return;
      }
      const double shift = p < obj_.pin_shift.size() ? obj_.pin_shift[p] : 0.0;
      const double r = (pin.segment > 0 ? e.tau[pin.segment - 1] : 0.0) + part - pin.time + shift;
      e.pin_residual[p] = r;
      f += 0.5 * rho * r * r;
      if (pin.segment > 0) e.dF_dtau[pin.segment - 1] += rho * r;
    }
    e.objective = f + obj_.gamma * tk;
    e.suffix.resize(k_);
    double s = 0.0;
    for (int m = k_ - 1; m >= 0; --m) e.suffix[m] = (s += e.dF_dtau[m]);
    e.grad.setZero(n_);
    for (int m = 0; m < k_; ++m) AddScaled(e.grads[m], e.suffix[m], e.grad);
    for (size_t p = 0; p < np; ++p) AddScaled(e.pin_partial[p], rho * e.pin_residual[p], e.grad);
  }

  // d tau_p / dv of every pin (dense), scaled by sqrt(rho): the columns of
  // the pins' Gauss-Newton term.
  Eigen::MatrixXd PinColumns(const Evaluation& e) const {
    const int np = static_cast<int>(obj_.pins.size());
    Eigen::MatrixXd cols = Eigen::MatrixXd::Zero(n_, np);
    const double root = std::sqrt(obj_.pin_weight);
    for (int p = 0; p < np; ++p) {
      Eigen::VectorXd g = Eigen::VectorXd::Zero(n_);
      for (int m = 0; m < obj_.pins[p].segment; ++m) AddScaled(e.grads[m], 1.0, g);
      AddScaled(e.pin_partial[p], 1.0, g);
      cols.col(p) = root * g;
    }
    return cols;
  }

  static void AddScaled(const WindowVector& g, double scale, Eigen::VectorXd& out) {
    for (int j = 0; j < g.window.count; ++j) out[g.window.first + j] += scale * g.g[j];
  }

  // Builds and factors N = A + J^T (L^T D L) J + (p q^T + q p^T) with
  // A = g sum_m d2 delta_m + sum (z/c) a a^T (the Gauss-Newton model: only
  // the total-time curvature of the segment times). Returns false if the
  // factorization failed.
  bool Factor(const Eigen::VectorXd& c, const Eigen::VectorXd& z, const std::vector<WindowVector>& term_grads,
              const Evaluation& e) {
    lu_.Reset(size_, bw_, bw_);
    // Every window's 3x3 block is summed here first (the terms of a segment
    // share its window), then added to the band once: adding each term's
    // entries to the band was most of this function.
    block_.assign(n_, {});
    block_count_.assign(n_, 0);
    const auto add_block = [&](const VarWindow& w, const auto& entry) {
      if (w.count <= 0) return;
      std::array<double, 9>& B = block_[w.first];
      block_count_[w.first] = std::max<int>(block_count_[w.first], w.count);
      for (int a = 0; a < w.count; ++a) {
        for (int b = 0; b <= a; ++b) B[3 * a + b] += entry(a, b);
      }
    };
    const double g = obj_.gamma > 0.0 ? obj_.gamma : 0.0;
    for (int m = 0; m < k_; ++m) {
      const WindowMatrix& h = e.hess[m];
      add_block(e.grads[m].window, [&](int a, int b) { return g * h[3 * a + b]; });
    }
    for (int k = 0; k < num_terms(); ++k) {
      const double sigma = z[k] / c[k];
      const WindowVector& t = term_grads[k];
      add_block(t.window, [&](int a, int b) { return sigma * t.g[a] * t.g[b]; });
    }
    for (int first = 0; first < n_; ++first) {
      const std::array<double, 9>& B = block_[first];
      for (int a = 0; a < block_count_[first]; ++a) {
        for (int b = 0; b < a; ++b) {
          SetX(first + a, first + b, B[3 * a + b]);
          SetX(first + b, first + a, B[3 * a + b]);
        }
        SetX(first + a, first + a, B[4 * a]);
      }
    }
    if (temporal_) AddTemporal(e);
    if (!lu_.Factor()) return false;
    if (!low_rank_) return true;
    const Eigen::MatrixXd pins = PinColumns(e);
    const int extra = temporal_ ? 2 : 0;
    Eigen::MatrixXd u(n_, extra + pins.cols()), w(n_, extra + pins.cols());
    if (temporal_) {
      u.col(0) = pv_;
      u.col(1) = qv_;
      w.col(0) = qv_;
      w.col(1) = pv_;
    }
    u.rightCols(pins.cols()) = pins;
    w.rightCols(pins.cols()) = pins;
    return woodbury_.Prepare(u, w, [&](const Eigen::VectorXd& r) { return SolveBanded(r); });
  }

  // N^-1 rhs with the last factorization.
  Eigen::VectorXd Solve(const Eigen::VectorXd& rhs) const {
    const Eigen::VectorXd zr = SolveBanded(rhs);
    return low_rank_ ? woodbury_.Solve(zr) : zr;
  }

  Eigen::VectorXd Rhs(const Eigen::VectorXd& c, const std::vector<WindowVector>& term_grads, const Evaluation& e,
                      double mu, const Eigen::VectorXd& r) const {
    Eigen::VectorXd rhs = -e.grad;
    for (int k = 0; k < num_terms(); ++k) AddScaled(term_grads[k], (mu - (r.size() ? r[k] : 0.0)) / c[k], rhs);
    return rhs;
  }

  static void Rates(const std::vector<WindowVector>& term_grads, const Eigen::VectorXd& dv, Eigen::VectorXd& dc) {
    dc.resize(static_cast<Eigen::Index>(term_grads.size()));
    for (size_t k = 0; k < term_grads.size(); ++k) dc[k] = term_grads[k].Dot(dv);
  }

  static Eigen::VectorXd MultiplierStep(const Eigen::VectorXd& c, const Eigen::VectorXd& z, const Eigen::VectorXd& dc,
                                        double mu, const Eigen::VectorXd& r) {
    const Eigen::ArrayXd num = r.size() ? Eigen::ArrayXd(mu - r.array()) : Eigen::ArrayXd::Constant(c.size(), mu);
    return (num / c.array() - z.array() - z.array() / c.array() * dc.array()).matrix();
  }

  static double MaxStep(const Eigen::VectorXd& c, const Eigen::VectorXd& dc, double tau) {
    double alpha = 1.0;
    for (int k = 0; k < c.size(); ++k) {
      if (dc[k] < 0.0) alpha = std::min(alpha, -tau * c[k] / dc[k]);
    }
    return alpha;
  }

  double DualError(const Eigen::VectorXd& z, const std::vector<WindowVector>& term_grads, const Evaluation& e) const {
    Eigen::VectorXd r = e.grad;
    for (int k = 0; k < num_terms(); ++k) AddScaled(term_grads[k], -z[k], r);
    return r.size() ? r.cwiseAbs().maxCoeff() : 0.0;
  }

 private:
  // Orders the unknowns (variables, and with beta > 0 one auxiliary per
  // segment placed beside its window) and finds the band width.
  void Layout() {
    pos_x_.resize(n_);
    if (!temporal_) {
      std::iota(pos_x_.begin(), pos_x_.end(), 0);
      size_ = n_;
    } else {
      std::vector<std::pair<double, int>> keys;  // (key, id): id < n a variable, else segment id - n
      for (int i = 0; i < n_; ++i) keys.push_back({static_cast<double>(i), i});
      for (int m = 0; m < k_; ++m) {
        const VarWindow w = model_.SegmentWindow(m);
        keys.push_back({w.count > 0 ? w.first + 0.5 * (w.count - 1) - 0.25 : m - 0.25, n_ + m});
      }
      std::stable_sort(keys.begin(), keys.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
      pos_w_.resize(k_);
      for (size_t p = 0; p < keys.size(); ++p) {
        if (keys[p].second < n_) pos_x_[keys[p].second] = static_cast<int>(p);
        else pos_w_[keys[p].second - n_] = static_cast<int>(p);
      }
      size_ = n_ + k_;
    }
    bw_ = 0;
    const auto span = [&](int a, int b) { bw_ = std::max(bw_, std::abs(a - b)); };
    for (int i = 0; i < n_; ++i) {
      for (int j = i; j < std::min(n_, i + 3); ++j) span(pos_x_[i], pos_x_[j]);
    }
    if (temporal_) {
      for (int m = 0; m < k_; ++m) {
        const VarWindow w = model_.SegmentWindow(m);
        for (int j = 0; j < w.count; ++j) span(pos_w_[m], pos_x_[w.first + j]);
        if (m > 0) span(pos_w_[m], pos_w_[m - 1]);
      }
    }
    bw_ = std::max(bw_, 1);
  }

  void Set(int row, int col, double value) { lu_.Add(row, col, value); }
  void SetX(int i, int j, double value) { Set(pos_x_[i], pos_x_[j], value); }

  // The J^T (L^T D L) J part as [A J^T; J -E], and p, q of the rank-2 term.
  void AddTemporal(const Evaluation& e) {
    const double w = 2.0 * obj_.beta * obj_.h;
    d_.resize(k_);
    double sum_c2 = 0.0;
    for (int i = 1; i < k_; ++i) {
      d_[i - 1] = w;
      sum_c2 += obj_.c[i] * obj_.c[i];
    }
    d_[k_ - 1] = std::max(w * sum_c2, 1e-300);
    pv_.setZero(n_);
    qv_.setZero(n_);
    bs_.assign(k_ + 1, 0.0);
    double acc = 0.0;
    for (int i = k_ - 1; i >= 1; --i) bs_[i] = (acc += -w * obj_.c[i]);
    for (int m = 0; m < k_; ++m) {  // segment m + 1
      const double bj = m + 1 <= k_ - 1 ? bs_[m + 1] : 0.0;
      AddScaled(e.grads[m], 1.0, pv_);
      AddScaled(e.grads[m], bj, qv_);
      const VarWindow& win = e.grads[m].window;
      for (int j = 0; j < win.count; ++j) {
        Set(pos_w_[m], pos_x_[win.first + j], e.grads[m].g[j]);
        Set(pos_x_[win.first + j], pos_w_[m], e.grads[m].g[j]);
      }
      Set(pos_w_[m], pos_w_[m], -(1.0 / d_[m] + (m >= 1 ? 1.0 / d_[m - 1] : 0.0)));
      if (m >= 1) {
        Set(pos_w_[m], pos_w_[m - 1], 1.0 / d_[m - 1]);
        Set(pos_w_[m - 1], pos_w_[m], 1.0 / d_[m - 1]);
      }
    }
  }

  Eigen::VectorXd SolveBanded(const Eigen::VectorXd& r) const { return lu_.SolveAt(r, pos_x_); }

  const SegmentTimeModel& model_;
  const SegmentObjective& obj_;
  int k_, n_;
  bool temporal_, low_rank_;
  std::vector<int> pos_x_, pos_w_;
  int size_ = 0, bw_ = 1;
  std::vector<double> bs_;
  BandedLu lu_;               ///< The (augmented) banded system N0.
  LowRankWoodbury woodbury_;  ///< N = N0 + p q^T + q p^T (beta > 0) + the pins' rho g g^T.
  Eigen::VectorXd d_, pv_, qv_;
  std::vector<std::array<double, 9>> block_;  ///< Factor's per-window sums (lower triangle), by the window's first variable.
  std::vector<int> block_count_;
};

// sum_k log c_k for c > 0, one logarithm per eight terms: a product of
// eight stays a normal number unless a term is beyond 1e+-38, and such a
// chunk takes the terms' own logarithms.
double LogSum(const Eigen::VectorXd& c) {
  constexpr int kChunk = 8;
  const Eigen::Index n = c.size();
  double sum = 0.0;
  Eigen::Index k = 0;
  for (; k + kChunk <= n; k += kChunk) {
    double p = 1.0;
    for (int i = 0; i < kChunk; ++i) p *= c[k + i];
    if (std::isnormal(p)) {
      sum += std::log(p);
    } else {
      for (int i = 0; i < kChunk; ++i) sum += std::log(c[k + i]);
    }
  }
  for (; k < n; ++k) sum += std::log(c[k]);
  return sum;
}

double Merit(const Evaluation& e, const Eigen::VectorXd& c, double mu) {
  if (!e.finite || !(c.size() == 0 || c.minCoeff() > 0.0)) return kInf;
  return e.objective - mu * LogSum(c);
}

// The Mehrotra predictor-corrector direction (dv, dz) on the factored
// Newton matrix: the affine step's reach sets the barrier weight, which is
// returned (never below mu_floor). dc: the terms' rates along dv.
double MehrotraStep(const Solver& solver, const Eigen::VectorXd& c, const Eigen::VectorXd& z,
                    const std::vector<WindowVector>& grads, const Evaluation& e, double mu_floor, Eigen::VectorXd& dc,
                    Eigen::VectorXd& dv, Eigen::VectorXd& dz) {
  const Eigen::VectorXd none;
  const Eigen::Index m = c.size();
  const double mu_avg = m > 0 ? c.dot(z) / m : 0.0;
  const Eigen::VectorXd dv_aff = solver.Solve(solver.Rhs(c, grads, e, 0.0, none));
  Solver::Rates(grads, dv_aff, dc);
  const Eigen::VectorXd dz_aff = Solver::MultiplierStep(c, z, dc, 0.0, none);
  const double ap = Solver::MaxStep(c, dc, 1.0), ad = Solver::MaxStep(z, dz_aff, 1.0);
  const double mu_aff = m > 0 ? ((c + ap * dc).array() * (z + ad * dz_aff).array()).sum() / m : 0.0;
  const Eigen::VectorXd corr = (dc.array() * dz_aff.array()).matrix();
  const double sigma = mu_avg > 0.0 ? std::clamp(std::pow(mu_aff / mu_avg, 3.0), 0.0, 1.0) : 0.0;
  const double mu = std::max(sigma * mu_avg, mu_floor);
  dv = solver.Solve(solver.Rhs(c, grads, e, mu, corr));
  Solver::Rates(grads, dv, dc);
  dz = Solver::MultiplierStep(c, z, dc, mu, corr);
  return mu;
}

// Backtracks alpha along dv from y until the merit at barrier weight mu is
// no more than `merit` (y's); false if no step of 30 halvings is.
bool SearchStep(const SegmentTimeModel& model, const Solver& solver, const Eigen::VectorXd& y,
                const Eigen::VectorXd& dv, double mu, double merit, double& alpha, Eigen::VectorXd& trial,
                Evaluation& trial_e, Eigen::VectorXd& c_trial) {
  for (int ls = 0; ls < 30; ++ls) {
    trial = y + alpha * dv;
    solver.Evaluate(trial, trial_e);
    model.TermValues(trial, c_trial);
    if (Merit(trial_e, c_trial, mu) <= merit + 1e-8 * std::abs(merit)) return true;
    alpha *= 0.5;
  }
  return false;
}

}  // namespace

double SegmentObjectiveValue(const SegmentTimeModel& model, const SegmentObjective& objective,
                             const Eigen::VectorXd& v) {
  Solver solver(model, objective);
  Evaluation e;
  solver.Evaluate(v, e);
  return e.objective;
}

NewtonCheck SegmentNewtonDirectionForTesting(const SegmentTimeModel& model, const SegmentObjective& objective,
                                             const Eigen::VectorXd& v) {
  Solver solver(model, objective);
  Evaluation e;
  solver.Evaluate(v, e);
  NewtonCheck out;
  out.grad = e.grad;
  const Eigen::VectorXd z = Eigen::VectorXd::Zero(solver.num_terms());
  Eigen::VectorXd c = Eigen::VectorXd::Ones(solver.num_terms());
  std::vector<WindowVector> grads;
  model.TermGradients(v, grads);
  solver.Factor(c, z, grads, e);
  out.rhs = solver.Rhs(c, grads, e, 0.0, Eigen::VectorXd());
  out.dy = solver.Solve(out.rhs);
  return out;
}

namespace {

BarrierResult SolveFixedObjective(SegmentTimeModel& model, const SegmentObjective& objective,
                                  const Eigen::VectorXd& v0, const BarrierOptions& options,
                                  const ProgressCallback& progress, const StopToken& stop, const Eigen::VectorXd* z0) {
  BarrierResult result;
  result.y = v0;
  Solver solver(model, objective);
  int m = solver.num_terms();
  Eigen::VectorXd c, dc, c_trial;
  model.TermValues(result.y, c);
  Evaluation e, trial_e;
  solver.Evaluate(result.y, e);
  if ((m > 0 && !(c.minCoeff() > 0.0)) || !e.finite) return result;
  result.status = BarrierStatus::kNotConverged;
  std::vector<WindowVector> grads;
  model.TermGradients(result.y, grads);
  // The barrier weights are relative to the objective's scale at the start
  // (as if it were kBarrierObjectiveScale, the bench strokes' typical value, where
  // the absolute settings were tuned): stage 2 divides its objective by the
  // sketch's duration, and a long sketch of a fast motion is 20x smaller.
  // On the planar4 bench strokes: 7 % fewer iterations, objectives within 0.05 %.
  const double mu_scale = std::max(std::abs(e.objective), 1e-300) / kBarrierObjectiveScale;
  const double mu_final = options.mu_final * mu_scale;
  Eigen::VectorXd z(m);
  for (int k = 0; k < m; ++k) {
    const double centred = options.mu_initial * mu_scale / c[k];
    z[k] = (z0 && z0->size() == m && std::isfinite((*z0)[k])) ? std::clamp((*z0)[k], 1e-3 * centred, 1e3 * centred) : centred;
  }
  Eigen::VectorXd dv, dz;
  const double grad_ref = std::max(e.grad.size() ? e.grad.cwiseAbs().maxCoeff() : 0.0, 1e-300);
  int it = 0, stalled = 0;
  for (; it < options.max_iterations; ++it) {
    if (stop.stop_requested()) {
      result.status = BarrierStatus::kCancelled;
      return result;
    }
    const double mu_avg = m > 0 ? c.dot(z) / m : 0.0;
    // Relative to the objective's own gradient (the first one's, or this one's
    // if larger): the objective is scaled by the sketch's duration, and a
    // long sketch of a fast motion has gradients of 1e-4 or less, where an
    // absolute tolerance called a point 4x off the optimum converged.
    const double grad_scale = std::max(grad_ref, e.grad.cwiseAbs().maxCoeff());
    const double dual0 = solver.DualError(z, grads, e);
    if (progress) progress(ProgressReport{SolveStage::kTiming, it, e.objective, 0.0, {}});
    if (mu_avg <= mu_final && (dual0 <= 1e-7 * grad_scale || stalled >= 3)) {
      result.status = BarrierStatus::kConverged;
      break;
    }
    if (!solver.Factor(c, z, grads, e)) break;
    const double mu = MehrotraStep(solver, c, z, grads, e, mu_final / 10.0, dc, dv, dz);
    if (!dv.allFinite() || !dz.allFinite()) break;
    // The terms are affine or convex: a step that keeps their linearization
    // positive keeps them positive.
    double alpha = Solver::MaxStep(c, dc, 0.995);
    const double alpha_z = Solver::MaxStep(z, dz, 0.995);
    Eigen::VectorXd trial;
    if (!SearchStep(model, solver, result.y, dv, mu, Merit(e, c, mu), alpha, trial, trial_e, c_trial)) break;
    // Terms the model had left out that the new iterate comes near join,
    // with centred multipliers. If it breaks one, the step is shortened to
    // hold the joined terms too (they held strictly here, and each is affine
    // or convex, so its linearization bounds the step) and searched again
    // with their barrier in the merit; it stays where it was only if no
    // such step decreases the merit.
    bool moved = false;
    for (int pass = 0; pass < 4; ++pass) {
      bool violated = false;
      const int added = model.ScreenTerms(trial, violated);
      if (added > 0) {
        Eigen::VectorXd z_new(m + added);
        z_new.head(m) = z;
        model.TermValues(violated ? result.y : trial, violated ? c : c_trial);
        const Eigen::VectorXd& at = violated ? c : c_trial;
        for (int k = m; k < m + added; ++k) z_new[k] = mu / at[k];
        z = z_new;
        dz.conservativeResize(m + added);
        dz.tail(added).setZero();
        m += added;
      }
      if (!violated) {
        moved = true;
        break;
      }
      // c holds every term at result.y now.
      model.TermGradients(result.y, grads);
      Solver::Rates(grads, dv, dc);
      double cap = alpha;
      for (int k = m - added; k < m; ++k) {
        if (dc[k] < 0.0) cap = std::min(cap, -0.995 * c[k] / dc[k]);
      }
      alpha = cap;
      if (!SearchStep(model, solver, result.y, dv, mu, Merit(e, c, mu), alpha, trial, trial_e, c_trial)) break;
    }
    if (!moved) {  // c and grads already hold every term at result.y (the last pass broke one)
      stalled = 0;
      continue;
    }
    const double decrease = e.objective - trial_e.objective;
    stalled = std::abs(decrease) <= options.objective_tolerance * std::abs(e.objective) ? stalled + 1 : 0;
    result.y = trial;
    e = trial_e;
    c = c_trial;
    z += alpha_z * dz;
    z = z.cwiseMax((mu / 1e10) * c.cwiseInverse()).cwiseMin((1e10 * mu) * c.cwiseInverse());
    model.TermGradients(result.y, grads);
  }
  result.iterations = it;
  result.objective = e.objective;
  result.z = z;
  return result;
}

}  // namespace

std::vector<double> SegmentPinTimes(const SegmentTimeModel& model, const SegmentObjective& objective,
                                    const Eigen::VectorXd& v) {
  SegmentObjective plain = objective;
  plain.pin_shift.clear();
  plain.pin_weight = 0.0;
  Solver solver(model, plain);
  Evaluation e;
  solver.Evaluate(v, e);
  std::vector<double> times(objective.pins.size(), kInf);
  if (!e.finite) return times;
  for (size_t p = 0; p < times.size(); ++p) times[p] = e.pin_residual[p] + objective.pins[p].time;
  return times;
}

BarrierResult SolveSegmentBarrier(SegmentTimeModel& model, const SegmentObjective& objective,
                                  const Eigen::VectorXd& v0, const BarrierOptions& options,
                                  const ProgressCallback& progress, const StopToken& stop, const Eigen::VectorXd* z0) {
  if (objective.pins.empty()) return SolveFixedObjective(model, objective, v0, options, progress, stop, z0);
  // The method of multipliers (segment_barrier.hpp): each round solves
  // from where the last ended, with a re-tune's barrier weight.
  const size_t np = objective.pins.size();
  SegmentObjective alm = objective;
  alm.pin_shift.assign(np, 0.0);
  std::vector<double> last_error(np, kInf);
  BarrierOptions round_options = options;
  BarrierResult result;
  Eigen::VectorXd y = v0, z;
  const Eigen::VectorXd* z_start = z0;
  int iterations = 0, stuck = 0;
  for (int round = 0; round < std::max(1, alm.pin_rounds); ++round) {
    BarrierResult r = SolveFixedObjective(model, alm, y, round_options, progress, stop, z_start);
    iterations += r.iterations;
    if (!r.started() || r.status == BarrierStatus::kCancelled) {
      r.iterations = iterations;
      return r;
    }
    result = r;
    y = r.y;
    z = r.z;
    z_start = &z;
    round_options.mu_initial = std::min(options.mu_initial, 1e-6);
    const std::vector<double> times = SegmentPinTimes(model, alm, y);
    bool met = true, slow = false, moving = false;
    for (size_t p = 0; p < np; ++p) {
      const double error = times[p] - alm.pins[p].time;
      if (std::abs(error) > alm.pin_tolerance) {
        met = false;
        // A pin the limits keep from its time stays where it is whatever
        // rho and the shift: stop once no missed pin moves by a tenth.
        if (!(std::abs(error) >= 0.9 * last_error[p])) moving = true;
      }
      if (!(std::abs(error) <= 0.25 * last_error[p])) slow = true;
      last_error[p] = std::abs(error);
      alm.pin_shift[p] += error;
    }
    if (met) break;
    stuck = moving ? 0 : stuck + 1;
    if (stuck >= 3) break;
    if (slow && alm.pin_weight < 1e12) {  // rho tenfold, lambda = rho shift kept
      alm.pin_weight *= 10.0;
      for (double& shift : alm.pin_shift) shift /= 10.0;
    }
  }
  result.iterations = iterations;
  SegmentObjective plain = objective;
  plain.pins.clear();
  result.objective = SegmentObjectiveValue(model, plain, result.y);
  return result;
}

}  // namespace sketchmimic
