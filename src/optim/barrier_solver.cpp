#include "optim/barrier_solver.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

#include "optim/banded_lu.hpp"


namespace sketchmimic {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// One inequality c(y) = offset + c_prev y_prev + c_next y_next >= 0 (affine).
struct Term {
  int prev = -1, next = -1;
  double c_prev = 0.0, c_next = 0.0, offset = 0.0;
};

// Times and derivatives for one y (segments j = 1..K at index j - 1).
struct Evaluation {
  Eigen::VectorXd delta, da, db, daa, dab, dbb;  // per segment
  Eigen::VectorXd tau;                           // per node 1..K (index m - 1)
  Eigen::VectorXd dF_dtau;                       // per node 1..K
  Eigen::VectorXd suffix;                        // sum_{i >= j} dF/dtau_i
  Eigen::VectorXd grad;                          // dF/dy
  double objective = 0.0;
};

class Solver {
 public:
  explicit Solver(const BarrierProblem& p) : p_(p), k_(p.k), n_(p.k - 1) {
    // Bounds first (their count never changes), then both sides of every row,
    // so that a warm start can keep the multipliers of existing terms.
    for (int i = 0; i < n_; ++i) {
      terms_.push_back(Term{i, -1, 1.0, 0.0, 0.0});
      if (std::isfinite(p.upper[i])) terms_.push_back(Term{i, -1, -1.0, 0.0, p.upper[i]});
    }
    for (const BarrierRow& r : *p.rows) {
      if (std::isfinite(r.upper)) terms_.push_back(Term{r.prev, r.next, -r.c_prev, -r.c_next, r.upper});
      if (std::isfinite(r.lower)) terms_.push_back(Term{r.prev, r.next, r.c_prev, r.c_next, -r.lower});
    }
  }

  int num_terms() const { return static_cast<int>(terms_.size()); }

  double Value(const Term& t, const Eigen::VectorXd& y) const {
    return t.offset + (t.prev >= 0 ? t.c_prev * y[t.prev] : 0.0) + (t.next >= 0 ? t.c_next * y[t.next] : 0.0);
  }
  double Rate(const Term& t, const Eigen::VectorXd& dy) const {
    return (t.prev >= 0 ? t.c_prev * dy[t.prev] : 0.0) + (t.next >= 0 ? t.c_next * dy[t.next] : 0.0);
  }

  int VarPrev(int segment) const { return segment >= 2 ? segment - 2 : -1; }
  int VarNext(int segment) const { return segment <= k_ - 1 ? segment - 1 : -1; }

  void Evaluate(const Eigen::VectorXd& y, Evaluation& e) const {
    const double h = p_.h;
    e.delta.resize(k_);
    e.da.setZero(k_);
    e.db.setZero(k_);
    e.daa.setZero(k_);
    e.dab.setZero(k_);
    e.dbb.setZero(k_);
    for (int j = 1; j <= k_; ++j) {
      const int ia = VarPrev(j), ib = VarNext(j);
      const double a = ia >= 0 ? std::max(y[ia], 1e-300) : 0.0;
      const double b = ib >= 0 ? std::max(y[ib], 1e-300) : 0.0;
      const double ra = std::sqrt(a), rb = std::sqrt(b);
      const double sigma = ra + rb, s2 = sigma * sigma, s3 = s2 * sigma;
      e.delta[j - 1] = 2.0 * h / sigma;
      if (ia >= 0) {
        e.da[j - 1] = -h / (s2 * ra);
        e.daa[j - 1] = h * (1.0 / (s3 * a) + 0.5 / (s2 * a * ra));
      }
      if (ib >= 0) {
        e.db[j - 1] = -h / (s2 * rb);
        e.dbb[j - 1] = h * (1.0 / (s3 * b) + 0.5 / (s2 * b * rb));
      }
      if (ia >= 0 && ib >= 0) e.dab[j - 1] = h / (s3 * ra * rb);
    }
    e.tau.resize(k_);
    double t = 0.0;
    for (int m = 0; m < k_; ++m) e.tau[m] = (t += e.delta[m]);
    const double tk = e.tau[k_ - 1];
    const double w = 2.0 * p_.beta * h;
    e.dF_dtau.setZero(k_);
    double f = 0.0, cross = 0.0;
    for (int i = 1; i < k_; ++i) {
      const double r = e.tau[i - 1] - p_.c[i] * tk;
      f += p_.beta * h * r * r;
      e.dF_dtau[i - 1] = w * r;
      cross += w * r * p_.c[i];
    }
    e.dF_dtau[k_ - 1] = p_.gamma - cross;
    e.objective = f + p_.gamma * tk;
    e.suffix.resize(k_);
    double s = 0.0;
    for (int m = k_ - 1; m >= 0; --m) e.suffix[m] = (s += e.dF_dtau[m]);
    e.grad.setZero(n_);
    for (int j = 1; j <= k_; ++j) {
      const int ia = VarPrev(j), ib = VarNext(j);
      if (ia >= 0) e.grad[ia] += e.suffix[j - 1] * e.da[j - 1];
      if (ib >= 0) e.grad[ib] += e.suffix[j - 1] * e.db[j - 1];
    }
  }

