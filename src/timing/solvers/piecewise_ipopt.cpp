// Stage 2 through Ipopt (the cross-check of the reachability and barrier
// solvers), in the paper's variables.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/text.hpp"
#include "timing/solvers/piecewise_rounds.hpp"

namespace sketchmimic {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The NLP for fixed weights over the solver's current constraint rows, in
// the paper's variables: scaled path speeds v_i = sd_i t_ref (v = sqrt(y)),
// i = 1..K-1, and with beta > 0 the scaled node times tau_i = t_i / t_ref,
// i = 1..K. Segment times are 2h / (v_{i-1} + v_i), smooth down to rest;
// the limit rows, linear in y = v^2, are quadratic in v.
class TimingNlp : public NlpProblem {
 public:
  /// The rows, timing and initial guess must outlive the problem.
  TimingNlp(const PiecewiseRows& rows, const SketchTiming& timing, const Eigen::VectorXd& initial_y, double beta,
            double gamma)
      : d_(rows), timing_(timing), initial_y_(initial_y), k_(rows.segments()), nv_(rows.segments() - 1),
        temporal_(beta > 0.0 && !timing.normalized.empty()),
        beta_(beta), gamma_(gamma) {
    nt_ = temporal_ ? k_ : 0;
    scale_ = temporal_ ? 1.0 / (gamma_ * d_.t_ref() + beta_ * d_.t_ref() * d_.t_ref()) : 1.0;
    BuildStructures();
  }

  bool temporal() const { return temporal_; }
  int num_variables() const override { return nv_ + nt_; }
  int num_constraints() const override { return (temporal_ ? k_ : 0) + static_cast<int>(d_.rows().size()); }
  int Tau(int node) const { return nv_ + node - 1; }  // tau_node for node 1..K

  void Bounds(Vec xl, Vec xu, Vec gl, Vec gu) const override {
    for (int i = 0; i < nv_; ++i) {
      xl[i] = 0.0;
      xu[i] = std::sqrt(d_.node_upper()[i + 1]);
    }
    for (int i = 0; i < nt_; ++i) {
      xl[nv_ + i] = 0.0;
      xu[nv_ + i] = kInf;
    }
    int r = 0;
    if (temporal_) {
      for (; r < k_; ++r) gl[r] = gu[r] = 0.0;
    }
    for (const auto& row : d_.rows()) {
      gl[r] = row.lower;
      gu[r] = row.upper;
      ++r;
    }
  }

  void InitialPoint(Vec z) const override {
    z.head(nv_) = initial_y_.cwiseMax(0.0).cwiseSqrt();
    if (temporal_) FillTimes(z);
  }

  // Node times consistent with the speeds in z.
  void FillTimes(Vec z) const {
    double tau = 0.0;
    for (int i = 1; i <= k_; ++i) {
      tau += 2.0 * d_.ds() / Sigma(z, i);
      z[Tau(i)] = tau;
    }
  }

  double V(ConstVec z, int node) const {
    const int var = d_.VarOfNode(node);
    return var >= 0 ? z[var] : 0.0;
  }
  double Sigma(ConstVec z, int i) const { return std::max(V(z, i - 1) + V(z, i), 1e-300); }

  bool Objective(ConstVec z, double& f) override {
    if (!temporal_) {
      double t = 0.0;
      for (int i = 1; i <= k_; ++i) t += 2.0 * d_.ds() / Sigma(z, i);
      f = t;
      return std::isfinite(f);
    }
    const double tk = z[Tau(k_)];
    double ft = 0.0;
    for (int i = 1; i < k_; ++i) {
      const double r = z[Tau(i)] - timing_.normalized[i] * tk;
      ft += d_.ds() * r * r;
    }
    f = scale_ * (beta_ * d_.t_ref() * d_.t_ref() * ft + gamma_ * d_.t_ref() * tk);
    return std::isfinite(f);
  }

  bool Gradient(ConstVec z, Vec g) override {
    g.setZero();
    if (!temporal_) {
      for (int i = 1; i <= k_; ++i) {
        const double sg = Sigma(z, i);
        const double d = -2.0 * d_.ds() / (sg * sg);
        const int a = d_.VarOfNode(i - 1), b = d_.VarOfNode(i);
        if (a >= 0) g[a] += d;
        if (b >= 0) g[b] += d;
      }
      return true;
    }
    const double tk = z[Tau(k_)];
    const double w = scale_ * beta_ * d_.t_ref() * d_.t_ref();
    double gk = scale_ * gamma_ * d_.t_ref();
    for (int i = 1; i < k_; ++i) {
      const double c = timing_.normalized[i];
      const double r = z[Tau(i)] - c * tk;
      g[Tau(i)] += 2.0 * w * d_.ds() * r;
      gk += -2.0 * w * d_.ds() * r * c;
    }
    g[Tau(k_)] += gk;
    return true;
  }

