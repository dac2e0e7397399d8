#include "timing/time_optimizer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>

#include "core/guard.hpp"
#include "robot/dynamics.hpp"
#include "timing/barrier_solver.hpp"

namespace sketchmimic {

namespace {

double Ms(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - since).count();
}

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

int DefaultTimingSegments(double sketch_duration, int num_control_points) {
  // Fine enough that the time-optimal duration is within ~0.5% of the
  // continuous optimum (measured against TOPP-RA on a 2000-point grid).
  const double by_time = 40.0 * sketch_duration;
  const double by_path = 12.0 * num_control_points;
  return static_cast<int>(std::clamp(std::max(by_time, by_path), 100.0, 1000.0));
}

double RelativeTemporalError(const TimeScaling& scaling, const std::vector<double>& normalized) {
  const int m = static_cast<int>(normalized.size());
  if (m < 2 || scaling.empty()) return 0.0;
  const double tf = scaling.duration();
  double sum = 0.0;
  for (int i = 0; i < m; ++i) {
    const double s = static_cast<double>(i) / (m - 1);
    const double r = scaling.TimeAt(s) - normalized[i] * tf;
    sum += (i == 0 || i == m - 1 ? 0.5 : 1.0) * r * r;
  }
  return sum / (m - 1);
}

// ---------------------------------------------------------------------------

// The least time any feasible profile needs: the time-optimal profile y (in
// units of t_ref^2) gives it. Refuses paths the limits make absurdly slow.
Status CheckMinimumDuration(const Eigen::VectorXd& y, double t_ref, int k, double max_duration) {
  std::vector<double> x(k + 1, 0.0);
  for (int i = 1; i < k; ++i) x[i] = std::max(0.0, y[i - 1]) / (t_ref * t_ref);
  const double fastest = TimeScaling(x).duration();
  if (std::isfinite(fastest) && fastest <= max_duration) return Status::Ok();
  char buffer[240];
  if (!std::isfinite(fastest)) {
    // Two neighbouring nodes where not even the slowest motion is allowed.
    int stuck = 1;
    while (stuck < k - 1 && !(x[stuck] <= 0.0 && x[stuck + 1] <= 0.0)) ++stuck;
    std::snprintf(buffer, sizeof(buffer),
                  "no feasible timing exists for this path: near s = %.3f the limits allow no motion at all "
                  "(typically a joint whose torque limit cannot hold the arm there against gravity)",
                  static_cast<double>(stuck) / k);
    return Status(StatusCode::kInfeasible, buffer);
  }
  std::snprintf(buffer, sizeof(buffer),
                "the limits are too tight for this path: even the fastest feasible timing takes %.4g s (%.3g h), "
                "more than the %.4g s allowed (the max duration setting; sketchmimic solve --max-duration)",
                fastest, fastest / 3600.0, max_duration);
  return Status(StatusCode::kInfeasible, buffer);
}

class TimingSolver::Impl {
 public:
  // Path data at one constraint point (segment 1..K, position lambda in it).
  struct Point {
    int segment = 1;
    double lambda = 0.0;
    Eigen::VectorXd dq, ddq, a, b, c;
  };
  // A linear row: c_prev y_prev + c_next y_next in [lower, upper] (scaled);
  // variable indices are -1 for a node fixed at rest.
  using Row = BarrierRow;

  std::shared_ptr<const RobotModel> model;
  JointPath path;
  SketchTiming timing;
  TimingOptions options;
  int k = 0;
  double h = 0.0;       // ds
  double t_ref = 1.0;   // time scale: y = x t_ref^2, tau = t / t_ref
  bool torque = false;
  std::vector<Point> points;
  std::vector<double> node_upper;      // bound on y at nodes 0..K (velocity limits)
  std::vector<Row> rows;
  std::map<std::pair<int, long>, bool> point_keys;  // (segment, lambda * 1e9) present
  NlpPoint last;
  bool have_last = false;
  bool last_temporal = false;
  double last_tf = 0.0;

  int VarOfNode(int node) const { return (node >= 1 && node <= k - 1) ? node - 1 : -1; }

  Status AddPoint(int segment, double lambda, RobotData& data) {
    const long key = std::lround(lambda * 1e9);
    if (point_keys.count({segment, key})) return Status::Ok();
    point_keys[{segment, key}] = true;
    Point p;
    p.segment = segment;
    p.lambda = lambda;
    const double s = (segment - 1 + lambda) * h;
    Eigen::VectorXd q;
    path.Evaluate(s, &q, &p.dq, &p.ddq);
    const int n = model->nq();
    p.a.setZero(n);
    p.b.setZero(n);
    p.c.setZero(n);
    if (torque) SM_RETURN_IF_ERROR(PathDynamics(*model, data, q, p.dq, p.ddq, p.a, p.b, p.c));
    points.push_back(std::move(p));
    return BuildRows(points.back());
  }