  // Term values c(y) and rates a^T dy of all terms, in one pass each.
  void Values(const Eigen::VectorXd& y, Eigen::VectorXd& c) const {
    c.resize(num_terms());
    for (int k = 0; k < num_terms(); ++k) c[k] = Value(terms_[k], y);
  }
  void Rates(const Eigen::VectorXd& dy, Eigen::VectorXd& dc) const {
    dc.resize(num_terms());
    for (int k = 0; k < num_terms(); ++k) dc[k] = Rate(terms_[k], dy);
  }

  // Barrier merit F - mu sum log c; +inf outside the strict interior.
  static double Merit(const Evaluation& e, const Eigen::VectorXd& c, double mu) {
    if (!(c.minCoeff() > 0.0)) return kInf;
    return e.objective - mu * c.array().log().sum();
  }

  bool StrictlyFeasible(const Eigen::VectorXd& y) const {
    for (const Term& t : terms_) {
      if (!(Value(t, y) > 0.0)) return false;
    }
    return true;
  }

  // Builds and factors N = H + sum (z/c) a a^T (H the exact Hessian of F, or
  // with gauss_newton only its convex total-time curvature), shifted by
  // shift |A_ii| on the diagonal. Returns false if the factorization failed.
  bool Factor(const Eigen::VectorXd& c, const Eigen::VectorXd& z, const Evaluation& e, bool gauss_newton,
              double shift) {
    diag_.setZero(n_);
    off_.setZero(std::max(0, n_ - 1));  // off_[i] = N(i, i + 1)
    for (int j = 1; j <= k_; ++j) {
      const int ia = VarPrev(j), ib = VarNext(j);
      const double g = gauss_newton ? p_.gamma : e.suffix[j - 1];
      if (ia >= 0) diag_[ia] += g * e.daa[j - 1];
      if (ib >= 0) diag_[ib] += g * e.dbb[j - 1];
      if (ia >= 0 && ib >= 0) off_[ia] += g * e.dab[j - 1];
    }
    for (int k = 0; k < num_terms(); ++k) {
      const Term& t = terms_[k];
      const double sigma = z.size() ? z[k] / c[k] : 0.0;
      if (t.prev >= 0) diag_[t.prev] += sigma * t.c_prev * t.c_prev;
      if (t.next >= 0) diag_[t.next] += sigma * t.c_next * t.c_next;
      if (t.prev >= 0 && t.next >= 0) off_[std::min(t.prev, t.next)] += sigma * t.c_prev * t.c_next;
    }
    // Per-variable scale for the regularization shift delta |A_ii| (the
    // entries span many orders of magnitude near rest).
    scale_.resize(n_);
    for (int i = 0; i < n_; ++i) scale_[i] = std::max(std::abs(diag_[i]), 1e-12);
    if (shift > 0.0) diag_ += shift * scale_;
    // tau-Hessian M = D + border with tau_K: d_i = 2bh (i < K), d_K = 2bh sum c^2, b_i = -2bh c_i.
    const double w = 2.0 * p_.beta * p_.h;
    d_.resize(k_);
    double sum_c2 = 0.0;
    for (int i = 1; i < k_; ++i) {
      d_[i - 1] = w;
      sum_c2 += p_.c[i] * p_.c[i];
    }
    d_[k_ - 1] = std::max(w * sum_c2, 1e-300);
    // p = d tau_K / dy and q = R^T b (suffix sums of b along the segments).
    pv_.setZero(n_);
    qv_.setZero(n_);
    bs_.assign(k_ + 1, 0.0);
    double acc = 0.0;
    for (int i = k_ - 1; i >= 1; --i) bs_[i] = (acc += -w * p_.c[i]);
    for (int j = 1; j <= k_; ++j) {
      const int ia = VarPrev(j), ib = VarNext(j);
      const double bj = j <= k_ - 1 ? bs_[j] : 0.0;
      if (ia >= 0) {
        pv_[ia] += e.da[j - 1];
        qv_[ia] += bj * e.da[j - 1];
      }
      if (ib >= 0) {
        pv_[ib] += e.db[j - 1];
        qv_[ib] += bj * e.db[j - 1];
      }
    }
    // Banded augmented system [A J^T; J -E] (size 2K - 1, bandwidth 2),
    // unknowns ordered w_1, x_1, w_2, ..., x_{K-1}, w_K, with
    // E = Dif D^-1 Dif^T = (L^T D L)^-1 tridiagonal.
    const int size = 2 * k_ - 1;
    lu_.Reset(size, 2, 2);
    const auto set = [&](int row, int col, double value) { lu_.Add(row, col, value); };
    const auto iw = [](int m) { return 2 * (m - 1); };  // m = 1..K
    const auto ix = [](int i) { return 2 * i + 1; };    // variable i (node i + 1)
    rows_x_.resize(n_);
    for (int i = 0; i < n_; ++i) rows_x_[i] = ix(i);
    for (int i = 0; i < n_; ++i) {
      set(ix(i), ix(i), diag_[i]);
      if (i + 1 < n_) {
        set(ix(i), ix(i + 1), off_[i]);
        set(ix(i + 1), ix(i), off_[i]);
      }
    }
    for (int m = 1; m <= k_; ++m) {
      const int ia = VarPrev(m), ib = VarNext(m);
      if (ia >= 0) {
        set(iw(m), ix(ia), e.da[m - 1]);
        set(ix(ia), iw(m), e.da[m - 1]);
      }
      if (ib >= 0) {
        set(iw(m), ix(ib), e.db[m - 1]);
        set(ix(ib), iw(m), e.db[m - 1]);
      }
      set(iw(m), iw(m), -(1.0 / d_[m - 1] + (m >= 2 ? 1.0 / d_[m - 2] : 0.0)));
      if (m >= 2) {
        set(iw(m), iw(m - 1), 1.0 / d_[m - 2]);
        set(iw(m - 1), iw(m), 1.0 / d_[m - 2]);
      }
    }
    if (!lu_.Factor()) return false;
    return woodbury_.Prepare(pv_, qv_, [&](const Eigen::VectorXd& r) { return SolveBanded(r); });
  }

