#include "spline/bspline.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace sketchmimic {

namespace {

constexpr int kP = BSplineBasis::kDegree;

std::string Num(double v) {
  std::ostringstream os;
  os.precision(12);
  os << v;
  return os.str();
}

}  // namespace

Expected<BSplineBasis> BSplineBasis::Create(std::vector<double> knots) {
  if (knots.size() < 2 * kOrder) {
    return InvalidInput("a clamped cubic knot vector needs at least 8 knots, got " + std::to_string(knots.size()));
  }
  for (size_t i = 0; i < knots.size(); ++i) {
    if (!std::isfinite(knots[i])) return InvalidInput("knot " + std::to_string(i) + " is not finite");
    if (i > 0 && knots[i] < knots[i - 1]) {
      return InvalidInput("knots must not decrease, but knot " + std::to_string(i) + " = " + Num(knots[i]) +
                          " follows " + Num(knots[i - 1]));
    }
  }
  for (int i = 0; i < kOrder; ++i) {
    if (std::abs(knots[i]) > 1e-12 || std::abs(knots[knots.size() - 1 - i] - 1.0) > 1e-12) {
      return InvalidInput("knot vector must be clamped on [0, 1]: four knots equal to 0 at the start and four equal to 1 at the end");
    }
  }
  for (size_t i = kOrder; i + kOrder < knots.size(); ++i) {
    if (!(knots[i] > 0.0 && knots[i] < 1.0)) {
      return InvalidInput("interior knot " + std::to_string(i) + " = " + Num(knots[i]) + " must lie strictly inside (0, 1)");
    }
    if (i > kOrder && !(knots[i] > knots[i - 1])) {
      return InvalidInput("interior knots must be distinct (knot " + std::to_string(i) + " repeats " + Num(knots[i]) + ")");
    }
  }
  for (int i = 0; i < kOrder; ++i) {
    knots[i] = 0.0;
    knots[knots.size() - 1 - i] = 1.0;
  }
  return BSplineBasis(std::move(knots));
}

BSplineBasis BSplineBasis::Uniform(int num_control_points) {
  const int n = std::max(kOrder, num_control_points);
  std::vector<double> knots(kOrder, 0.0);
  const int interior = n - kOrder;
  for (int i = 1; i <= interior; ++i) knots.push_back(static_cast<double>(i) / (interior + 1));
  knots.insert(knots.end(), kOrder, 1.0);
  return BSplineBasis(std::move(knots));
}

Expected<BSplineBasis> BSplineBasis::FromInteriorKnots(const std::vector<double>& interior) {
  std::vector<double> knots(kOrder, 0.0);
  knots.insert(knots.end(), interior.begin(), interior.end());
  knots.insert(knots.end(), kOrder, 1.0);
  return Create(std::move(knots));
}

std::vector<double> BSplineBasis::InteriorKnots() const {
  return std::vector<double>(knots_.begin() + kOrder, knots_.end() - kOrder);
}

int BSplineBasis::FindSpan(double s) const {
  const int n = num_control_points() - 1;  // last control point index
  if (s >= knots_[n + 1]) return n;
  if (s <= knots_[kP]) return kP;
  // Largest span index with knots[span] <= s.
  const auto it = std::upper_bound(knots_.begin() + kP, knots_.begin() + n + 2, s);
  return static_cast<int>(it - knots_.begin()) - 1;
}

BSplineBasis::Values BSplineBasis::Evaluate(double s) const {
  if (std::isnan(s)) {
    // A NaN parameter (from a solver that has gone astray) gives NaN values on the
    // first span: the NaN propagates to the caller's checks, and no index leaves
    // the control points (FindSpan would place NaN past the last span).
    Values out;
    out.value.fill(s);
    out.d1.fill(s);
    out.d2.fill(s);
    out.d3.fill(s);
    return out;
  }
  s = std::clamp(s, 0.0, 1.0);
  const int span = FindSpan(s);
  const double* U = knots_.data();
  // Piegl & Tiller A2.3 with n = 3 derivatives.
  double ndu[kOrder][kOrder];
  double left[kOrder], right[kOrder];
  ndu[0][0] = 1.0;
  for (int j = 1; j <= kP; ++j) {
    left[j] = s - U[span + 1 - j];
    right[j] = U[span + j] - s;
    double saved = 0.0;
    for (int r = 0; r < j; ++r) {
      ndu[j][r] = right[r + 1] + left[j - r];
      const double temp = ndu[r][j - 1] / ndu[j][r];
      ndu[r][j] = saved + right[r + 1] * temp;
      saved = left[j - r] * temp;
    }
    ndu[j][j] = saved;
  }
  double ders[4][kOrder];
  for (int j = 0; j <= kP; ++j) ders[0][j] = ndu[j][kP];
  double a[2][kOrder];
  for (int r = 0; r <= kP; ++r) {
    int s1 = 0, s2 = 1;
    a[0][0] = 1.0;
    for (int k = 1; k <= 3; ++k) {
      double d = 0.0;
      const int rk = r - k, pk = kP - k;
      if (r >= k) {
        a[s2][0] = a[s1][0] / ndu[pk + 1][rk];
        d = a[s2][0] * ndu[rk][pk];
      }
      const int j1 = rk >= -1 ? 1 : -rk;
      const int j2 = (r - 1 <= pk) ? k - 1 : kP - r;
      for (int j = j1; j <= j2; ++j) {
        a[s2][j] = (a[s1][j] - a[s1][j - 1]) / ndu[pk + 1][rk + j];
        d += a[s2][j] * ndu[rk + j][pk];
      }
      if (r <= pk) {
        a[s2][k] = -a[s1][k - 1] / ndu[pk + 1][r];
        d += a[s2][k] * ndu[r][pk];
      }
      ders[k][r] = d;
      std::swap(s1, s2);
    }
  }
  Values out;
  out.first = span - kP;
  for (int j = 0; j <= kP; ++j) {
    out.value[j] = ders[0][j];
    out.d1[j] = ders[1][j] * kP;
    out.d2[j] = ders[2][j] * kP * (kP - 1);
    out.d3[j] = ders[3][j] * kP * (kP - 1) * (kP - 2);
  }
  return out;
}