  // Velocity bound on x at parameter s (inf when the path does not move).
  double VelocityBoundX(const Eigen::VectorXd& dq) const {
    double bound = kInf;
    for (int j = 0; j < model->nq(); ++j) {
      const double d = std::abs(dq[j]);
      if (d > 1e-12) bound = std::min(bound, std::pow(model->limits[j].velocity / d, 2));
    }
    return bound;
  }

  // A velocity-only row at (segment, lambda): x(s) <= v^2 / q'(s)^2.
  void AddVelocityRow(int segment, double lambda) {
    Eigen::VectorXd q, dq;
    path.Evaluate((segment - 1 + lambda) * h, &q, &dq);
    const double bound = VelocityBoundX(dq);
    if (!std::isfinite(bound)) return;
    const int prev = VarOfNode(segment - 1), next = VarOfNode(segment);
    const double yb = bound * t_ref * t_ref;
    Row row{prev, next, prev >= 0 ? (1.0 - lambda) / yb : 0.0, next >= 0 ? lambda / yb : 0.0, -kInf, 1.0};
    const double up_prev = prev >= 0 ? node_upper[segment - 1] : 0.0, up_next = next >= 0 ? node_upper[segment] : 0.0;
    if (row.c_prev * up_prev + row.c_next * up_next <= 1.0) return;  // implied by the node bounds
    rows.push_back(row);
  }

  Status BuildRows(const Point& p) {
    const int n = model->nq();
    const int i = p.segment;
    const double lam = p.lambda;
    const double inv_t2 = 1.0 / (t_ref * t_ref);
    const int prev = VarOfNode(i - 1), next = VarOfNode(i);
    const double up_prev = prev >= 0 ? node_upper[i - 1] : 0.0;
    const double up_next = next >= 0 ? node_upper[i] : 0.0;
    const double s = (i - 1 + lam) * h;
    const auto add = [&](double cp, double cn, double lower, double upper, const char* what, int joint) -> Status {
      if (prev < 0) cp = 0.0;
      if (next < 0) cn = 0.0;
      if (lower > 0.0 || upper < 0.0) {
        // Violated even at rest: the robot cannot hold this path point.
        char buffer[256];
        std::snprintf(buffer, sizeof(buffer),
                      "joint '%s' cannot hold the path at s = %.3f against gravity: the %s needed at rest exceeds its limit",
                      model->DofName(joint).c_str(), s, what);
        return Status(StatusCode::kInfeasible, buffer);
      }
      // Redundant on the box [0, up_prev] x [0, up_next]?
      const double hi = std::max(0.0, cp) * up_prev + std::max(0.0, cn) * up_next;
      const double lo = std::min(0.0, cp) * up_prev + std::min(0.0, cn) * up_next;
      const bool finite_box = std::isfinite(hi) && std::isfinite(lo);
      if (cp == 0.0 && cn == 0.0) return Status::Ok();
      if (finite_box && hi <= upper && lo >= lower) return Status::Ok();
      rows.push_back(Row{prev, next, cp, cn, lower, upper});
      return Status::Ok();
    };
    for (int j = 0; j < n; ++j) {
      const DofLimits& l = model->limits[j];
      const double a_prev = (p.ddq[j] * (1.0 - lam) - p.dq[j] / (2.0 * h)) * inv_t2 / l.acceleration;
      const double a_next = (p.ddq[j] * lam + p.dq[j] / (2.0 * h)) * inv_t2 / l.acceleration;
      SM_RETURN_IF_ERROR(add(a_prev, a_next, -1.0, 1.0, "acceleration", j));
      if (torque) {
        const double e = l.effort;
        const double t_prev = (p.b[j] * (1.0 - lam) - p.a[j] / (2.0 * h)) * inv_t2 / e;
        const double t_next = (p.b[j] * lam + p.a[j] / (2.0 * h)) * inv_t2 / e;
        SM_RETURN_IF_ERROR(add(t_prev, t_next, (-e - p.c[j]) / e, (e - p.c[j]) / e, "torque", j));
      }
    }
    if (lam > 0.0 && lam < 1.0) {
      const double bound = VelocityBoundX(p.dq);
      if (std::isfinite(bound)) {
        const double yb = bound * t_ref * t_ref;
        add((1.0 - lam) / yb, lam / yb, -kInf, 1.0, "velocity", 0).ok();
      }
    }
    return Status::Ok();
  }

