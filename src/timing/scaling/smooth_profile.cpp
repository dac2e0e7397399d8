#include "timing/scaling/smooth_profile.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sketchmimic {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Gauss-Legendre abscissae and weights on [-1, 1], positive half.
constexpr double kXi[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267, 0.9602898564975363};
constexpr double kW[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};

// Composite rule: 8-point Gauss-Legendre on each half of [0, 1] (16 nodes).
std::array<double, 16> MakeNodes() {
  std::array<double, 16> n{};
  for (int half = 0; half < 2; ++half) {
    for (int i = 0; i < 4; ++i) {
      n[8 * half + 3 - i] = 0.5 * (half + 0.5 * (1.0 - kXi[i]));
      n[8 * half + 4 + i] = 0.5 * (half + 0.5 * (1.0 + kXi[i]));
    }
  }
  return n;
}

std::array<double, 16> MakeWeights() {
  std::array<double, 16> w{};
  for (int half = 0; half < 2; ++half) {
    for (int i = 0; i < 4; ++i) w[8 * half + 3 - i] = w[8 * half + 4 + i] = 0.25 * kW[i];
  }
  return w;
}

}  // namespace

const std::array<double, ProfileQuadrature::kPoints>& ProfileQuadrature::Nodes() {
  static const std::array<double, kPoints> nodes = MakeNodes();
  return nodes;
}

const std::array<double, ProfileQuadrature::kPoints>& ProfileQuadrature::Weights() {
  static const std::array<double, kPoints> weights = MakeWeights();
  return weights;
}

CoefficientSource SourceOfCoefficient(int i, int k) {
  if (i <= 1) return {0, 1.0};
  if (i == 2) return {0, 5.0};
  if (i >= k) return {k - 3, 1.0};
  if (i == k - 1) return {k - 3, 5.0};
  return {i - 2, 1.0};
}

SplineWeights InteriorWeights(double lambda, double h) {
  SplineWeights w;
  const double l = lambda, m = 1.0 - lambda;
  w.x = {0.5 * m * m, 0.5 * (-2.0 * l * l + 2.0 * l + 1.0), 0.5 * l * l};
  w.dx = {-m / h, (1.0 - 2.0 * l) / h, l / h};
  const double h2 = h * h;
  w.ddx = {1.0 / h2, -2.0 / h2, 1.0 / h2};
  return w;
}

SmoothProfile::SmoothProfile(std::vector<double> coefficients) : c_(std::move(coefficients)) {
  for (double& c : c_) c = std::max(0.0, c);
  const int k = segments();
  if (k >= kMinSmoothSegments) {
    c_[1] = 5.0 * c_[0];
    c_[k - 2] = 5.0 * c_[k - 1];
  }
}

void SmoothProfile::BuildTimeTables() {
  std::vector<TimeTable> tables(segments());
  for (int m = 1; m <= segments(); ++m) {
    TimeTable& table = tables[m - 1];
    for (int j = 0; j < kTableSize; ++j) {
      const double lambda = static_cast<double>(j) / (kTableSize - 1);
      const bool patch = m == 1 || m == segments();
      table.t[j] = patch || j == 0 ? TimeInSegment(m, lambda)
                                   : table.t[j - 1] + TimeInEighth(m, j - 1, lambda);  // what TimeInSegment sums
      table.sd[j] = At(m, lambda).sd;
    }
  }
  tables_ = std::move(tables);
}

double SmoothProfile::TimeInEighth(int m, int j, double lambda) const {
  constexpr double kStep = 1.0 / (kTableSize - 1);
  const double from = j * kStep;
  if (!(lambda > from)) return 0.0;
  const double a = c_[m - 2], b = c_[m - 1], d = c_[m];
  const double p0 = 0.5 * (a + b), p1 = b - a, p2 = 0.5 * (a - 2.0 * b + d);
  const auto x_at = [&](double mu) { return p0 + mu * (p1 + mu * p2); };
  const double half = 0.5 * (lambda - from), mid = from + half;
  double sum = 0.0;
  for (int q = 0; q < 4; ++q) {
    const double x1 = x_at(mid - half * kXi[q]), x2 = x_at(mid + half * kXi[q]);
    if (!(x1 > 0.0 && x2 > 0.0)) return kInf;
    sum += kW[q] * (1.0 / std::sqrt(x1) + 1.0 / std::sqrt(x2));
  }
  return ds() * half * sum;
}