double BSplineBasis::ArgMaxOfBasis(int i) const {
  // Basis i is supported on [knots[i], knots[i + 4]].
  const double lo = knots_[i], hi = knots_[i + kOrder];
  const auto value_at = [this, i](double s) {
    const Values v = Evaluate(s);
    const int k = i - v.first;
    return (k >= 0 && k < kOrder) ? v.value[k] : 0.0;
  };
  double best_s = lo, best = -1.0;
  const int samples = 64;
  for (int k = 0; k <= samples; ++k) {
    const double s = lo + (hi - lo) * k / samples;
    const double v = value_at(s);
    if (v > best) {
      best = v;
      best_s = s;
    }
  }
  // Golden-section refinement around the best sample (the basis is unimodal).
  double a = std::max(lo, best_s - (hi - lo) / samples), b = std::min(hi, best_s + (hi - lo) / samples);
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  for (int it = 0; it < 40; ++it) {
    const double c = b - g * (b - a), d = a + g * (b - a);
    if (value_at(c) >= value_at(d)) {
      b = d;
    } else {
      a = c;
    }
  }
  return 0.5 * (a + b);
}

Eigen::MatrixXd BSplineBasis::SecondDerivativeGram() const {
  const int n = num_control_points();
  Eigen::MatrixXd gram = Eigen::MatrixXd::Zero(n, n);
  // N'' is linear on each knot span, so two-point Gauss-Legendre is exact.
  const double g = 0.5 / std::sqrt(3.0);
  for (size_t k = kP; k + kP + 1 < knots_.size(); ++k) {
    const double a = knots_[k], b = knots_[k + 1];
    if (!(b > a)) continue;
    for (double offset : {0.5 - g, 0.5 + g}) {
      const double s = a + (b - a) * offset;
      const Values v = Evaluate(s);
      const double w = 0.5 * (b - a);
      for (int i = 0; i < kOrder; ++i) {
        for (int j = 0; j < kOrder; ++j) gram(v.first + i, v.first + j) += w * v.d2[i] * v.d2[j];
      }
    }
  }
  return gram;
}

void CombineControlPoints(const BSplineBasis::Values& v, const Eigen::MatrixXd& control_points, Eigen::VectorXd* q,
                          Eigen::VectorXd* dq, Eigen::VectorXd* ddq, Eigen::VectorXd* dddq) {
  const int n = static_cast<int>(control_points.cols());
  if (q) q->setZero(n);
  if (dq) dq->setZero(n);
  if (ddq) ddq->setZero(n);
  if (dddq) dddq->setZero(n);
  for (int k = 0; k < BSplineBasis::kOrder; ++k) {
    const auto row = control_points.row(v.first + k).transpose();
    if (q) *q += v.value[k] * row;
    if (dq) *dq += v.d1[k] * row;
    if (ddq) *ddq += v.d2[k] * row;
    if (dddq) *dddq += v.d3[k] * row;
  }
}

void JointPath::Evaluate(double s, Eigen::VectorXd* q, Eigen::VectorXd* dq, Eigen::VectorXd* ddq,
                         Eigen::VectorXd* dddq) const {
  CombineControlPoints(basis.Evaluate(s), control_points, q, dq, ddq, dddq);
}

Eigen::VectorXd JointPath::Position(double s) const {
  Eigen::VectorXd q;
  Evaluate(s, &q);
  return q;
}

CollocationBasis CollocationBasis::Create(const BSplineBasis& basis, const std::vector<double>& s) {
  CollocationBasis out;
  out.s = s;
  out.values.reserve(s.size());
  for (double si : s) out.values.push_back(basis.Evaluate(si));
  return out;
}

void CollocationBasis::Evaluate(const Eigen::MatrixXd& control_points, int i, Eigen::VectorXd* q,
                                Eigen::VectorXd* dq, Eigen::VectorXd* ddq) const {
  CombineControlPoints(values[i], control_points, q, dq, ddq, nullptr);
}

std::vector<double> UniformParameters(int m) {
  std::vector<double> s(std::max(2, m));
  for (size_t i = 0; i < s.size(); ++i) s[i] = static_cast<double>(i) / (s.size() - 1);
  return s;
}

}  // namespace sketchmimic