  // N^-1 rhs with the last factorization.
  Eigen::VectorXd Solve(const Eigen::VectorXd& rhs) const { return woodbury_.Solve(SolveBanded(rhs)); }

  // N0^-1 r through the factored banded augmented system.
  Eigen::VectorXd SolveBanded(const Eigen::VectorXd& r) const { return lu_.SolveAt(r, rows_x_); }

  // Right-hand side -grad F + sum_k ((mu - r_k) / c_k) a_k of the
  // primal-dual system (r: Mehrotra's second-order correction, may be empty).
  Eigen::VectorXd Rhs(const Eigen::VectorXd& c, const Evaluation& e, double mu, const Eigen::VectorXd& r) const {
    Eigen::VectorXd rhs = -e.grad;
    for (int k = 0; k < num_terms(); ++k) {
      const Term& t = terms_[k];
      const double w = (mu - (r.size() ? r[k] : 0.0)) / c[k];
      if (t.prev >= 0) rhs[t.prev] += w * t.c_prev;
      if (t.next >= 0) rhs[t.next] += w * t.c_next;
    }
    return rhs;
  }

  // Multiplier step dz_k = (mu - r_k) / c_k - z_k - (z_k / c_k) dc_k.
  static Eigen::VectorXd MultiplierStep(const Eigen::VectorXd& c, const Eigen::VectorXd& z, const Eigen::VectorXd& dc,
                                        double mu, const Eigen::VectorXd& r) {
    const Eigen::ArrayXd num = r.size() ? Eigen::ArrayXd(mu - r.array()) : Eigen::ArrayXd::Constant(c.size(), mu);
    return (num / c.array() - z.array() - z.array() / c.array() * dc.array()).matrix();
  }