  bool Constraints(ConstVec z, Vec g) override {
    int r = 0;
    if (temporal_) {
      for (int i = 1; i <= k_; ++i, ++r) {
        const double prev = i > 1 ? z[Tau(i - 1)] : 0.0;
        g[r] = z[Tau(i)] - prev - 2.0 * d_.ds() / Sigma(z, i);
      }
    }
    for (const auto& row : d_.rows()) {
      const double vp = row.prev >= 0 ? z[row.prev] : 0.0, vn = row.next >= 0 ? z[row.next] : 0.0;
      g[r++] = row.c_prev * vp * vp + row.c_next * vn * vn;
    }
    return true;
  }

  void JacobianStructure(std::vector<int>& rows, std::vector<int>& cols) const override {
    rows = jac_rows_;
    cols = jac_cols_;
  }

  bool JacobianValues(ConstVec z, Vec v) override {
    int e = 0;
    if (temporal_) {
      for (int i = 1; i <= k_; ++i) {
        const double sg = Sigma(z, i);
        const double d = 2.0 * d_.ds() / (sg * sg);  // -d(segment time)/dv
        v[e++] = 1.0;
        if (i > 1) v[e++] = -1.0;
        if (d_.VarOfNode(i - 1) >= 0) v[e++] = d;
        if (d_.VarOfNode(i) >= 0) v[e++] = d;
      }
    }
    for (const auto& row : d_.rows()) {
      if (row.prev >= 0) v[e++] = 2.0 * row.c_prev * z[row.prev];
      if (row.next >= 0) v[e++] = 2.0 * row.c_next * z[row.next];
    }
    return true;
  }

  bool HasHessian() const override { return true; }
  void HessianStructure(std::vector<int>& rows, std::vector<int>& cols) const override {
    rows = hess_rows_;
    cols = hess_cols_;
  }

  bool HessianValues(ConstVec z, double obj_factor, ConstVec lambda, Vec v) override {
    v.setZero();
    // v-v part: tridiagonal, (0,0) at 0; (j, j-1) at 2j - 1 and (j, j) at 2j.
    // Segment time 2h / sigma has every second derivative 4h / sigma^3.
    for (int i = 1; i <= k_; ++i) {
      const double sg = Sigma(z, i);
      const double second = 4.0 * d_.ds() / (sg * sg * sg);
      const double f = temporal_ ? -lambda[i - 1] : obj_factor;
      const int a = d_.VarOfNode(i - 1), b = d_.VarOfNode(i);
      if (a >= 0) v[Diag(a)] += f * second;
      if (b >= 0) v[Diag(b)] += f * second;
      if (a >= 0 && b >= 0) v[Diag(b) - 1] += f * second;
    }
    const int offset = temporal_ ? k_ : 0;
    for (size_t r = 0; r < d_.rows().size(); ++r) {
      const auto& row = d_.rows()[r];
      const double l = lambda[offset + r];
      if (row.prev >= 0) v[Diag(row.prev)] += 2.0 * l * row.c_prev;
      if (row.next >= 0) v[Diag(row.next)] += 2.0 * l * row.c_next;
    }
    if (temporal_) {
      const double w = obj_factor * scale_ * beta_ * d_.t_ref() * d_.t_ref() * d_.ds();
      double kk = 0.0;
      for (int i = 1; i < k_; ++i) {
        const double c = timing_.normalized[i];
        v[tau_diag_[i]] += 2.0 * w;
        v[tau_last_[i]] += -2.0 * w * c;
        kk += 2.0 * w * c * c;
      }
      v[tau_diag_[k_]] += kk;
    }
    return true;
  }

 private:
  int Diag(int j) const { return j == 0 ? 0 : 2 * j; }

  void BuildStructures() {
    if (temporal_) {
      for (int i = 1; i <= k_; ++i) {
        const int r = i - 1;
        jac_rows_.push_back(r);
        jac_cols_.push_back(Tau(i));
        if (i > 1) {
          jac_rows_.push_back(r);
          jac_cols_.push_back(Tau(i - 1));
        }
        if (d_.VarOfNode(i - 1) >= 0) {
          jac_rows_.push_back(r);
          jac_cols_.push_back(d_.VarOfNode(i - 1));
        }
        if (d_.VarOfNode(i) >= 0) {
          jac_rows_.push_back(r);
          jac_cols_.push_back(d_.VarOfNode(i));
        }
      }
    }
    int r = temporal_ ? k_ : 0;
    for (const auto& row : d_.rows()) {
      if (row.prev >= 0) {
        jac_rows_.push_back(r);
        jac_cols_.push_back(row.prev);
      }
      if (row.next >= 0) {
        jac_rows_.push_back(r);
        jac_cols_.push_back(row.next);
      }
      ++r;
    }
    for (int j = 0; j < nv_; ++j) {
      if (j > 0) {
        hess_rows_.push_back(j);
        hess_cols_.push_back(j - 1);
      }
      hess_rows_.push_back(j);
      hess_cols_.push_back(j);
    }
    if (temporal_) {
      tau_diag_.assign(k_ + 1, -1);
      tau_last_.assign(k_ + 1, -1);
      for (int i = 1; i <= k_; ++i) {
        tau_diag_[i] = static_cast<int>(hess_rows_.size());
        hess_rows_.push_back(Tau(i));
        hess_cols_.push_back(Tau(i));
      }
      for (int i = 1; i < k_; ++i) {
        tau_last_[i] = static_cast<int>(hess_rows_.size());
        hess_rows_.push_back(Tau(k_));
        hess_cols_.push_back(Tau(i));
      }
    }
  }