SmoothProfile SmoothProfile::FromFree(const std::vector<double>& free, int k) {
  std::vector<double> c(std::max(k, 0), 0.0);
  for (int i = 1; i <= k; ++i) {
    const CoefficientSource src = SourceOfCoefficient(i, k);
    if (src.var < static_cast<int>(free.size())) c[i - 1] = src.multiplier * std::max(0.0, free[src.var]);
  }
  return SmoothProfile(std::move(c));
}

std::vector<double> SmoothProfile::Free() const {
  const int k = segments();
  std::vector<double> v(std::max(k - 2, 0), 0.0);
  for (int i = 1; i <= k; ++i) {
    const CoefficientSource src = SourceOfCoefficient(i, k);
    if (src.multiplier == 1.0 && src.var < static_cast<int>(v.size())) v[src.var] = c_[i - 1];
  }
  return v;
}

ProfileValue SmoothProfile::At(int m, double lambda) const {
  ProfileValue v;
  const int k = segments();
  if (empty()) return v;
  m = std::clamp(m, 1, k);
  lambda = std::clamp(lambda, 0.0, 1.0);
  const double h = ds();
  if (m == 1 || m == k) {
    const double c = m == 1 ? c_[0] : c_[k - 1];
    const double r = m == 1 ? lambda : 1.0 - lambda;  // distance from the rest end, in segments
    const double xh = 3.0 * c;
    const double cbrt_r = std::cbrt(r);
    v.x = xh * r * cbrt_r;
    v.sd = std::sqrt(xh) * cbrt_r * cbrt_r;
    v.sdd = (m == 1 ? 2.0 : -2.0) * c * cbrt_r / h;
    v.sddd = (2.0 / 9.0) * xh * std::sqrt(xh) / (h * h);
    return v;
  }
  const SplineWeights w = InteriorWeights(lambda, h);
  double x = 0.0, dx = 0.0, ddx = 0.0;
  for (int j = 0; j < 3; ++j) {
    const double c = Coefficient(m - 1 + j);
    x += w.x[j] * c;
    dx += w.dx[j] * c;
    ddx += w.ddx[j] * c;
  }
  v.x = std::max(0.0, x);
  v.sd = std::sqrt(v.x);
  v.sdd = 0.5 * dx;
  v.sddd = 0.5 * ddx * v.sd;
  return v;
}

double SmoothProfile::SegmentTime(int m) const { return TimeInSegment(m, 1.0); }

double SmoothProfile::TimeInSegment(int m, double lambda) const {
  const int k = segments();
  if (empty()) return 0.0;
  m = std::clamp(m, 1, k);
  lambda = std::clamp(lambda, 0.0, 1.0);
  if (lambda == 0.0) return 0.0;
  const double h = ds();
  if (m == 1 || m == k) {
    const double xh = 3.0 * (m == 1 ? c_[0] : c_[k - 1]);
    if (!(xh > 0.0)) return kInf;
    const double scale = 3.0 * h / std::sqrt(xh);
    return m == 1 ? scale * std::cbrt(lambda) : scale * (1.0 - std::cbrt(1.0 - lambda));
  }
  // The 8-point rule on each eighth of the segment up to lambda (the eighths
  // before it from the table when there is one): LambdaAfter inverts
  // exactly this, so the time is continuous across the table's nodes. (The
  // 16-point rule over [0, lambda] it replaces disagreed with that by 1e-4
  // where the path speed rises fifty-fold within a segment, a crawl a pose
  // pin asks for: the sampled velocities then jumped at every eighth.)
  constexpr int kEighths = kTableSize - 1;
  const int j = std::min(static_cast<int>(lambda * kEighths), kEighths - 1);
  double t = 0.0;
  if (static_cast<int>(tables_.size()) == k) {
    t = tables_[m - 1].t[j];
  } else {
    for (int e = 0; e < j; ++e) t += TimeInEighth(m, e, static_cast<double>(e + 1) / kEighths);
  }
  return t + TimeInEighth(m, j, lambda);
}

