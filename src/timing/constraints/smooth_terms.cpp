#include "timing/constraints/smooth_terms.hpp"

#include <algorithm>
#include <cmath>
#include <limits>


namespace sketchmimic {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
const double kSqrt3 = std::sqrt(3.0);

}  // namespace

Expected<SmoothTerms> SmoothTerms::Create(std::shared_ptr<const RobotModel> model, const JointPath& path,
                                          int segments, double t_ref, bool torque,
                                          std::vector<double> speed_cap) {
  if (segments < kMinSmoothSegments) {
    return InvalidInput("a jerk-limited time scaling needs at least " + std::to_string(kMinSmoothSegments) +
                        " segments, got " + std::to_string(segments));
  }
  if (!(t_ref > 0.0)) return InvalidInput("the time unit of a jerk-limited time scaling must be > 0");
  SmoothTerms rows;
  SM_RETURN_IF_ERROR(rows.Init(std::move(model), path, segments, t_ref, torque, std::move(speed_cap)));
  // Velocity, acceleration and jerk are held a hair inside their limits at
  // the constraint points, so that their small overshoots between points
  // rarely send the dense check back for another round.
  rows.limits_ = rows.model_->limits();
  for (DofLimits& l : rows.limits_) {
    l.velocity *= 1.0 - kPointMargin;
    l.acceleration *= 1.0 - kPointMargin;
    l.jerk *= 1.0 - kPointMargin;
  }
  // A joint the path holds (every control point the same: the G1 holds 12
  // of its 29) neither moves nor accelerates nor jerks, so those terms could
  // never bind: left out, they cost no setup and no screening. Its torque
  // (the others' motion pulls on it) stays. Per joint, not per point, so a
  // rebuild for WeightedTermPathGradient makes the same terms.
  for (int j = 0; j < rows.model_->nq() && j < path.control_points.cols(); ++j) {
    const auto column = path.control_points.col(j);
    if (column.size() > 0 && column.maxCoeff() == column.minCoeff()) {
      rows.limits_[j].acceleration = std::numeric_limits<double>::infinity();
      rows.limits_[j].jerk = std::numeric_limits<double>::infinity();
    }
  }
  RobotData data(*rows.model_);
  SM_RETURN_IF_ERROR(rows.Setup(data));
  return rows;
}

VarWindow SmoothTerms::WindowOfSegment(int m) const {
  if (m <= 1) return {0, 1};
  if (m >= k_) return {k_ - 3, 1};
  const int first = SourceOfCoefficient(m - 1, k_).var, last = SourceOfCoefficient(m + 1, k_).var;
  return {first, last - first + 1};
}

void SmoothTerms::InteriorWindowWeights(int m, double lambda, std::array<double, 3>& wx,
                                        std::array<double, 3>& wdx, std::array<double, 3>& wddx) const {
  const SplineWeights base = InteriorWeights(lambda, h_);
  const int first = WindowOfSegment(m).first;
  wx.fill(0.0);
  wdx.fill(0.0);
  wddx.fill(0.0);
  for (int k = 0; k < 3; ++k) {
    const CoefficientSource src = SourceOfCoefficient(m - 1 + k, k_);
    const int j = src.var - first;
    wx[j] += src.multiplier * base.x[k];
    wdx[j] += src.multiplier * base.dx[k];
    wddx[j] += src.multiplier * base.ddx[k];
  }
}

