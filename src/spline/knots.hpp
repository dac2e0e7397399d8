// Curvature-based knot allocation (paper IV-B, eq. 6 and Fig. 4).
#pragma once

#include <vector>

#include "spline/bspline.hpp"
#include "spline/sampled_curve.hpp"

namespace sketchmimic {

struct KnotOptions {
  /// Share of uniform (arc-length) allocation: 0 = curvature only, 1 = uniform.
  double epsilon = 0.3;
  /// Finite-difference step h in s; 0 picks about twice the sketch's noise
  /// (estimated from its samples), kept within [1e-3, half a knot interval].
  double step = 0.0;
  /// Samples of g(s) used to build its cumulative sum.
  int samples = 2000;

  bool operator==(const KnotOptions& other) const = default;
};

/// The goodness g(s) = (1 - eps) kappa(s) / mean(kappa) + eps at `samples`
/// uniform parameters, where kappa is the weighted norm of the second
/// difference (x(s+h) + x(s-h) - 2x(s)) / h^2 of the curves. Normalizing by
/// the mean makes eps the share of uniform allocation, whatever the units.
std::vector<double> KnotGoodness(const SampledCurves& curves, double h, double epsilon, int samples);

/// Noise-based default step h (about twice the typical node noise, in s units).
double DefaultKnotStep(const SampledCurves& curves, int num_control_points);

/// Interior knots at equal divisions of the cumulative goodness, for a clamped
/// cubic spline with num_control_points control points (>= 4). Knots are kept
/// at least a quarter of the uniform spacing apart.
BSplineBasis CurvatureBasedBasis(const SampledCurves& curves, int num_control_points,
                                 const KnotOptions& options = {});

}  // namespace sketchmimic