  Status Setup() {
    RobotData data(*model);
    h = 1.0 / k;
    node_upper.assign(k + 1, kInf);
    std::vector<Eigen::VectorXd> dq_nodes(k + 1);
    for (int i = 0; i <= k; ++i) {
      Eigen::VectorXd q;
      path.Evaluate(i * h, &q, &dq_nodes[i]);
    }
    // Time scale: the sketch's duration, else the time at the velocity limits.
    if (timing.duration > 0.0) {
      t_ref = timing.duration;
    } else {
      double t = 0.0;
      for (int i = 1; i <= k; ++i) {
        const double ub = std::min(VelocityBoundX(dq_nodes[i - 1]), VelocityBoundX(dq_nodes[i]));
        if (std::isfinite(ub)) t += h / std::sqrt(ub);
      }
      t_ref = std::max(t, 1e-3);
    }
    for (int i = 1; i < k; ++i) node_upper[i] = VelocityBoundX(dq_nodes[i]) * t_ref * t_ref;
    // Every limit at both ends and the middle of each segment, and the
    // velocity limit (cheap: no dynamics) at the quarter points too, so that
    // the dense check rarely has to add points and re-solve.
    for (int i = 1; i <= k; ++i) {
      for (double lambda : {0.0, 0.5, 1.0}) SM_RETURN_IF_ERROR(AddPoint(i, lambda, data));
      for (double lambda : {0.25, 0.75}) AddVelocityRow(i, lambda);
    }
    return Status::Ok();
  }

  // ---- Reachability (TOPP-RA style) on the current rows ----
  // Rows of each segment (built on demand after rows change).
  std::vector<std::vector<int>> segment_rows;
  std::vector<double> controllable;  // largest y_i from which rest at s = 1 is reachable
  size_t rows_indexed = 0;

  void IndexRows() {
    if (rows_indexed == rows.size() && !segment_rows.empty()) return;
    segment_rows.assign(k + 1, {});
    for (int r = 0; r < static_cast<int>(rows.size()); ++r) {
      // A row couples y_prev (node i - 1) and y_next (node i) of segment i.
      const Row& row = rows[r];
      const int segment = row.next >= 0 ? row.next + 1 : (row.prev >= 0 ? row.prev + 2 : -1);
      if (segment >= 1) segment_rows[segment].push_back(r);
    }
    rows_indexed = rows.size();
  }

  // Interval of y at node i (segment i's far end) given y_prev at node i - 1,
  // from segment i's rows and the box [0, cap]; empty if lo > hi.
  std::pair<double, double> NextInterval(int segment, double y_prev, double cap) const {
    double lo = 0.0, hi = cap;
    for (int r : segment_rows[segment]) {
      const Row& row = rows[r];
      const double base = row.prev >= 0 ? row.c_prev * y_prev : 0.0;
      if (row.next < 0 || row.c_next == 0.0) {
        if (base < row.lower - 1e-12 || base > row.upper + 1e-12) return {1.0, 0.0};
        continue;
      }
      double a = (row.lower - base) / row.c_next, b = (row.upper - base) / row.c_next;
      if (row.c_next < 0.0) std::swap(a, b);
      lo = std::max(lo, a);
      hi = std::min(hi, b);
    }
    return {lo, hi};
  }

  // Backward pass: controllable[i] = max y_i such that some y_{i+1} in
  // [0, controllable[i+1]] satisfies segment i+1 (a convex condition in y_i,
  // true at y_i = 0, so bisection finds its end).
  void ComputeControllable() {
    IndexRows();
    controllable.assign(k + 1, 0.0);
    for (int i = k - 1; i >= 1; --i) {
      const double next_cap = i + 1 == k ? 0.0 : controllable[i + 1];
      const auto feasible = [&](double y) {
        const auto [lo, hi] = NextInterval(i + 1, y, next_cap);
        return lo <= hi + 1e-12 * std::max(1.0, hi);
      };
      double hi = node_upper[i];
      if (!std::isfinite(hi)) {
        hi = 1.0;
        while (feasible(hi) && hi < 1e12) hi *= 4.0;
      }
      if (feasible(hi)) {
        controllable[i] = hi;
        continue;
      }
      double lo = 0.0;
      for (int it = 0; it < 60 && hi - lo > 1e-13 * hi; ++it) {
        const double mid = 0.5 * (lo + hi);
        (feasible(mid) ? lo : hi) = mid;
      }
      controllable[i] = lo;
    }
  }

  // Forward pass: each y_i as close to guess_i as the previous node allows,
  // staying controllable. With guess = +inf this is the time-optimal profile
  // of the discretized problem (the pointwise largest feasible one).
  Eigen::VectorXd ForwardPass(const Eigen::VectorXd& guess) {
    ComputeControllable();
    Eigen::VectorXd y(k - 1);
    double prev = 0.0;
    for (int i = 1; i < k; ++i) {
      auto [lo, hi] = NextInterval(i, prev, controllable[i]);
      if (lo > hi) lo = hi;  // numerical slack; hi is the safe side
      const double v = std::clamp(guess[i - 1], std::max(lo, 0.0), std::max(hi, 0.0));
      y[i - 1] = v;
      prev = v;
    }
    return y;
  }

