// Clamped B-splines on [0, 1] and joint paths built from them.
//
// A clamped cubic spline with n_cp control points has the knot vector
// {0,0,0,0, k_1, ..., k_{n_cp-4}, 1,1,1,1}; the path starts at the first
// control point and ends at the last. The basis is evaluated with the
// Cox-de Boor recursion together with its first and second derivatives
// (Piegl & Tiller, The NURBS Book, algorithm A2.3).
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "core/status.hpp"

namespace sketchmimic {

class BSplineBasis {
 public:
  static constexpr int kDegree = 3;
  static constexpr int kOrder = kDegree + 1;

  /// Nonzero basis functions at one parameter value: indices first..first+3.
  struct Values {
    int first = 0;
    std::array<double, kOrder> value{};   ///< N_i(s)
    std::array<double, kOrder> d1{};      ///< dN_i/ds
    std::array<double, kOrder> d2{};      ///< d2N_i/ds2
    std::array<double, kOrder> d3{};      ///< d3N_i/ds3 (constant within a knot span)
  };

  BSplineBasis() = default;
  /// Validates a full clamped cubic knot vector on [0, 1] (non-decreasing,
  /// 4 repeated end knots, at least 8 knots, interior knots strictly inside).
  static Expected<BSplineBasis> Create(std::vector<double> knots);
  /// Uniform interior knots for n_cp >= 4 control points.
  static BSplineBasis Uniform(int num_control_points);
  /// Clamped knot vector from interior knots (strictly increasing in (0, 1)).
  static Expected<BSplineBasis> FromInteriorKnots(const std::vector<double>& interior);

  int num_control_points() const { return static_cast<int>(knots_.size()) - kOrder; }
  const std::vector<double>& knots() const { return knots_; }
  /// Interior knots (excluding the repeated end knots).
  std::vector<double> InteriorKnots() const;

  /// Index of the knot span containing s (s clamped to [0, 1]).
  int FindSpan(double s) const;
  Values Evaluate(double s) const;
  /// The parameter where basis function i is largest (found by sampling and refinement).
  double ArgMaxOfBasis(int i) const;

  /// Gram matrix H_ab = integral over [0,1] of N_a''(s) N_b''(s) ds (exact;
  /// banded, n_cp x n_cp), so that integral ||p''||^2 = sum_j P_j^T H P_j.
  Eigen::MatrixXd SecondDerivativeGram() const;

 private:
  explicit BSplineBasis(std::vector<double> knots) : knots_(std::move(knots)) {}
  std::vector<double> knots_;
};

/// A joint-space path p(s; P) = sum_i P_i N_i(s), s in [0, 1].
/// control_points is n_cp x nq: row i is control point i (a configuration).
struct JointPath {
  BSplineBasis basis;
  Eigen::MatrixXd control_points;

  int nq() const { return static_cast<int>(control_points.cols()); }
  /// Any of q, dq (= dp/ds), ddq (= d2p/ds2), dddq (= d3p/ds3) may be null.
  void Evaluate(double s, Eigen::VectorXd* q, Eigen::VectorXd* dq = nullptr, Eigen::VectorXd* ddq = nullptr,
                Eigen::VectorXd* dddq = nullptr) const;
  Eigen::VectorXd Position(double s) const;
};

/// p and its first three derivatives at one parameter from its basis values; any output may be null.
void CombineControlPoints(const BSplineBasis::Values& values, const Eigen::MatrixXd& control_points,
                          Eigen::VectorXd* q, Eigen::VectorXd* dq, Eigen::VectorXd* ddq,
                          Eigen::VectorXd* dddq = nullptr);

/// Basis values precomputed at a fixed set of parameters (collocation points).
struct CollocationBasis {
  std::vector<double> s;
  std::vector<BSplineBasis::Values> values;

  static CollocationBasis Create(const BSplineBasis& basis, const std::vector<double>& s);
  /// q(s_i) = sum over the 4 nonzero basis functions; any output may be null.
  void Evaluate(const Eigen::MatrixXd& control_points, int i, Eigen::VectorXd* q, Eigen::VectorXd* dq = nullptr,
                Eigen::VectorXd* ddq = nullptr) const;
};

/// Uniformly spaced parameters 0, 1/(m-1), ..., 1.
std::vector<double> UniformParameters(int m);

}  // namespace sketchmimic