Status SmoothTerms::Setup(RobotData& data) {
  const int n = k_ - 2;
  segment_windows_.resize(k_);
  quad_weights_.assign(k_, {});
  for (int m = 1; m <= k_; ++m) {
    segment_windows_[m - 1] = WindowOfSegment(m);
    if (m == 1 || m == k_) continue;
    for (int q = 0; q < ProfileQuadrature::kPoints; ++q) {
      std::array<double, 3> wx, wdx, wddx;
      InteriorWindowWeights(m, ProfileQuadrature::Nodes()[q], wx, wdx, wddx);
      for (int j = 0; j < 3; ++j) quad_weights_[m - 1][j][q] = wx[j];
    }
  }
  // About every term the points below build (each segment's five points
  // with their limits per joint, and the knots'), reserved at once: growing
  // the arrays term by term was a third of the setup.
  const size_t nq = static_cast<size_t>(model_->nq());
  const size_t expected = static_cast<size_t>(k_) * (18 * nq + 4) +
                          path_.basis.InteriorKnots().size() * (8 * nq + 1) + static_cast<size_t>(n);
  terms_.reserve(expected);
  is_active_.reserve(expected);
  inactive_.reserve(expected);
  builds_.reserve(static_cast<size_t>(k_) * 6 + 2 * path_.basis.InteriorKnots().size());
  // Positivity of every parameter first (their number never changes, so a
  // warm start keeps its multipliers aligned when points are added).
  for (int i = 0; i < n; ++i) {
    Term t;
    t.window = {i, 1};
    t.a[0] = 1.0;
    t.always = true;
    AddTerm(t);
  }
  for (int m = 1; m <= k_; ++m) {
    // The jerk jumps at the start of every segment but the first (x'' or the
    // patch changes there); everything else is continuous.
    if (m >= 2) SM_RETURN_IF_ERROR(AddJerkPoint(m, 0.0));
    // Velocity and jerk vary more within a segment than the other limits
    // do: both at the quarter points too (cheap: no dynamics, and the jerk
    // terms mostly left inactive), so that the dense check rarely refines.
    for (double lambda : {0.25, 0.75}) SM_RETURN_IF_ERROR(AddJerkPoint(m, lambda, true));
    for (double lambda : {m == 1 ? 0.0 : 0.5, m == 1 ? 0.5 : 1.0}) SM_RETURN_IF_ERROR(AddPoint(m, lambda, data));
    if (m == 1) SM_RETURN_IF_ERROR(AddPoint(1, 1.0, data));
  }
  // The path's q''' jumps at its knots, so the jerk jumps there and the
  // acceleration and torque have a kink (often their largest value): every
  // limit just after each knot, the jerk also just before.
  for (const double knot : path_.basis.InteriorKnots()) {
    for (const double side : {-1e-7, 1e-7}) {
      const double s = std::clamp(knot + side * h_, 0.0, 1.0);
      const int m = std::clamp(static_cast<int>(std::floor(s / h_)) + 1, 1, k_);
      const double lambda = std::clamp(s / h_ - (m - 1), 0.0, 1.0);
      SM_RETURN_IF_ERROR(side < 0.0 ? AddJerkPoint(m, lambda) : AddPoint(m, lambda, data));
    }
  }
  return Status::Ok();
}

Status SmoothTerms::AddJerkPoint(int segment, double lambda, bool velocity) {
  if (!point_keys_.emplace(PointKey(segment, lambda), true).second) return Status::Ok();
  Point p;
  p.segment = segment;
  p.lambda = lambda;
  SM_RETURN_IF_ERROR(EvaluatePoint(p, true, nullptr));
  if (velocity) SM_RETURN_IF_ERROR(RunBuild(BuildKind::kVelocity, p));
  return RunBuild(BuildKind::kJerk, p);
}

double SmoothTerms::VelocityBoundY(const Point& p) const {
  double y_max = kInf;
  for (int j = 0; j < model_->nq(); ++j) {
    const double d = std::abs(p.dq[j]);
    if (d > 1e-12) y_max = std::min(y_max, std::pow(limits_[j].velocity * t_ref_ / d, 2));
  }
  if (speed_cap_.empty()) return y_max;
  return std::min(y_max, SpeedCapAt(speed_cap_, p.segment - 1 + p.lambda) * t_ref_ * t_ref_);
}