  // The paper's initial guess (the sketch's own speed, sd_i = 1 / t_x'(s_i)),
  // slowed uniformly if the robot cannot keep the sketch's tempo, then pulled
  // into the feasible set by the forward pass.
  Eigen::VectorXd SketchGuess() {
    const Eigen::VectorXd fastest = ForwardPass(Eigen::VectorXd::Constant(k - 1, kInf));
    double tau_fastest = 0.0;
    for (int i = 1; i <= k; ++i) {
      const double a = i > 1 ? fastest[i - 2] : 0.0, b = i < k ? fastest[i - 1] : 0.0;
      tau_fastest += 2.0 * h / (std::sqrt(a) + std::sqrt(b));
    }
    Eigen::VectorXd guess(k - 1);
    for (int i = 1; i < k; ++i) {
      double sd = 1.0 / t_ref;
      if (!timing.initial_speed.empty()) sd = timing.initial_speed[i];
      double yi = sd * sd * t_ref * t_ref;
      if (!(yi > 0.0) || !std::isfinite(yi)) yi = 1.0;
      guess[i - 1] = yi;
    }
    // The sketch takes tau = 1 (t_ref units); a robot slower than that keeps the relative timing.
    if (std::isfinite(tau_fastest) && tau_fastest > 1.0) guess /= tau_fastest * tau_fastest;
    return ForwardPass(guess);
  }

  Eigen::VectorXd initial_y;  // set before each cold solve
  Eigen::VectorXd last_barrier_z;  // multipliers of the last barrier solve
  size_t last_barrier_rows = 0;
};

namespace {

// The NLP for fixed weights over the solver's current constraint rows, in
// the paper's variables: scaled path speeds v_i = sd_i t_ref (v = sqrt(y)),
// i = 1..K-1, and with beta > 0 the scaled node times tau_i = t_i / t_ref,
// i = 1..K. Segment times are 2h / (v_{i-1} + v_i), smooth down to rest;
// the limit rows, linear in y = v^2, are quadratic in v.
class TimingNlp : public NlpProblem {
 public:
  TimingNlp(const TimingSolver::Impl& d, double beta, double gamma)
      : d_(d), k_(d.k), nv_(d.k - 1), temporal_(beta > 0.0 && !d.timing.normalized.empty()),
        beta_(beta), gamma_(gamma) {
    nt_ = temporal_ ? k_ : 0;
    scale_ = temporal_ ? 1.0 / (gamma_ * d_.t_ref + beta_ * d_.t_ref * d_.t_ref) : 1.0;
    BuildStructures();
  }

  bool temporal() const { return temporal_; }
  int num_variables() const override { return nv_ + nt_; }
  int num_constraints() const override { return (temporal_ ? k_ : 0) + static_cast<int>(d_.rows.size()); }
  int Tau(int node) const { return nv_ + node - 1; }  // tau_node for node 1..K

  void Bounds(Vec xl, Vec xu, Vec gl, Vec gu) const override {
    for (int i = 0; i < nv_; ++i) {
      xl[i] = 0.0;
      xu[i] = std::sqrt(d_.node_upper[i + 1]);
    }
    for (int i = 0; i < nt_; ++i) {
      xl[nv_ + i] = 0.0;
      xu[nv_ + i] = kInf;
    }
    int r = 0;
    if (temporal_) {
      for (; r < k_; ++r) gl[r] = gu[r] = 0.0;
    }
    for (const auto& row : d_.rows) {
      gl[r] = row.lower;
      gu[r] = row.upper;
      ++r;
    }
  }

  void InitialPoint(Vec z) const override {
    z.head(nv_) = d_.initial_y.cwiseMax(0.0).cwiseSqrt();
    if (temporal_) FillTimes(z);
  }

  // Node times consistent with the speeds in z.
  void FillTimes(Vec z) const {
    double tau = 0.0;
    for (int i = 1; i <= k_; ++i) {
      tau += 2.0 * d_.h / Sigma(z, i);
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
      for (int i = 1; i <= k_; ++i) t += 2.0 * d_.h / Sigma(z, i);
      f = t;
      return std::isfinite(f);
    }
    const double tk = z[Tau(k_)];
    double ft = 0.0;
    for (int i = 1; i < k_; ++i) {
      const double r = z[Tau(i)] - d_.timing.normalized[i] * tk;
      ft += d_.h * r * r;
    }
    f = scale_ * (beta_ * d_.t_ref * d_.t_ref * ft + gamma_ * d_.t_ref * tk);
    return std::isfinite(f);
  }