  // Largest step in (0, 1] keeping every value c + alpha dc positive, times tau.
  static double MaxStep(const Eigen::VectorXd& c, const Eigen::VectorXd& dc, double tau) {
    double alpha = 1.0;
    for (int k = 0; k < c.size(); ++k) {
      if (dc[k] < 0.0) alpha = std::min(alpha, -tau * c[k] / dc[k]);
    }
    return alpha;
  }

  // Residuals of the optimality conditions: dual infeasibility and
  // complementarity against mu.
  std::pair<double, double> Errors(const Eigen::VectorXd& c, const Eigen::VectorXd& z, const Evaluation& e,
                                   double mu) const {
    Eigen::VectorXd r = e.grad;
    for (int k = 0; k < num_terms(); ++k) {
      const Term& t = terms_[k];
      if (t.prev >= 0) r[t.prev] -= z[k] * t.c_prev;
      if (t.next >= 0) r[t.next] -= z[k] * t.c_next;
    }
    const double compl_err = (c.array() * z.array() - mu).abs().maxCoeff();
    return {r.cwiseAbs().maxCoeff(), compl_err};
  }

  const std::vector<Term>& terms() const { return terms_; }

 private:
  const BarrierProblem& p_;
  int k_, n_;
  std::vector<Term> terms_;
  Eigen::VectorXd diag_, off_, d_, pv_, qv_, scale_;
  std::vector<double> bs_;
  BandedLu lu_;               ///< The augmented system N0.
  std::vector<int> rows_x_;   ///< Its rows of the variables.
  RankTwoWoodbury woodbury_;  ///< N = N0 + p q^T + q p^T.
};

}  // namespace

double TemporalObjective(const BarrierProblem& problem, const Eigen::VectorXd& y) {
  Solver solver(problem);
  Evaluation e;
  solver.Evaluate(y, e);
  return e.objective;
}

NewtonCheck NewtonDirectionForTesting(const BarrierProblem& problem, const Eigen::VectorXd& y, bool gauss_newton) {
  Solver solver(problem);
  Evaluation e;
  solver.Evaluate(y, e);
  NewtonCheck out;
  out.grad = e.grad;
  // Zero multipliers and mu: the constraint terms vanish from the system.
  const Eigen::VectorXd z = Eigen::VectorXd::Zero(solver.num_terms());
  Eigen::VectorXd c;
  solver.Values(y, c);
  solver.Factor(c, z, e, gauss_newton, 0.0);
  out.rhs = solver.Rhs(c, e, 0.0, Eigen::VectorXd());
  out.dy = solver.Solve(out.rhs);
  return out;
}

const char* BarrierStatusName(BarrierStatus status) {
  switch (status) {
    case BarrierStatus::kNotStarted: return "not_started";
    case BarrierStatus::kConverged: return "converged";
    case BarrierStatus::kNotConverged: return "not_converged";
    case BarrierStatus::kCancelled: return "cancelled";
  }
  return "unknown";
}

