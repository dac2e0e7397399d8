// The coupled baseline (paper eq. 9).
#include <chrono>
#include <cmath>
#include <limits>

#include "baselines/baseline_setup.hpp"
#include "baselines/baselines.hpp"
#include "core/guard.hpp"
#include "robot/dynamics.hpp"

namespace sketchmimic {

namespace {

using baselines::Finish;
using baselines::MakeSetup;
using baselines::Ms;
using baselines::OuterOptions;
using baselines::Setup;

constexpr double kInf = std::numeric_limits<double>::infinity();

// Coupled (eq. 9).

class CoupledProblem : public NlpProblem {
 public:
  struct Point {
    int segment;
    double lambda;
  };

  /// Constraint points: (segment 1, lambda 0), then every segment's middle and end.
  static std::vector<Point> DefaultPoints(int segments) {
    std::vector<Point> points{{1, 0.0}};
    for (int i = 1; i <= segments; ++i) {
      points.push_back({i, 0.5});
      points.push_back({i, 1.0});
    }
    return points;
  }

  CoupledProblem(std::shared_ptr<const RobotModel> model, const Setup& setup, const BaselineOptions& options,
                 Eigen::VectorXd v0, std::vector<Point> points)
      : model_(std::move(model)), data_(*model_), setup_(setup), options_(options), nq_(model_->nq()),
        ncp_(setup.basis.num_control_points()), k_(options.segments), h_(1.0 / options.segments),
        temporal_(options.beta > 0.0), t_ref_(setup.timing.duration), v0_(std::move(v0)), points_(std::move(points)) {
    torque_ = options.torque_limits && model_->has_inertials();
    rows_per_point_ = nq_ * (torque_ ? 3 : 2);
    BuildStructure();
  }

  int np() const { return ncp_ * nq_; }
  int nv() const { return k_ - 1; }
  int num_variables() const override { return np() + nv() + (temporal_ ? k_ : 0); }
  int num_constraints() const override {
    return (temporal_ ? k_ : 0) + static_cast<int>(points_.size()) * rows_per_point_;
  }
  int V(int node) const { return (node >= 1 && node <= k_ - 1) ? np() + node - 1 : -1; }
  int Tau(int node) const { return np() + nv() + node - 1; }

  void Bounds(Vec xl, Vec xu, Vec gl, Vec gu) const override {
    for (int a = 0; a < ncp_; ++a) {
      for (int j = 0; j < nq_; ++j) {
        xl[a * nq_ + j] = model_->limits()[j].lower;
        xu[a * nq_ + j] = model_->limits()[j].upper;
      }
    }
    for (int i = 0; i < nv(); ++i) {
      xl[np() + i] = 1e-6;
      xu[np() + i] = kInf;
    }
    for (int i = 0; temporal_ && i < k_; ++i) {
      xl[Tau(i + 1)] = 0.0;
      xu[Tau(i + 1)] = kInf;
    }
    int r = 0;
    for (; temporal_ && r < k_; ++r) gl[r] = gu[r] = 0.0;
    for (size_t p = 0; p < points_.size(); ++p) {
      for (int j = 0; j < nq_; ++j) {
        const DofLimits& l = model_->limits()[j];
        gl[r] = -kInf;  // velocity^2 <= V^2
        gu[r++] = 1.0;
        gl[r] = -1.0;  // acceleration / A
        gu[r++] = 1.0;
        if (torque_) {
          gl[r] = -1.0;  // torque / E
          gu[r++] = 1.0;
        }
        (void)l;
      }
    }
  }

  void InitialPoint(Vec z) const override {
    z.head(np()) = FlattenControlPoints(setup_.initial);
    z.segment(np(), nv()) = v0_;
    if (temporal_) {
      double tau = 0.0;
      for (int i = 1; i <= k_; ++i) {
        tau += 2.0 * h_ / Sigma(z, i);
        z[Tau(i)] = tau;
      }
    }
  }

  double Vel(ConstVec z, int node) const {
    const int v = V(node);
    return v >= 0 ? z[v] : 0.0;
  }
  double Sigma(ConstVec z, int i) const { return std::max(Vel(z, i - 1) + Vel(z, i), 1e-300); }

  bool Objective(ConstVec z, double& f) override {
    auto e = PathFit(z, false);
    if (!e.ok()) return false;
    f = e->objective + Timing(z, nullptr);
    return std::isfinite(f);
  }