  bool Gradient(ConstVec z, Vec g) override {
    g.setZero();
    if (!temporal_) {
      for (int i = 1; i <= k_; ++i) {
        const double sg = Sigma(z, i);
        const double d = -2.0 * d_.h / (sg * sg);
        const int a = d_.VarOfNode(i - 1), b = d_.VarOfNode(i);
        if (a >= 0) g[a] += d;
        if (b >= 0) g[b] += d;
      }
      return true;
    }
    const double tk = z[Tau(k_)];
    const double w = scale_ * beta_ * d_.t_ref * d_.t_ref;
    double gk = scale_ * gamma_ * d_.t_ref;
    for (int i = 1; i < k_; ++i) {
      const double c = d_.timing.normalized[i];
      const double r = z[Tau(i)] - c * tk;
      g[Tau(i)] += 2.0 * w * d_.h * r;
      gk += -2.0 * w * d_.h * r * c;
    }
    g[Tau(k_)] += gk;
    return true;
  }

  bool Constraints(ConstVec z, Vec g) override {
    int r = 0;
    if (temporal_) {
      for (int i = 1; i <= k_; ++i, ++r) {
        const double prev = i > 1 ? z[Tau(i - 1)] : 0.0;
        g[r] = z[Tau(i)] - prev - 2.0 * d_.h / Sigma(z, i);
      }
    }
    for (const auto& row : d_.rows) {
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
        const double d = 2.0 * d_.h / (sg * sg);  // -d(segment time)/dv
        v[e++] = 1.0;
        if (i > 1) v[e++] = -1.0;
        if (d_.VarOfNode(i - 1) >= 0) v[e++] = d;
        if (d_.VarOfNode(i) >= 0) v[e++] = d;
      }
    }
    for (const auto& row : d_.rows) {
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
      const double second = 4.0 * d_.h / (sg * sg * sg);
      const double f = temporal_ ? -lambda[i - 1] : obj_factor;
      const int a = d_.VarOfNode(i - 1), b = d_.VarOfNode(i);
      if (a >= 0) v[Diag(a)] += f * second;
      if (b >= 0) v[Diag(b)] += f * second;
      if (a >= 0 && b >= 0) v[Diag(b) - 1] += f * second;
    }
    const int offset = temporal_ ? k_ : 0;
    for (size_t r = 0; r < d_.rows.size(); ++r) {
      const auto& row = d_.rows[r];
      const double l = lambda[offset + r];
      if (row.prev >= 0) v[Diag(row.prev)] += 2.0 * l * row.c_prev;
      if (row.next >= 0) v[Diag(row.next)] += 2.0 * l * row.c_next;
    }
    if (temporal_) {
      const double w = obj_factor * scale_ * beta_ * d_.t_ref * d_.t_ref * d_.h;
      double kk = 0.0;
      for (int i = 1; i < k_; ++i) {
        const double c = d_.timing.normalized[i];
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
    for (const auto& row : d_.rows) {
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

  const TimingSolver::Impl& d_;
  int k_, nv_, nt_ = 0;
  bool temporal_;
  double beta_, gamma_, scale_ = 1.0;
  std::vector<int> jac_rows_, jac_cols_, hess_rows_, hess_cols_;
  std::vector<int> tau_diag_, tau_last_;
};

}  // namespace

TimingSolver::TimingSolver(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
TimingSolver::~TimingSolver() = default;
int TimingSolver::segments() const { return impl_->k; }
const JointPath& TimingSolver::path() const { return impl_->path; }
void TimingSolver::ResetWarmStart() { impl_->have_last = false; }

Expected<std::unique_ptr<TimingSolver>> TimingSolver::Create(std::shared_ptr<const RobotModel> model, JointPath path,
                                                             SketchTiming sketch_timing, const TimingOptions& options) {
  return GuardApi("preparing the time scaling", [&]() -> Expected<std::unique_ptr<TimingSolver>> {
    if (!model) return InvalidInput("no robot model");
    if (model->nq() == 0) return InvalidInput("robot '" + model->name + "' has no movable joints");
    if (!model->has_acceleration_limits) {
      return InvalidInput("robot '" + model->name + "' has no acceleration limits: write " +
                          (model->source_path.empty() ? std::string("NAME") : model->source_path) +
                          " 's sidecar NAME.limits.json or pass --limits");
    }
    if (path.nq() != model->nq()) {
      return InvalidInput("path has " + std::to_string(path.nq()) + " joints, robot has " + std::to_string(model->nq()));
    }
    if (!path.control_points.allFinite()) return InvalidInput("path control points are not finite");
    if (options.segments < 0 || options.segments > kMaxTimingSegments) {
      return InvalidInput("time segments must be 0 (automatic) or 2.." + std::to_string(kMaxTimingSegments) + ", got " +
                          std::to_string(options.segments));
    }
    if (!(options.max_duration > 0.0)) return InvalidInput("max duration must be > 0 s");
    if (options.max_iterations < 1) return InvalidInput("max_iterations must be >= 1");
    if (options.max_refinements < 0) return InvalidInput("max_refinements must be >= 0");
    if (!(options.check_rate_hz >= 1.0 && options.check_rate_hz <= 1e5)) {
      return InvalidInput("the dense check rate must be in [1, 100000] Hz");
    }
    if (!(options.feasibility_tolerance >= 0.0 && options.feasibility_tolerance < 1.0)) {
      return InvalidInput("the feasibility tolerance must be in [0, 1)");
    }
    auto impl = std::make_unique<Impl>();
    impl->model = model;
    impl->path = std::move(path);
    impl->options = options;
    impl->torque = options.torque_limits && model->has_inertials;
    impl->k = options.segments > 0 ? options.segments
                                   : DefaultTimingSegments(sketch_timing.duration, impl->path.basis.num_control_points());
    if (impl->k < 2) return InvalidInput("time scaling needs at least 2 segments");
    if (!sketch_timing.normalized.empty() && static_cast<int>(sketch_timing.normalized.size()) != impl->k + 1) {
      return Internal("sketch timing has " + std::to_string(sketch_timing.normalized.size()) + " nodes, expected " +
                      std::to_string(impl->k + 1));
    }
    impl->timing = std::move(sketch_timing);
    SM_RETURN_IF_ERROR(impl->Setup());
    return std::unique_ptr<TimingSolver>(new TimingSolver(std::move(impl)));
  });
}

Expected<TimingResult> TimingSolver::Solve(double beta, double gamma, const ProgressCallback& progress,
                                           const StopToken& stop) {
  return GuardApi("time scaling", [&]() -> Expected<TimingResult> {
    Impl& d = *impl_;
    if (!std::isfinite(beta) || beta < 0.0) return InvalidInput("beta must be a finite number >= 0");
    if (!std::isfinite(gamma) || gamma < 0.0) return InvalidInput("gamma must be a finite number >= 0");
    if (beta == 0.0 && gamma == 0.0) return InvalidInput("beta and gamma cannot both be 0 (nothing to optimize)");
    if (beta > 0.0 && d.timing.normalized.empty()) {
      return InvalidInput("beta > 0 needs a sketch to mimic the timing of");
    }
    if (beta == 0.0) gamma = 1.0;  // pure time-optimal: the weight only scales the objective
    const auto t0 = std::chrono::steady_clock::now();
    TimingResult result;
    RobotData data(*d.model);
    const double feasibility_tol = d.options.feasibility_tolerance;
    const bool temporal = beta > 0.0;
    const bool use_ipopt = temporal || d.options.time_optimal_solver == TimeOptimalSolver::kIpopt;
    for (int round = 0;; ++round) {
      if (!use_ipopt) {
        // beta = 0: the time-optimal profile of the discretized problem, exactly.
        if (stop.stop_requested()) return Status(StatusCode::kCancelled, "solve cancelled");
        const Eigen::VectorXd y = d.ForwardPass(Eigen::VectorXd::Constant(d.k - 1, kInf));
        SM_RETURN_IF_ERROR(CheckMinimumDuration(y, d.t_ref, d.k, d.options.max_duration));
        if (progress) progress(ProgressReport{SolveStage::kTiming, round, 0.0, 0.0});
        ++result.solves;
        result.solver_status = "reachability";
        std::vector<double> x(d.k + 1, 0.0);
        for (int i = 1; i < d.k; ++i) x[i] = std::max(0.0, y[i - 1]) / (d.t_ref * d.t_ref);
        result.scaling = TimeScaling(std::move(x));
        d.last.x = y.cwiseMax(0.0).cwiseSqrt();
        d.last.z_lower.resize(0);
        d.have_last = true;
        d.last_temporal = false;
      } else if (temporal && d.options.temporal_solver == TemporalSolver::kBarrier) {
        // beta > 0: the banded barrier Newton method from a strictly feasible start.
        Eigen::VectorXd start_y = d.have_last ? Eigen::VectorXd(d.last.x.cwiseAbs2()) : d.SketchGuess();
        BarrierProblem bp;
        bp.k = d.k;
        bp.h = d.h;
        const double scale = 1.0 / (gamma * d.t_ref + beta * d.t_ref * d.t_ref);
        bp.beta = scale * beta * d.t_ref * d.t_ref;
        bp.gamma = scale * gamma * d.t_ref;
        bp.c = d.timing.normalized;
        // Every feasible profile lies below the time-optimal one y* (the
        // pointwise largest), so the box [0, y*] bounds the variables and rows
        // that cannot bind anywhere in it are dropped: most of them.
        const Eigen::VectorXd fastest = d.ForwardPass(Eigen::VectorXd::Constant(d.k - 1, kInf));
        SM_RETURN_IF_ERROR(CheckMinimumDuration(fastest, d.t_ref, d.k, d.options.max_duration));
        bp.upper.resize(d.k - 1);
        for (int i = 0; i < d.k - 1; ++i) bp.upper[i] = std::min(d.node_upper[i + 1], fastest[i] * (1.0 + 1e-6) + 1e-12);
        std::vector<Impl::Row> binding;
        binding.reserve(d.rows.size());
        for (const Impl::Row& row : d.rows) {
          const double up_prev = row.prev >= 0 ? bp.upper[row.prev] : 0.0, up_next = row.next >= 0 ? bp.upper[row.next] : 0.0;
          const double hi = std::max(0.0, row.c_prev) * up_prev + std::max(0.0, row.c_next) * up_next;
          const double lo = std::min(0.0, row.c_prev) * up_prev + std::min(0.0, row.c_next) * up_next;
          if (hi > row.upper || lo < row.lower) binding.push_back(row);
        }
        bp.rows = &binding;
        start_y = start_y.cwiseMin(Eigen::Map<const Eigen::VectorXd>(bp.upper.data(), d.k - 1));
        BarrierOptions bo;
        const bool warm = d.have_last && d.last_barrier_z.size() > 0 && d.last_barrier_rows == binding.size();
        bo.mu_initial = d.have_last ? 1e-6 : 1e-3;
        bo.objective_tolerance = d.options.objective_tolerance;
        // Start strictly inside: rows hold strictly at rest, so shrinking the
        // speeds towards 0 gets there; a warm start shrinks as little as it can.
        // Every node strictly positive but inside its box, however small the box is.
        Eigen::VectorXd y0 = start_y;
        for (int i = 0; i < d.k - 1; ++i) y0[i] = std::max(y0[i], 1e-6 * bp.upper[i]);
        double shrink = warm ? 1e-6 : 0.02;
        BarrierResult br;
        for (int attempt = 0; attempt < 40; ++attempt) {
          br = SolveTemporalBarrier(bp, (1.0 - shrink) * y0, bo, progress, stop, warm ? &d.last_barrier_z : nullptr);
          if (br.started || br.cancelled) break;
          shrink = std::min(0.5, shrink * 10.0);  // start was not strictly feasible
        }
        d.last_barrier_z = br.z;
        d.last_barrier_rows = binding.size();
        if (br.cancelled) return Status(StatusCode::kCancelled, "solve cancelled");
        result.iterations += br.iterations;
        ++result.solves;
        result.solver_status = br.converged ? "barrier" : "barrier_not_converged";
        if (!br.started || !br.y.allFinite()) {
          d.have_last = false;
          return Status(StatusCode::kNotConverged, "time scaling failed (no strictly feasible start found)");
        }
        if (std::getenv("SKETCHMIMIC_DEBUG_TIMING")) {
          std::fprintf(stderr, "timing round %d: barrier %d vars, %zu of %zu rows, %d it, %s\n", round, d.k - 1,
                       binding.size(), d.rows.size(),
                       br.iterations, br.converged ? "converged" : "not converged");
        }
        std::vector<double> x(d.k + 1, 0.0);
        for (int i = 1; i < d.k; ++i) x[i] = std::max(0.0, br.y[i - 1]) / (d.t_ref * d.t_ref);
        result.scaling = TimeScaling(std::move(x));
        d.last.x = br.y.cwiseMax(0.0).cwiseSqrt();
        d.last.z_lower.resize(0);
        d.have_last = true;
        d.last_temporal = true;
      } else {
      if (!d.have_last) d.initial_y = temporal ? d.SketchGuess() : d.ForwardPass(Eigen::VectorXd::Constant(d.k - 1, kInf));
      TimingNlp nlp(d, beta, gamma);
      NlpOptions o;
      o.max_iterations = d.options.max_iterations;
      o.tolerance = 1e-9;
      o.acceptable_tolerance = 1e-6;
      o.constraint_tolerance = 1e-7;
      NlpPoint start;
      const NlpPoint* start_ptr = nullptr;
      if (d.have_last) {
        // Warm start: previous speeds (and times when both are temporal), duals padded for new rows.
        const int n = nlp.num_variables(), m = nlp.num_constraints();
        const int ny = d.k - 1;
        start.x = Eigen::VectorXd::Zero(n);
        start.x.head(ny) = d.last.x.head(ny);
        if (nlp.temporal()) {
          if (d.last_temporal) {
            start.x.tail(n - ny) = d.last.x.tail(n - ny);
          } else {
            nlp.FillTimes(start.x);
          }
        }
        if (d.last_temporal == nlp.temporal() && d.last.has_duals()) {
          start.z_lower = d.last.z_lower;
          start.z_upper = d.last.z_upper;
          start.lambda = Eigen::VectorXd::Zero(m);
          const int old_m = static_cast<int>(d.last.lambda.size());
          start.lambda.head(std::min(old_m, m)) = d.last.lambda.head(std::min(old_m, m));
          o.warm_start = true;
          o.mu_init = 1e-6;
        }
        start_ptr = &start;
      }
      const NlpResult solved = SolveNlp(nlp, o, start_ptr, SolveStage::kTiming, progress, stop);
      if (std::getenv("SKETCHMIMIC_DEBUG_TIMING")) {
        std::fprintf(stderr, "timing round %d: %d vars, %d rows, %d it, %.2f ms, %s\n", round, nlp.num_variables(),
                     nlp.num_constraints(), solved.iterations, solved.solve_ms, NlpStatusName(solved.status));
      }
      result.iterations += solved.iterations;
      ++result.solves;
      result.solver_status = NlpStatusName(solved.status);
      if (solved.status == NlpStatus::kCancelled) return Status(StatusCode::kCancelled, "solve cancelled");
      if (solved.status == NlpStatus::kInfeasible) {
        return Status(StatusCode::kInfeasible, "no time scaling satisfies the limits along this path");
      }
      if (solved.status == NlpStatus::kNumericalFailure || !solved.point.x.allFinite()) {
        d.have_last = false;
        return Status(StatusCode::kNotConverged, "time scaling failed (" + std::string(NlpStatusName(solved.status)) +
                                                     (solved.message.empty() ? "" : ": " + solved.message) + ")");
      }
      d.last = solved.point;
      d.have_last = true;
      d.last_temporal = nlp.temporal();
      // Nodes in x units, at rest at both ends.
      std::vector<double> x(d.k + 1, 0.0);
      for (int i = 1; i < d.k; ++i) x[i] = std::pow(std::max(0.0, solved.point.x[i - 1]), 2) / (d.t_ref * d.t_ref);
      result.scaling = TimeScaling(std::move(x));
      }
      const Trajectory trajectory{d.path, result.scaling};
      const FeasibilityReport report =
          CheckTrajectory(*d.model, trajectory, d.options.check_rate_hz, d.torque, 0.25 * feasibility_tol);
      result.ratios = report.ratios;
      result.feasible = report.Feasible(feasibility_tol);
      if (result.feasible && report.violations.empty()) break;
      if (round >= d.options.max_refinements) break;
      // Add the worst violating state of each segment as a constraint point.
      std::map<int, std::pair<double, double>> worst;  // segment -> (ratio, lambda)
      for (size_t v = 0; v < report.violations.size(); ++v) {
        const PathState& st = report.violations[v];
        const double lambda = std::clamp((st.s - (st.segment - 1) * d.h) / d.h, 0.0, 1.0);
        auto it = worst.find(st.segment);
        if (it == worst.end() || report.violation_ratios[v] > it->second.first) {
          worst[st.segment] = {report.violation_ratios[v], lambda};
        }
      }
      const size_t before = d.points.size();
      for (const auto& [segment, rl] : worst) SM_RETURN_IF_ERROR(d.AddPoint(segment, rl.second, data));
      result.refinements += static_cast<int>(d.points.size() - before);
      if (d.points.size() == before) break;  // nothing new to add
    }
    // Last resort when refinement did not close the gap (rare: a few ppm over
    // a limit after every round): slow the whole profile down uniformly. The
    // relative timing is unchanged; velocities fall with sqrt(f), accelerations
    // and the inertial part of the torques with f.
    for (int slow = 0; d.options.uniform_slowdown && !result.feasible && result.ratios.position_excess <= 1e-9 && slow < 30;
         ++slow) {
      if (stop.stop_requested()) return Status(StatusCode::kCancelled, "solve cancelled");
      const double worst = result.ratios.Max();
      if (!std::isfinite(worst) || worst <= 0.0) break;
      const double f = std::clamp(1.0 / (worst * (1.0 + 0.25 * feasibility_tol)), 0.5, 0.9995);
      std::vector<double> x = result.scaling.x();
      for (double& xi : x) xi *= f;
      result.scaling = TimeScaling(std::move(x));
      result.slowdown *= std::sqrt(f);
      const FeasibilityReport report =
          CheckTrajectory(*d.model, Trajectory{d.path, result.scaling}, d.options.check_rate_hz, d.torque);
      result.ratios = report.ratios;
      result.feasible = report.Feasible(feasibility_tol);
    }
    result.constraints = static_cast<int>(d.rows.size());
    if (!d.timing.normalized.empty()) result.temporal_error = RelativeTemporalError(result.scaling, d.timing.normalized);
    result.solve_ms = Ms(t0);
    return result;
  });
}

}  // namespace sketchmimic
