// The jerk-limited time scaling's profile: the squared path speed x(s) = sd^2
// as a C1 function of s on a uniform grid of K segments (K >= 4).
//
// Interior segments m = 2..K-1 are a uniform quadratic B-spline with
// coefficients c_1..c_K; on segment m, with lambda = (s - (m-1) h) / h,
//   x   = c_{m-1} (1-lambda)^2 / 2 + c_m (-2 lambda^2 + 2 lambda + 1) / 2 + c_{m+1} lambda^2 / 2,
//   x'  = (-c_{m-1} (1-lambda) + c_m (1 - 2 lambda) + c_{m+1} lambda) / h,
//   x'' = (c_{m-1} - 2 c_m + c_{m+1}) / h^2,
// so sdd = x'/2 is continuous and sddd = x'' sqrt(x) / 2 is bounded. A
// profile that starts at rest with zero acceleration cannot be a quadratic
// near s = 0 (x = a s^2 never leaves rest in finite time), so the first and
// last segments are constant-path-jerk patches, s(t) = sddd t^3 / 6:
//   x = x_h lambda^(4/3)  on segment 1, with x_h = 3 c_1,
// joined C1 to the spline by c_2 = 5 c_1 (and mirrored on segment K with
// c_{K-1} = 5 c_K). The patch lasts 3 h / sqrt(x_h) and has
// sddd = (2/9) x_h^(3/2) / h^2.
//
// The free parameters are c_1, c_3..c_{K-2}, c_K (K - 2 of them); every
// velocity, acceleration and torque limit at a point of the grid is linear in
// them and touches at most three consecutive ones. Segment times of the
// spline part are integrated by composite Gauss-Legendre quadrature, here
// and in the solver alike.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

namespace sketchmimic {

/// The smallest K a smooth profile has (two patches and two spline segments).
inline constexpr int kMinSmoothSegments = 4;

/// The quadrature rule on [0, 1] used for every segment time: 8-point
/// Gauss-Legendre on each half (exact to ~1e-10 relative even where x
/// changes tenfold within a segment).
struct ProfileQuadrature {
  static constexpr int kPoints = 16;
  static const std::array<double, kPoints>& Nodes();
  static const std::array<double, kPoints>& Weights();
};

/// Where coefficient c_i (1-based, 1..K) comes from among the K - 2 free
/// parameters: c_i = multiplier * v[var].
struct CoefficientSource {
  int var = 0;
  double multiplier = 1.0;
};
CoefficientSource SourceOfCoefficient(int i, int segments);

/// Weights of x, x' and x'' on (c_{m-1}, c_m, c_{m+1}) at lambda in an
/// interior segment of width h.
struct SplineWeights {
  std::array<double, 3> x{}, dx{}, ddx{};
};
SplineWeights InteriorWeights(double lambda, double h);

/// x, sd, sdd and sddd of a profile at one place.
struct ProfileValue {
  double x = 0.0, sd = 0.0, sdd = 0.0, sddd = 0.0;
};

class SmoothProfile {
 public:
  SmoothProfile() = default;
  /// From the K - 2 free parameters (negative values count as 0).
  static SmoothProfile FromFree(const std::vector<double>& free, int segments);
  /// From all K coefficients; c_2 and c_{K-1} are set from c_1 and c_K.
  explicit SmoothProfile(std::vector<double> coefficients);

  int segments() const { return static_cast<int>(c_.size()); }
  double ds() const { return 1.0 / segments(); }
  bool empty() const { return c_.size() < static_cast<size_t>(kMinSmoothSegments); }
  /// c_1..c_K (index 0..K-1).
  const std::vector<double>& coefficients() const { return c_; }
  /// The free parameters c_1, c_3..c_{K-2}, c_K.
  std::vector<double> Free() const;

  /// Values at (segment 1..K, lambda in [0, 1]).
  ProfileValue At(int segment, double lambda) const;
  /// Time to cross a segment (infinite if it is at rest).
  double SegmentTime(int segment) const;
  /// Time from the start of a segment to lambda in it (the 8-point rule on
  /// each eighth of it; the end patches in closed form).
  double TimeInSegment(int segment, double lambda) const;
  /// The lambda reached after time tau in a segment (inverse of TimeInSegment).
  double LambdaAfter(int segment, double tau) const;

  /// The same profile with every x scaled by f (velocities by sqrt f,
  /// accelerations by f, jerks by f^(3/2)).
  SmoothProfile Scaled(double f) const;
  /// Tabulates each segment's time and speed at lambda = j/8 so that
  /// LambdaAfter starts Newton's method next to its answer, from a cubic
  /// interpolation of lambda(tau), and integrates only from the table's
  /// node before it (TimeScaling does this once).
  void BuildTimeTables();

 private:
  static constexpr int kTableSize = 9;
  struct TimeTable {
    std::array<double, kTableSize> t{};   ///< TimeInSegment at lambda = j/8.
    std::array<double, kTableSize> sd{};  ///< The path speed there.
  };
  std::vector<TimeTable> tables_;
  /// The 8-point rule on [j/8, lambda] of interior segment m.
  double TimeInEighth(int m, int j, double lambda) const;
  double Coefficient(int i) const { return c_[i - 1]; }  // 1-based
  std::vector<double> c_;
};

}  // namespace sketchmimic