void SmoothTerms::AddVelocityTerm(const Point& p) {
  const double y_max = VelocityBoundY(p);
  if (!std::isfinite(y_max)) return;
  Term t;
  t.window = WindowOfSegment(p.segment);
  t.offset = 1.0;
  t.always = true;
  if (p.segment == 1 || p.segment == k_) {
    const double r = p.segment == 1 ? p.lambda : 1.0 - p.lambda;
    t.a[0] = -3.0 * r * std::cbrt(r) / y_max;
    if (t.a[0] == 0.0) return;
  } else {
    std::array<double, 3> wx, wdx, wddx;
    InteriorWindowWeights(p.segment, p.lambda, wx, wdx, wddx);
    for (int k = 0; k < 3; ++k) t.a[k] = -wx[k] / y_max;
  }
  AddTerm(t);
}

Status SmoothTerms::AddPoint(int segment, double lambda, RobotData& data) {
  const auto key = PointKey(segment, lambda);
  const auto it = point_keys_.find(key);
  if (it != point_keys_.end() && !it->second) return Status::Ok();
  const bool had_jerk = it != point_keys_.end();
  point_keys_[key] = false;
  Point p;
  p.segment = segment;
  p.lambda = lambda;
  SM_RETURN_IF_ERROR(EvaluatePoint(p, true, &data));
  SM_RETURN_IF_ERROR(RunBuild(BuildKind::kLimits, p));
  if (!had_jerk) SM_RETURN_IF_ERROR(RunBuild(BuildKind::kJerk, p));
  return Status::Ok();
}

Status SmoothTerms::ZeroJerk(int joint) const {
  return InvalidInput("joint '" + model_->DofName(joint) + "' has a jerk limit of 0, which allows no motion at all");
}

Status SmoothTerms::CheckAtRest(double lower, double upper, const char* what, int joint, double s) const {
  if (lower < 0.0 && upper > 0.0) return Status::Ok();
  return CannotHoldAtRest(joint, s, what);
}

// Limit terms (jerk == false) or jerk terms (jerk == true) at one point.
Status SmoothTerms::BuildTerms(const Point& p, bool jerk) {
  const int m = p.segment;
  if (m == 1 || m == k_) {
    if (!jerk) return BuildPatchTerms(p);
    // Patch jerk: x_h^(3/2) |w| <= J, with x_h = 3 v.
    const double sign = m == 1 ? 1.0 : -1.0, r = m == 1 ? p.lambda : 1.0 - p.lambda;
    double v_max = kInf;
    for (int j = 0; j < model_->nq(); ++j) {
      const double limit = limits_[j].jerk;
      if (!std::isfinite(limit)) continue;
      if (!(limit > 0.0)) return ZeroJerk(j);
      const double w = (2.0 / 9.0) * p.dq[j] / (h_ * h_) + sign * 2.0 * p.ddq[j] * r / h_ + p.dddq[j] * r * r;
      const double jt = limit * t_ref_ * t_ref_ * t_ref_;
      if (std::abs(w) > 1e-300) v_max = std::min(v_max, std::pow(jt / std::abs(w), 2.0 / 3.0) / 3.0);
    }
    if (std::isfinite(v_max)) {
      Term t;
      t.window = WindowOfSegment(m);
      t.offset = 1.0;
      t.a[0] = -1.0 / v_max;
      t.always = true;
      AddTerm(t);
    }
    return Status::Ok();
  }
  std::array<double, 3> wx, wdx, wddx;
  InteriorWindowWeights(m, p.lambda, wx, wdx, wddx);
  const VarWindow window = WindowOfSegment(m);
  const double t2 = t_ref_ * t_ref_, t3 = t2 * t_ref_;
  const auto push = [&](double offset, const std::array<double, 3>& a, bool root, bool always = false, int pair = 0) {
    Term t;
    t.window = window;
    t.offset = offset;
    t.a = a;
    if (root) t.y = wx;
    t.has_root = root;
    t.always = always;
    t.pair = pair;
    AddTerm(t);
  };
  const auto combine = [&](double cx, double cdx, double cddx, double scale) {
    std::array<double, 3> out{};
    for (int k = 0; k < window.count; ++k) out[k] = (cx * wx[k] + cdx * wdx[k] + cddx * wddx[k]) * scale;
    return out;
  };
  const auto negate = [](std::array<double, 3> a) {
    for (double& v : a) v = -v;
    return a;
  };
  const double s = ParamOf(m, p.lambda);
  if (jerk) {
    for (int j = 0; j < model_->nq(); ++j) {
      const double limit = limits_[j].jerk;
      if (!std::isfinite(limit)) continue;
      if (!(limit > 0.0)) return ZeroJerk(j);
      const auto l = combine(p.dddq[j], 1.5 * p.ddq[j], 0.5 * p.dq[j], 1.0 / (limit * t3));
      push(0.0, negate(l), true, false, 1);
      push(0.0, l, true, false, -1);
    }
    return Status::Ok();
  }
  const double y_max = VelocityBoundY(p);
  if (std::isfinite(y_max)) push(1.0, combine(-1.0 / y_max, 0.0, 0.0, 1.0), false, true);
  for (int j = 0; j < model_->nq(); ++j) {
    const DofLimits& l = limits_[j];
    if (std::isfinite(l.acceleration)) {
      const auto acc = combine(p.ddq[j], 0.5 * p.dq[j], 0.0, 1.0 / (l.acceleration * t2));
      push(1.0, negate(acc), false);
      push(1.0, acc, false);
    }
    if (torque_ && std::isfinite(l.effort)) {
      const double e = l.effort;
      SM_RETURN_IF_ERROR(CheckAtRest((-e - p.c[j]) / e, (e - p.c[j]) / e, "torque", j, s));
      const auto tq = combine(p.b[j], 0.5 * p.a[j], 0.0, 1.0 / (e * t2));
      push((e - p.c[j]) / e, negate(tq), false);
      push((e + p.c[j]) / e, tq, false);
    }
  }
  for (int r = 0; r < p.bc.size(); ++r) {  // balance: -bc - (bb x + ba x'/2) >= 0
    if (p.bc[r] > 0.0) return CannotStandAtRest(r, s);
    push(-p.bc[r], negate(combine(p.bb[r], 0.5 * p.ba[r], 0.0, 1.0 / t2)), false);
  }
  return Status::Ok();
}

