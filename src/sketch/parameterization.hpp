// The common parameter s in [0, 1] of one or several sketches that share one
// clock (the paper's arc-length parameterization t_x(s), eq. 3).
//
// One sketch: s is its normalized arc length. Several sketches (e.g. hands,
// head and pelvis of a golf swing): s advances with the weighted sum of the
// points' path lengths, so that every point is compared at the same sketch
// time. A tiny share of elapsed time (1e-3 of the average rate) is mixed in so
// that t_x(s) stays strictly increasing through pauses.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/status.hpp"
#include "sketch/sketch.hpp"
#include "spline/sampled_curve.hpp"

namespace sketchmimic {

class SketchParameterization {
 public:
  /// Sketches must be valid and overlap in time; the common span is used.
  static Expected<SketchParameterization> Create(const std::vector<const Sketch*>& sketches,
                                                 const std::vector<double>& weights);

  int num_sketches() const { return curves_.num_curves(); }
  /// T_f: length of the common time span (seconds).
  double duration() const { return t_.back() - t_.front(); }
  double start_time() const { return t_.front(); }
  /// t_x(s) - start: sketch time at parameter s, in [0, T_f].
  double TimeAt(double s) const;
  /// Average dt_x/ds over [s - h/2, s + h/2] (clamped to [0, 1]).
  double AverageTimeDerivative(double s, double h) const;
  /// Parameter at a sketch time (inverse of TimeAt), time relative to the start.
  double ParameterAtTime(double time) const;
  /// x_k(t_x(s)).
  Eigen::Vector3d PositionAt(int k, double s) const;
  /// Arc length of sketch k over the common span.
  double Length(int k) const;
  /// Grid of nodes (s_j, t_j) the parameterization interpolates.
  const std::vector<double>& nodes_s() const { return curves_.nodes; }
  const std::vector<double>& nodes_t() const { return t_; }
  const std::vector<double>& weights() const { return curves_.weights; }
  /// The sketches as curves over s (what knot placement works on).
  const SampledCurves& curves() const { return curves_; }

 private:
  SampledCurves curves_;      ///< x_k(t_x(s_j)) at the nodes s_j.
  std::vector<double> t_;     ///< t_j at the nodes.
};

}  // namespace sketchmimic