  const PiecewiseRows& d_;
  const SketchTiming& timing_;
  const Eigen::VectorXd& initial_y_;
  int k_, nv_, nt_ = 0;
  bool temporal_;
  double beta_, gamma_, scale_ = 1.0;
  std::vector<int> jac_rows_, jac_cols_, hess_rows_, hess_cols_;
  std::vector<int> tau_diag_, tau_last_;
};

}  // namespace

Expected<TimingRound> SolveIpoptRound(const PiecewiseRows& rows, Reachability& reach, const SketchTiming& timing,
                                      const RoundSettings& settings, TimingWarmStart& warm,
                                      const ProgressCallback& progress, const StopToken& stop) {
  const int k = rows.segments();
  const bool temporal = settings.beta > 0.0;
  Eigen::VectorXd initial_y;
  if (!warm.valid) initial_y = temporal ? SketchTimingGuess(rows, reach, timing) : reach.TimeOptimal();
  TimingNlp nlp(rows, timing, initial_y, settings.beta, settings.gamma);
  NlpOptions o;
  o.max_iterations = settings.max_iterations;
  o.tolerance = 1e-9;
  o.acceptable_tolerance = 1e-6;
  o.constraint_tolerance = 1e-7;
  NlpPoint start;
  const NlpPoint* start_ptr = nullptr;
  if (warm.valid) {
    // Warm start: previous speeds (and times when both are temporal), duals padded for new rows.
    const int n = nlp.num_variables(), m = nlp.num_constraints();
    const int ny = k - 1;
    start.x = Eigen::VectorXd::Zero(n);
    start.x.head(ny) = warm.point.x.head(ny);
    if (nlp.temporal()) {
      if (warm.ipopt_temporal) {
        start.x.tail(n - ny) = warm.point.x.tail(n - ny);
      } else {
        nlp.FillTimes(start.x);
      }
    }
    if (warm.ipopt_temporal == nlp.temporal() && warm.point.has_duals()) {
      start.z_lower = warm.point.z_lower;
      start.z_upper = warm.point.z_upper;
      start.lambda = Eigen::VectorXd::Zero(m);
      const int old_m = static_cast<int>(warm.point.lambda.size());
      start.lambda.head(std::min(old_m, m)) = warm.point.lambda.head(std::min(old_m, m));
      o.warm_start = true;
      o.mu_init = 1e-6;
    }
    start_ptr = &start;
  }
  const NlpResult solved = SolveNlp(nlp, o, start_ptr, SolveStage::kTiming, progress, stop);
  if (solved.status == NlpStatus::kCancelled) return Status(StatusCode::kCancelled, "solve cancelled");
  if (solved.status == NlpStatus::kInfeasible) {
    return Status(StatusCode::kInfeasible, "no time scaling satisfies the limits along this path");
  }
  if (solved.status == NlpStatus::kNumericalFailure || !solved.point.x.allFinite()) {
    warm.valid = false;
    return Status(StatusCode::kNotConverged, "time scaling failed (" + std::string(NlpStatusName(solved.status)) +
                                                 (solved.message.empty() ? "" : ": " + solved.message) + ")");
  }
  warm.point = solved.point;
  warm.valid = true;
  warm.ipopt_temporal = nlp.temporal();
  TimingRound round;
  // Nodes in y units, at rest at both ends.
  round.y = solved.point.x.head(k - 1).cwiseMax(0.0).cwiseAbs2();
  round.iterations = solved.iterations;
  round.status = solved.status == NlpStatus::kIterationLimit ? TimingStatus::kNotConverged : TimingStatus::kConverged;
  round.detail = StrFormat("ipopt: %d variables, %d rows, %d iterations, %.2f ms, %s", nlp.num_variables(),
                           nlp.num_constraints(), solved.iterations, solved.solve_ms, NlpStatusName(solved.status));
  return round;
}

}  // namespace sketchmimic