BarrierResult SolveTemporalBarrier(const BarrierProblem& problem, const Eigen::VectorXd& y0,
                                   const BarrierOptions& options, const ProgressCallback& progress,
                                   const StopToken& stop, const Eigen::VectorXd* z0) {
  BarrierResult result;
  result.y = y0;
  Solver solver(problem);
  if (!solver.StrictlyFeasible(result.y)) return result;
  result.status = BarrierStatus::kNotConverged;
  const int m = solver.num_terms();
  Evaluation e, trial_e;
  // Centred multipliers (c_k z_k = mu), or the previous ones kept within a
  // band around that centre.
  Eigen::VectorXd z(m), c, dc, c_trial;
  solver.Values(result.y, c);
  solver.Evaluate(result.y, e);
  // The barrier weights are relative to the objective at the start (as if it
  // were kBarrierObjectiveScale, the bench strokes' typical value, where they were
  // tuned): the objective is divided by the sketch's duration, and absolute
  // weights left a problem scaled by 1e-5 short of its optimum (test).
  const double mu_scale = std::max(std::abs(e.objective), 1e-300) / kBarrierObjectiveScale;
  const double mu_final = options.mu_final * mu_scale;
  for (int k = 0; k < m; ++k) {
    const double centred = options.mu_initial * mu_scale / c[k];
    z[k] = (z0 && z0->size() == m) ? std::clamp((*z0)[k], 1e-3 * centred, 1e3 * centred) : centred;
  }
  const Eigen::VectorXd none;
  const double grad_ref = std::max(e.grad.size() ? e.grad.cwiseAbs().maxCoeff() : 0.0, 1e-300);
  int it = 0, stalled = 0;
  for (; it < options.max_iterations; ++it) {
    if (stop.stop_requested()) {
      result.status = BarrierStatus::kCancelled;
      return result;
    }
    const double mu_avg = c.dot(z) / m;
    // Relative to the objective's own gradient (the first one's, or this one's
    // if larger): the objective is scaled by the sketch's duration, and a
    // long sketch of a fast motion has gradients of 1e-4 or less, where an
    // absolute tolerance called a point 4x off the optimum converged.
    const double grad_scale = std::max(grad_ref, e.grad.cwiseAbs().maxCoeff());
    const auto [dual0, compl0] = solver.Errors(c, z, e, 0.0);
    if (progress) progress(ProgressReport{SolveStage::kTiming, it, e.objective, 0.0, {}});
    // Converged: complementarity closed and either the optimality conditions
    // hold or the objective has stopped moving (Gauss-Newton's linear tail on
    // this nonconvex objective).
    if (mu_avg <= mu_final && (dual0 <= 1e-7 * grad_scale || stalled >= 3)) {
      result.status = BarrierStatus::kConverged;
      break;
    }
    // Gauss-Newton model (convex): its steps are reliable on this nonconvex
    // objective and found the better local minima in our comparisons.
    if (!solver.Factor(c, z, e, true, 0.0)) break;
    // Mehrotra predictor-corrector: affine step, centring from its progress,
    // then the corrected step.
    const Eigen::VectorXd dy_aff = solver.Solve(solver.Rhs(c, e, 0.0, none));
    solver.Rates(dy_aff, dc);
    const Eigen::VectorXd dz_aff = Solver::MultiplierStep(c, z, dc, 0.0, none);
    const double ap = Solver::MaxStep(c, dc, 1.0), ad = Solver::MaxStep(z, dz_aff, 1.0);
    const double mu_aff = ((c + ap * dc).array() * (z + ad * dz_aff).array()).sum() / m;
    const Eigen::VectorXd corr = (dc.array() * dz_aff.array()).matrix();
    const double sigma = std::clamp(std::pow(mu_aff / mu_avg, 3.0), 0.0, 1.0);
    const double mu = std::max(sigma * mu_avg, mu_final / 10.0);
    const Eigen::VectorXd dy = solver.Solve(solver.Rhs(c, e, mu, corr));
    solver.Rates(dy, dc);
    const Eigen::VectorXd dz = Solver::MultiplierStep(c, z, dc, mu, corr);
    if (!dy.allFinite() || !dz.allFinite()) break;
    double alpha = Solver::MaxStep(c, dc, 0.995);
    const double alpha_z = Solver::MaxStep(z, dz, 0.995);
    // Safeguard for the nonlinear objective: the barrier merit at the target
    // mu must not increase (halve the step otherwise).
    const double merit = Solver::Merit(e, c, mu);
    Eigen::VectorXd trial;
    for (int ls = 0; ls < 30; ++ls) {
      trial = result.y + alpha * dy;
      solver.Evaluate(trial, trial_e);
      c_trial = c + alpha * dc;  // the terms are affine in y
      if (Solver::Merit(trial_e, c_trial, mu) <= merit + 1e-8 * std::abs(merit)) break;
      alpha *= 0.5;
    }
    const double decrease = e.objective - trial_e.objective;
    stalled = std::abs(decrease) <= options.objective_tolerance * std::abs(e.objective) ? stalled + 1 : 0;
    result.y = trial;
    e = trial_e;
    c = c_trial;
    z += alpha_z * dz;
    z = z.cwiseMax((mu / 1e10) * c.cwiseInverse()).cwiseMin((1e10 * mu) * c.cwiseInverse());
  }
  result.iterations = it;
  result.objective = e.objective;
  result.z = z;
  return result;
}

}  // namespace sketchmimic