  bool Gradient(ConstVec z, Vec g) override {
    auto e = PathFit(z, true);
    if (!e.ok()) return false;
    g.setZero();
    g.head(np()) = e->gradient;
    Eigen::VectorXd tg = Eigen::VectorXd::Zero(z.size());
    Timing(z, &tg);
    g += tg;
    return g.allFinite();
  }

  bool Constraints(ConstVec z, Vec g) override {
    int r = 0;
    if (temporal_) {
      for (int i = 1; i <= k_; ++i, ++r) g[r] = z[Tau(i)] - (i > 1 ? z[Tau(i - 1)] : 0.0) - 2.0 * h_ / Sigma(z, i);
    }
    const Eigen::MatrixXd cp = UnflattenControlPoints(z.head(np()), ncp_, nq_);
    for (const auto& p : points_) {
      Quantities q;
      if (!Evaluate(cp, p, q)) return false;
      RowValues(z, p, q, g.segment(r, rows_per_point_));
      r += rows_per_point_;
    }
    return g.allFinite();
  }

  void JacobianStructure(std::vector<int>& rows, std::vector<int>& cols) const override {
    rows = jac_rows_;
    cols = jac_cols_;
  }

  bool JacobianValues(ConstVec z, Vec values) override {
    int e = 0;
    if (temporal_) {
      for (int i = 1; i <= k_; ++i) {
        const double sg = Sigma(z, i), d = 2.0 * h_ / (sg * sg);
        values[e++] = 1.0;
        if (i > 1) values[e++] = -1.0;
        if (V(i - 1) >= 0) values[e++] = d;
        if (V(i) >= 0) values[e++] = d;
      }
    }
    const Eigen::MatrixXd cp = UnflattenControlPoints(z.head(np()), ncp_, nq_);
    Eigen::VectorXd base(rows_per_point_), bumped(rows_per_point_);
    for (const auto& p : points_) {
      Quantities q;
      if (!Evaluate(cp, p, q)) return false;
      RowValues(z, p, q, base);
      // d/dP by forward differences over the point's 4 x nq control-point entries.
      const int first = setup_.basis.Evaluate((p.segment - 1 + p.lambda) * h_).first;
      Eigen::MatrixXd dp = Eigen::MatrixXd::Zero(rows_per_point_, 4 * nq_);
      Eigen::MatrixXd bumped_cp = cp;
      for (int c = 0; c < 4; ++c) {
        for (int j = 0; j < nq_; ++j) {
          const double step = 1e-7 * std::max(1.0, std::abs(cp(first + c, j)));
          bumped_cp(first + c, j) += step;
          Quantities qb;
          if (!Evaluate(bumped_cp, p, qb)) return false;
          RowValues(z, p, qb, bumped);
          dp.col(c * nq_ + j) = (bumped - base) / step;
          bumped_cp(first + c, j) = cp(first + c, j);
        }
      }
      // d/dv analytically.
      const double vp = Vel(z, p.segment - 1), vn = Vel(z, p.segment);
      for (int r = 0; r < rows_per_point_; ++r) {
        for (int col = 0; col < 4 * nq_; ++col) values[e++] = dp(r, col);
        double dprev = 0.0, dnext = 0.0;
        RowSpeedDerivatives(p, q, r, vp, vn, dprev, dnext);
        if (V(p.segment - 1) >= 0) values[e++] = dprev;
        if (V(p.segment) >= 0) values[e++] = dnext;
      }
    }
    return values.allFinite();
  }

  Eigen::VectorXd Speeds(ConstVec z) const { return z.segment(np(), nv()); }

  int evaluations = 0;

 private:
  struct Quantities {
    Eigen::VectorXd dq, ddq, a, b, c;
  };

  Expected<PathFitEvaluation> PathFit(ConstVec z, bool /*gradient*/) {
    return EvaluatePathFit(*model_, setup_.targets, setup_.param,
                           JointPath{setup_.basis, UnflattenControlPoints(z.head(np()), ncp_, nq_)}, 0.0,
                           std::max(100, 8 * ncp_), HessianMode::kGaussNewton);
  }