// Velocity, acceleration and torque on an end patch: x = 3 v r^(4/3) and
// sdd = +-2 v r^(1/3) / h, r the distance from the rest end in segments.
Status SmoothTerms::BuildPatchTerms(const Point& p) {
  const int m = p.segment;
  const double sign = m == 1 ? 1.0 : -1.0, r = m == 1 ? p.lambda : 1.0 - p.lambda;
  const double cr = std::cbrt(r);
  const double cy = 3.0 * r * cr, csdd = sign * 2.0 * cr / h_;
  const double t2 = t_ref_ * t_ref_;
  const double s = ParamOf(m, p.lambda);
  const VarWindow window = WindowOfSegment(m);
  // At the rest end itself (r = 0) nothing depends on v; elsewhere a term is
  // kept even where its coefficient is 0 (a joint at rest there), so that a
  // point's terms do not depend on the path's values (WeightedTermPathGradient
  // rebuilds them).
  const auto push = [&](double offset, double a, bool always = false) {
    if (r == 0.0) return;
    Term t;
    t.window = window;
    t.offset = offset;
    t.a[0] = a;
    t.always = always;
    AddTerm(t);
  };
  const double y_max = VelocityBoundY(p);
  if (std::isfinite(y_max)) push(1.0, -cy / y_max, true);
  for (int j = 0; j < model_->nq(); ++j) {
    const DofLimits& l = limits_[j];
    if (std::isfinite(l.acceleration)) {
      const double acc = (p.ddq[j] * cy + p.dq[j] * csdd) / (l.acceleration * t2);
      push(1.0, -acc);
      push(1.0, acc);
    }
    if (torque_ && std::isfinite(l.effort)) {
      const double e = l.effort;
      SM_RETURN_IF_ERROR(CheckAtRest((-e - p.c[j]) / e, (e - p.c[j]) / e, "torque", j, s));
      const double tq = (p.b[j] * cy + p.a[j] * csdd) / (e * t2);
      push((e - p.c[j]) / e, -tq);
      push((e + p.c[j]) / e, tq);
    }
  }
  for (int r = 0; r < p.bc.size(); ++r) {
    if (p.bc[r] > 0.0) return CannotStandAtRest(r, s);
    push(-p.bc[r], -(p.bb[r] * cy + p.ba[r] * csdd) / t2);
  }
  return Status::Ok();
}