double SmoothProfile::LambdaAfter(int m, double tau) const {
  const int k = segments();
  if (empty() || !(tau > 0.0)) return 0.0;
  m = std::clamp(m, 1, k);
  const double total = SegmentTime(m);
  if (!std::isfinite(total)) return 0.0;
  if (tau >= total) return 1.0;
  const double h = ds();
  if (m == 1 || m == k) {
    const double xh = 3.0 * (m == 1 ? c_[0] : c_[k - 1]);
    const double u = tau * std::sqrt(xh) / (3.0 * h);  // in [0, 1)
    return m == 1 ? u * u * u : 1.0 - std::pow(1.0 - u, 3.0);
  }
  // Safeguarded Newton on T(lambda) = tau, dT/dlambda = h / sd.
  double lo = 0.0, hi = 1.0, lambda = tau / total;
  if (static_cast<int>(tables_.size()) != segments()) {
    for (int it = 0; it < 50; ++it) {
      const double f = TimeInSegment(m, lambda) - tau;
      if (std::abs(f) <= 1e-13 * total) break;
      (f > 0.0 ? hi : lo) = lambda;
      const double sd = At(m, lambda).sd;
      double next = sd > 0.0 ? lambda - f * sd / h : 0.5 * (lo + hi);
      if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
      if (std::abs(next - lambda) <= 1e-15) break;
      lambda = next;
    }
    return lambda;
  }
  // From the table: the time and speed at lambda = j/8 bracket tau; lambda(tau)
  // is interpolated by the cubic with those slopes (dlambda/dtau = sd / h),
  // and T(lambda) = T(lambda_j) + the 8-point rule from lambda_j, an eighth of
  // the segment at most (more accurate than the 16-point rule over it all).
  const TimeTable& table = tables_[m - 1];
  int j = 0;
  while (j + 2 < kTableSize && table.t[j + 1] <= tau) ++j;
  constexpr double kStep = 1.0 / (kTableSize - 1);
  lo = j * kStep;
  hi = (j + 1) * kStep;
  const double span = table.t[j + 1] - table.t[j];
  if (span > 0.0) {
    const double u = std::clamp((tau - table.t[j]) / span, 0.0, 1.0), u2 = u * u, u3 = u2 * u;
    const double m0 = span * table.sd[j] / h, m1 = span * table.sd[j + 1] / h;
    lambda = (2.0 * u3 - 3.0 * u2 + 1.0) * lo + (u3 - 2.0 * u2 + u) * m0 + (-2.0 * u3 + 3.0 * u2) * hi +
             (u3 - u2) * m1;
    if (!(lambda > lo && lambda < hi)) lambda = lo + u * (hi - lo);
  } else {
    lambda = 0.5 * (lo + hi);
  }
  const double a = c_[m - 2], b = c_[m - 1], d = c_[m];
  const double p0 = 0.5 * (a + b), p1 = b - a, p2 = 0.5 * (a - 2.0 * b + d);
  const auto x_at = [&](double mu) { return p0 + mu * (p1 + mu * p2); };
  for (int it = 0; it < 50; ++it) {
    const double f = table.t[j] + TimeInEighth(m, j, lambda) - tau;
    if (!std::isfinite(f)) return lambda;
    if (std::abs(f) <= 1e-13 * total) break;
    (f > 0.0 ? hi : lo) = lambda;
    const double x = x_at(lambda);
    double next = x > 0.0 ? lambda - f * std::sqrt(x) / h : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - lambda) <= 1e-15) break;
    lambda = next;
  }
  return lambda;
}

SmoothProfile SmoothProfile::Scaled(double f) const {
  std::vector<double> c = c_;
  for (double& v : c) v *= f;
  return SmoothProfile(std::move(c));
}

}  // namespace sketchmimic