  // beta f_t + gamma t_f in real units; adds its gradient if asked.
  double Timing(ConstVec z, Eigen::VectorXd* g) const {
    if (!temporal_) {
      double t = 0.0;
      for (int i = 1; i <= k_; ++i) {
        const double sg = Sigma(z, i);
        t += 2.0 * h_ / sg;
        if (g) {
          const double d = -2.0 * h_ / (sg * sg) * options_.gamma * t_ref_;
          if (V(i - 1) >= 0) (*g)[V(i - 1)] += d;
          if (V(i) >= 0) (*g)[V(i)] += d;
        }
      }
      return options_.gamma * t_ref_ * t;
    }
    const double tk = z[Tau(k_)];
    double ft = 0.0, gk = options_.gamma * t_ref_;
    const double w = options_.beta * t_ref_ * t_ref_;
    for (int i = 1; i < k_; ++i) {
      const double c = setup_.timing.normalized[i];
      const double r = z[Tau(i)] - c * tk;
      ft += h_ * r * r;
      if (g) {
        (*g)[Tau(i)] += 2.0 * w * h_ * r;
        gk += -2.0 * w * h_ * r * c;
      }
    }
    if (g) (*g)[Tau(k_)] += gk;
    return w * ft + options_.gamma * t_ref_ * tk;
  }

  bool Evaluate(const Eigen::MatrixXd& cp, const Point& p, Quantities& q) {
    ++evaluations;
    const JointPath path{setup_.basis, cp};
    Eigen::VectorXd pos;
    path.Evaluate((p.segment - 1 + p.lambda) * h_, &pos, &q.dq, &q.ddq);
    q.a.setZero(nq_);
    q.b.setZero(nq_);
    q.c.setZero(nq_);
    if (torque_) return PathDynamics(*model_, data_, pos, q.dq, q.ddq, q.a, q.b, q.c).ok();
    return true;
  }

  // Rows at a point: per joint, velocity^2/V^2, acceleration/A, torque/E.
  void RowValues(ConstVec z, const Point& p, const Quantities& q, Eigen::Ref<Eigen::VectorXd> out) const {
    const double vp = Vel(z, p.segment - 1), vn = Vel(z, p.segment);
    const double inv_t2 = 1.0 / (t_ref_ * t_ref_);
    const double x = ((1.0 - p.lambda) * vp * vp + p.lambda * vn * vn) * inv_t2;
    const double u = (vn * vn - vp * vp) / (2.0 * h_) * inv_t2;
    int r = 0;
    for (int j = 0; j < nq_; ++j) {
      const DofLimits& l = model_->limits()[j];
      out[r++] = q.dq[j] * q.dq[j] * x / (l.velocity * l.velocity);
      out[r++] = (q.ddq[j] * x + q.dq[j] * u) / l.acceleration;
      if (torque_) out[r++] = (q.a[j] * u + q.b[j] * x + q.c[j]) / l.effort;
    }
  }

  void RowSpeedDerivatives(const Point& p, const Quantities& q, int row, double vp, double vn, double& dprev,
                           double& dnext) const {
    const double inv_t2 = 1.0 / (t_ref_ * t_ref_);
    // dx/dvp, dx/dvn, du/dvp, du/dvn
    const double xp = 2.0 * (1.0 - p.lambda) * vp * inv_t2, xn = 2.0 * p.lambda * vn * inv_t2;
    const double up = -vp / h_ * inv_t2, un = vn / h_ * inv_t2;
    const int j = row / (torque_ ? 3 : 2), kind = row % (torque_ ? 3 : 2);
    const DofLimits& l = model_->limits()[j];
    if (kind == 0) {
      const double c = q.dq[j] * q.dq[j] / (l.velocity * l.velocity);
      dprev = c * xp;
      dnext = c * xn;
    } else if (kind == 1) {
      dprev = (q.ddq[j] * xp + q.dq[j] * up) / l.acceleration;
      dnext = (q.ddq[j] * xn + q.dq[j] * un) / l.acceleration;
    } else {
      dprev = (q.a[j] * up + q.b[j] * xp) / l.effort;
      dnext = (q.a[j] * un + q.b[j] * xn) / l.effort;
    }
  }

  void BuildStructure() {
    int r = 0;
    if (temporal_) {
      for (int i = 1; i <= k_; ++i, ++r) {
        jac_rows_.push_back(r);
        jac_cols_.push_back(Tau(i));
        if (i > 1) {
          jac_rows_.push_back(r);
          jac_cols_.push_back(Tau(i - 1));
        }
        if (V(i - 1) >= 0) {
          jac_rows_.push_back(r);
          jac_cols_.push_back(V(i - 1));
        }
        if (V(i) >= 0) {
          jac_rows_.push_back(r);
          jac_cols_.push_back(V(i));
        }
      }
    }
    for (const auto& p : points_) {
      const int first = setup_.basis.Evaluate((p.segment - 1 + p.lambda) * h_).first;
      for (int row = 0; row < rows_per_point_; ++row, ++r) {
        for (int col = 0; col < 4 * nq_; ++col) {
          jac_rows_.push_back(r);
          jac_cols_.push_back(first * nq_ + col);
        }
        if (V(p.segment - 1) >= 0) {
          jac_rows_.push_back(r);
          jac_cols_.push_back(V(p.segment - 1));
        }
        if (V(p.segment) >= 0) {
          jac_rows_.push_back(r);
          jac_cols_.push_back(V(p.segment));
        }
      }
    }
  }