bool SmoothTerms::SegmentTime(const Eigen::VectorXd& v, int m, double& delta, WindowVector& gradient,
                              WindowMatrix* hess) const {
  const VarWindow w = segment_windows_[m];
  gradient.window = w;
  gradient.g.fill(0.0);
  if (hess) hess->fill(0.0);
  if (m == 0 || m == k_ - 1) {
    const double x = v[w.first];
    if (!(x > 0.0)) return false;
    const double r = 1.0 / std::sqrt(x);
    delta = kSqrt3 * h_ * r;
    gradient.g[0] = -0.5 * kSqrt3 * h_ * r / x;
    if (hess) (*hess)[0] = 0.75 * kSqrt3 * h_ * r / (x * x);
    return true;
  }
  // delta = h sum_q w_q y_q^(-1/2) with y_q = W_q . v; its gradient is
  // -h/2 sum_q w_q y_q^(-3/2) W_q and its Hessian 3h/4 sum_q w_q y_q^(-5/2) W_q W_q^T.
  constexpr int kQ = ProfileQuadrature::kPoints;
  const auto& weights = ProfileQuadrature::Weights();
  const auto& W = quad_weights_[m];
  std::array<double, 3> vw{};
  for (int j = 0; j < w.count; ++j) vw[j] = v[w.first + j];
  alignas(16) double y[kQ], r[kQ];
  double y_min = kInf;
  for (int q = 0; q < kQ; ++q) {
    y[q] = W[0][q] * vw[0] + W[1][q] * vw[1] + W[2][q] * vw[2];
    y_min = std::min(y_min, y[q]);
  }
  if (!(y_min > 0.0)) return false;
  for (int q = 0; q < kQ; ++q) r[q] = 1.0 / std::sqrt(y[q]);
  double d = 0.0;
  std::array<double, 3> g{};
  std::array<double, 6> hs{};  // (0,0) (1,0) (1,1) (2,0) (2,1) (2,2)
  for (int q = 0; q < kQ; ++q) {
    const double wr = weights[q] * r[q], wr3 = wr * r[q] * r[q];
    d += wr;
    g[0] += wr3 * W[0][q];
    g[1] += wr3 * W[1][q];
    g[2] += wr3 * W[2][q];
  }
  delta = h_ * d;
  for (int j = 0; j < w.count; ++j) gradient.g[j] = -0.5 * h_ * g[j];
  if (!hess) return true;
  for (int q = 0; q < kQ; ++q) {
    const double r2 = r[q] * r[q], wr5 = weights[q] * r[q] * r2 * r2;
    const double a0 = wr5 * W[0][q], a1 = wr5 * W[1][q], a2 = wr5 * W[2][q];
    hs[0] += a0 * W[0][q];
    hs[1] += a1 * W[0][q];
    hs[2] += a1 * W[1][q];
    hs[3] += a2 * W[0][q];
    hs[4] += a2 * W[1][q];
    hs[5] += a2 * W[2][q];
  }
  constexpr int kIndex[3][3] = {{0, 1, 3}, {1, 2, 4}, {3, 4, 5}};
  for (int a = 0; a < w.count; ++a) {
    for (int b = 0; b < w.count; ++b) (*hess)[3 * a + b] = 0.75 * h_ * hs[kIndex[a][b]];
  }
  return true;
}

