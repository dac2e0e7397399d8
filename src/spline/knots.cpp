#include "spline/knots.hpp"

#include <algorithm>
#include <cmath>

namespace sketchmimic {

std::vector<double> KnotGoodness(const SampledCurves& curves, double h, double epsilon, int samples) {
  samples = std::max(samples, 3);
  std::vector<double> kappa(samples, 0.0);
  for (int i = 0; i < samples; ++i) {
    // Keep the stencil inside [0, 1] near the ends.
    const double s = std::clamp(static_cast<double>(i) / (samples - 1), h, 1.0 - h);
    double value = 0.0;
    for (int k = 0; k < curves.num_curves(); ++k) {
      const Eigen::Vector3d d2 =
          (curves.PositionAt(k, s + h) + curves.PositionAt(k, s - h) - 2.0 * curves.PositionAt(k, s)) / (h * h);
      value += curves.weights[k] * d2.norm();
    }
    kappa[i] = value;
  }
  double mean = 0.0;
  for (double v : kappa) mean += v;
  mean /= samples;
  std::vector<double> g(samples);
  for (int i = 0; i < samples; ++i) g[i] = (1.0 - epsilon) * (mean > 0.0 ? kappa[i] / mean : 1.0) + epsilon;
  return g;
}

double DefaultKnotStep(const SampledCurves& curves, int num_control_points) {
  // Noise: RMS distance of each node from the midpoint of its neighbours;
  // for white noise of deviation sigma that RMS is sqrt(1.5) sigma.
  const auto& s = curves.nodes;
  double total_length = 0.0, sum = 0.0;
  int count = 0;
  for (int k = 0; k < curves.num_curves(); ++k) {
    total_length += curves.weights[k] * curves.Length(k);
    for (size_t j = 1; j + 1 < s.size(); ++j) {
      const Eigen::Vector3d mid = 0.5 * (curves.PositionAt(k, s[j - 1]) + curves.PositionAt(k, s[j + 1]));
      sum += curves.weights[k] * (curves.PositionAt(k, s[j]) - mid).squaredNorm();
      ++count;
    }
  }
  double weight_sum = 0.0;
  for (double w : curves.weights) weight_sum += w;
  const double sigma = count > 0 ? std::sqrt(sum / count / 1.5) : 0.0;
  const double length = total_length / std::max(weight_sum, 1e-12);
  const double intervals = std::max(1, num_control_points - 3);
  const double h = length > 0.0 ? 2.0 * sigma / length : 0.0;
  return std::clamp(h, 1e-3, 0.5 / intervals);
}

BSplineBasis CurvatureBasedBasis(const SampledCurves& curves, int num_control_points,
                                 const KnotOptions& options) {
  num_control_points = std::max(num_control_points, BSplineBasis::kOrder);
  const int intervals = num_control_points - 3;
  if (intervals <= 1) return BSplineBasis::Uniform(num_control_points);
  const double h = options.step > 0.0 ? options.step : DefaultKnotStep(curves, num_control_points);
  const int samples = std::max(options.samples, 4 * intervals);
  const std::vector<double> g = KnotGoodness(curves, h, std::clamp(options.epsilon, 0.0, 1.0), samples);
  // Cumulative sum G(s) by the trapezoid rule.
  std::vector<double> cumulative(samples, 0.0);
  for (int i = 1; i < samples; ++i) cumulative[i] = cumulative[i - 1] + 0.5 * (g[i] + g[i - 1]);
  const double total = cumulative.back();
  std::vector<double> interior;
  for (int r = 1; r < intervals; ++r) {
    const double target = total * r / intervals;
    const size_t hi = static_cast<size_t>(std::lower_bound(cumulative.begin(), cumulative.end(), target) - cumulative.begin());
    const size_t lo = hi == 0 ? 0 : hi - 1;
    const double span = cumulative[hi] - cumulative[lo];
    const double w = span > 0.0 ? (target - cumulative[lo]) / span : 0.0;
    interior.push_back((lo + w * (hi - lo)) / (samples - 1));
  }
  // Keep knots apart: at least a quarter of the uniform spacing.
  const double min_gap = 0.25 / intervals;
  for (size_t i = 0; i < interior.size(); ++i) {
    const double prev = i == 0 ? 0.0 : interior[i - 1];
    interior[i] = std::max(interior[i], prev + min_gap);
  }
  for (size_t i = interior.size(); i-- > 0;) {
    const double next = i + 1 == interior.size() ? 1.0 : interior[i + 1];
    interior[i] = std::min(interior[i], next - min_gap);
  }
  auto basis = BSplineBasis::FromInteriorKnots(interior);
  return basis.ok() ? *basis : BSplineBasis::Uniform(num_control_points);
}

}  // namespace sketchmimic