  std::shared_ptr<const RobotModel> model_;
  RobotData data_;
  const Setup& setup_;
  const BaselineOptions& options_;
  int nq_, ncp_, k_;
  double h_;
  bool temporal_, torque_ = false;
  double t_ref_;
  Eigen::VectorXd v0_;
  std::vector<Point> points_;
  int rows_per_point_ = 0;
  std::vector<int> jac_rows_, jac_cols_;
};

}  // namespace

Expected<BaselineResult> SolveCoupled(std::shared_ptr<const RobotModel> model, const std::vector<MimicTarget>& targets,
                                      const BaselineOptions& options, const ProgressCallback& progress,
                                      const StopToken& stop) {
  return GuardApi("solving (coupled)", [&]() -> Expected<BaselineResult> {
    const auto t0 = std::chrono::steady_clock::now();
    auto setup = MakeSetup(*model, targets, options);
    if (!setup.ok()) return setup.status();
    // Initial speeds: the time-optimal profile of the initial path, a little slower.
    TimingOptions o;
    o.segments = options.segments;
    o.max_refinements = 0;
    o.torque_limits = options.torque_limits;
    auto initial_timing = TimingSolver::Create(model, JointPath{setup->basis, setup->initial}, setup->timing, o);
    if (!initial_timing.ok()) return initial_timing.status();
    auto fastest = (*initial_timing)->Solve(0.0, 1.0);
    if (!fastest.ok()) return fastest.status();
    Eigen::VectorXd v0(options.segments - 1);
    for (int i = 1; i < options.segments; ++i) v0[i - 1] = 0.9 * std::sqrt(fastest->scaling.x()[i]) * setup->timing.duration;
    // Ipopt with the limits at the collocation points (nodes and midpoints), as in the paper.
    CoupledProblem problem(model, *setup, options, v0.cwiseMax(1e-3), CoupledProblem::DefaultPoints(options.segments));
    const NlpResult solved = SolveNlp(problem, OuterOptions(options), nullptr, SolveStage::kTiming, progress, stop);
    if (solved.status == NlpStatus::kCancelled) return Status(StatusCode::kCancelled, "solve cancelled");
    if (!solved.point.x.allFinite() || solved.point.x.size() == 0) {
      return Status(StatusCode::kNotConverged, "coupled: no usable iterate");
    }
    const int ncp = setup->basis.num_control_points();
    const JointPath path{setup->basis, UnflattenControlPoints(solved.point.x.head(ncp * model->nq()), ncp, model->nq())};
    std::vector<double> x(options.segments + 1, 0.0);
    const Eigen::VectorXd v = problem.Speeds(solved.point.x);
    for (int i = 1; i < options.segments; ++i) x[i] = std::pow(v[i - 1] / setup->timing.duration, 2);
    const Trajectory raw{path, TimeScaling(std::move(x))};
    // Limits hold at the collocation points only; between them the free path
    // and speeds can break them. The executable result keeps the coupled path
    // and re-times it with stage 2 (same beta, gamma; 1 kHz check and refinement).
    TimingOptions certify;
    certify.segments = options.segments;
    certify.torque_limits = options.torque_limits;
    auto timing = TimingSolver::Create(model, path, setup->timing, certify);
    if (!timing.ok()) return timing.status();
    auto scaled = (*timing)->Solve(options.beta, options.gamma);
    if (!scaled.ok()) return scaled.status();
    BaselineResult result = Finish(*model, *setup, path, scaled->scaling, options.torque_limits);
    result.uncertified = ComputeMetrics(*model, setup->targets, setup->param, raw,
                                         options.torque_limits, 1e-3);
    result.compute_ms = Ms(t0);
    result.iterations = solved.iterations;
    result.evaluations = problem.evaluations;
    result.status = solved.status;
    return result;
  });
}

}  // namespace sketchmimic