bool SmoothTerms::PartialSegmentTime(const Eigen::VectorXd& v, int m, double lambda, double& delta,
                                     WindowVector& gradient) const {
  if (m < 0 || m >= k_) return false;
  lambda = std::clamp(lambda, 0.0, 1.0);
  const VarWindow w = segment_windows_[m];
  gradient.window = w;
  gradient.g.fill(0.0);
  if (m == 0 || m == k_ - 1) {
    // x = x_h mu^(4/3) (mirrored on the last segment): the time to mu is
    // sqrt(3) h / sqrt(c) mu^(1/3).
    const double x = v[w.first];
    if (!(x > 0.0)) return false;
    const double share = m == 0 ? std::cbrt(lambda) : 1.0 - std::cbrt(1.0 - lambda);
    const double r = 1.0 / std::sqrt(x);
    delta = kSqrt3 * h_ * r * share;
    gradient.g[0] = -0.5 * kSqrt3 * h_ * r / x * share;
    return true;
  }
  delta = 0.0;
  if (lambda <= 0.0) return true;
  const auto& nodes = ProfileQuadrature::Nodes();
  const auto& weights = ProfileQuadrature::Weights();
  for (int q = 0; q < ProfileQuadrature::kPoints; ++q) {
    std::array<double, 3> wx, wdx, wddx;
    InteriorWindowWeights(m + 1, lambda * nodes[q], wx, wdx, wddx);
    double y = 0.0;
    for (int j = 0; j < w.count; ++j) y += wx[j] * v[w.first + j];
    if (!(y > 0.0)) return false;
    const double r = 1.0 / std::sqrt(y), wr = weights[q] * r;
    delta += wr;
    for (int j = 0; j < w.count; ++j) gradient.g[j] += -0.5 * wr / y * wx[j];
  }
  delta *= h_ * lambda;
  for (int j = 0; j < w.count; ++j) gradient.g[j] *= h_ * lambda;
  return true;
}

double SmoothTerms::Value(const Term& t, const Eigen::VectorXd& v, double* y_out) const {
  double c = t.offset, y = 0.0;
  for (int j = 0; j < t.window.count; ++j) {
    const double vj = v[t.window.first + j];
    c += t.a[j] * vj;
    y += t.y[j] * vj;
  }
  if (y_out) *y_out = y;
  if (!t.has_root) return c;
  return y > 0.0 ? c + 1.0 / std::sqrt(y) : -kInf;
}

Eigen::VectorXd SmoothTerms::LocalScales(const Eigen::VectorXd& v, double margin) const {
  Eigen::VectorXd phi = Eigen::VectorXd::Ones(v.size());
  for (const Term& t : terms_) {
    double s = 0.0, y = 0.0;
    for (int j = 0; j < t.window.count; ++j) {
      s += t.a[j] * v[t.window.first + j];
      y += t.y[j] * v[t.window.first + j];
    }
    double f = 1.0;
    if (!t.has_root) {
      // offset + f s >= margin offset
      if (s < 0.0 && t.offset > 0.0) f = std::min(1.0, (1.0 - margin) * t.offset / -s);
    } else if (y > 0.0) {
      // offset + f s + (1 - margin) / sqrt(f y) >= 0: convex in f, infinite at 0; the first crossing.
      const auto g = [&](double x) { return t.offset + x * s + (1.0 - margin) / std::sqrt(x * y); };
      if (g(1.0) < 0.0) {
        double lo = 0.0, hi = 1.0;
        for (int it = 0; it < 40 && hi - lo > 1e-4 * hi; ++it) {
          const double mid = 0.5 * (lo + hi);
          (g(mid) >= 0.0 ? lo : hi) = mid;
        }
        f = lo;
      }
    }
    for (int j = 0; j < t.window.count; ++j) phi[t.window.first + j] = std::min(phi[t.window.first + j], f);
  }
  return phi;
}

void SmoothTerms::AddTerm(const Term& t) {
  if (sink_) {
    sink_->push_back(t);
    return;
  }
  terms_.push_back(t);
  is_active_.push_back(0);
  const int k = static_cast<int>(terms_.size()) - 1;
  if (t.always) {
    ActivateTerm(k);
    return;
  }
  // The second side of a jerk limit joins its first side's record while
  // that has not been looked at (the sides share y and their a are opposite).
  if (t.pair < 0 && !inactive_.empty() && t.offset == 0.0 && t.has_root) {
    Inactive& last = inactive_.back();
    const Term& first = terms_[k - 1];
    if (last.term == k - 1 && last.sides == 1 && last.recheck_at == 0.0 && first.pair > 0 && first.has_root &&
        first.offset == 0.0 && first.y == t.y && first.window.first == t.window.first &&
        first.window.count == t.window.count &&
        std::equal(first.a.begin(), first.a.end(), t.a.begin(), [](double x, double y) { return x == -y; })) {
      last.sides = 2;
      return;
    }
  }
  inactive_.push_back({0.0, k, static_cast<short>(t.window.first), static_cast<char>(t.window.count), 1});
}

void SmoothTerms::ActivateTerm(int k) {
  is_active_[k] = 1;
  active_.push_back(k);
  active_terms_.push_back(terms_[k]);
}

void SmoothTerms::ActivateAll() {
  for (size_t k = 0; k < terms_.size(); ++k) {
    if (!is_active_[k]) ActivateTerm(static_cast<int>(k));
  }
  inactive_.clear();
  blocks_.clear();
  dead_records_ = 0;
}

void SmoothTerms::TermValues(const Eigen::VectorXd& v, Eigen::VectorXd& values) const {
  values.resize(num_terms());
  for (int k = 0; k < num_terms(); ++k) values[k] = Value(active_terms_[k], v);
}

void SmoothTerms::TermGradients(const Eigen::VectorXd& v, std::vector<WindowVector>& gradients) const {
  gradients.resize(active_.size());
  for (int k = 0; k < num_terms(); ++k) {
    const Term& t = active_terms_[k];
    WindowVector& g = gradients[k];
    g.window = t.window;
    g.g = t.a;
    if (!t.has_root) continue;
    double y = 0.0;
    for (int j = 0; j < t.window.count; ++j) y += t.y[j] * v[t.window.first + j];
    const double f = y > 0.0 ? -0.5 / (y * std::sqrt(y)) : 0.0;
    for (int j = 0; j < t.window.count; ++j) g.g[j] += f * t.y[j];
  }
}

bool SmoothTerms::TermHessian(const Eigen::VectorXd& v, int k, WindowMatrix& hess) const {
  const Term& t = active_terms_[k];
  hess.fill(0.0);
  if (!t.has_root) return false;
  double y = 0.0;
  for (int j = 0; j < t.window.count; ++j) y += t.y[j] * v[t.window.first + j];
  if (!(y > 0.0)) return true;
  const double f = 0.75 / (y * y * std::sqrt(y));
  for (int a = 0; a < t.window.count; ++a) {
    for (int b = 0; b < t.window.count; ++b) hess[3 * a + b] = f * t.y[a] * t.y[b];
  }
  return true;
}

bool SmoothTerms::JerkPolynomial(int k, VarWindow& window, std::array<double, 3>& y,
                                 std::array<double, 3>& l, bool& first) const {
  const Term& t = active_terms_[k];
  if (!t.has_root) return false;
  window = t.window;
  y = t.y;
  l = t.a;
  // The limit's representative: its first side, or the second while the first is inactive.
  first = t.pair > 0 || !is_active_[active_[k] - 1];
  return true;
}

SmoothProfile SmoothTerms::Profile(const Eigen::VectorXd& v) const {
  std::vector<double> free(v.size());
  for (int i = 0; i < v.size(); ++i) free[i] = v[i] / (t_ref_ * t_ref_);
  return SmoothProfile::FromFree(free, k_);
}

Eigen::VectorXd SmoothTerms::Free(const SmoothProfile& profile) const {
  const std::vector<double> free = profile.Free();
  Eigen::VectorXd v(free.size());
  for (size_t i = 0; i < free.size(); ++i) v[i] = free[i] * t_ref_ * t_ref_;
  return v;
}

}  // namespace sketchmimic
