// Reachability's backward pass finds each controllable set's end by Newton
// steps on the binding rows (the bisection it replaced stays as its
// fallback): the time-optimal profile must be the bisection's, on the rows
// of real paths with torque limits.
#include "timing/solvers/reachability.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "solve/sketch_solver.hpp"
#include "support/examples.hpp"
#include "support/test_support.hpp"

namespace sketchmimic {
namespace {

// The interval of y at node i given y at node i - 1 (segment i's rows), as
// the method defines it.
std::pair<double, double> Interval(const PiecewiseRows& rows, int segment, double y_prev, double cap) {
  double lo = 0.0, hi = cap;
  for (const BarrierRow& row : rows.rows()) {
    const int s = row.next >= 0 ? row.next + 1 : (row.prev >= 0 ? row.prev + 2 : -1);
    if (s != segment) continue;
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

// The time-optimal profile with every controllable set's end bisected.
Eigen::VectorXd BisectedTimeOptimal(const PiecewiseRows& rows) {
  const int k = rows.segments();
  std::vector<double> controllable(k + 1, 0.0);
  for (int i = k - 1; i >= 1; --i) {
    const double cap = i + 1 == k ? 0.0 : controllable[i + 1];
    const auto feasible = [&](double y) {
      const auto [lo, hi] = Interval(rows, i + 1, y, cap);
      return lo <= hi + 1e-12 * std::max(1.0, hi);
    };
    double hi = rows.node_upper()[i];
    if (!std::isfinite(hi)) {
      hi = 1.0;
      while (feasible(hi) && hi < 1e12) hi *= 4.0;
    }
    if (feasible(hi)) {
      controllable[i] = hi;
      continue;
    }
    double lo = 0.0;
    for (int it = 0; it < 200 && hi - lo > 1e-15 * hi; ++it) (feasible(0.5 * (lo + hi)) ? lo : hi) = 0.5 * (lo + hi);
    controllable[i] = lo;
  }
  Eigen::VectorXd y(k - 1);
  double prev = 0.0;
  for (int i = 1; i < k; ++i) {
    const double hi = Interval(rows, i, prev, controllable[i]).second;  // the forward pass takes the top
    y[i - 1] = prev = std::max(hi, 0.0);
  }
  return y;
}

void ExpectSameAsBisection(const testing::Example& ex, int control_points, int segments) {
  const auto model = std::make_shared<const RobotModel>(WithoutJerkLimits(*ex.model));
  GeometricOptions options;
  options.control_points = control_points;
  auto fitted = FitPath(*model, ex.targets, *ex.param, options);
  ASSERT_TRUE(fitted.ok()) << fitted.status().message();
  auto rows = PiecewiseRows::Create(model, fitted->path, segments, 1.0, true);
  ASSERT_TRUE(rows.ok()) << rows.status().message();
  Reachability reach(*rows);
  const Eigen::VectorXd fast = reach.TimeOptimal();
  const Eigen::VectorXd reference = BisectedTimeOptimal(*rows);
  ASSERT_EQ(fast.size(), reference.size());
  int binding = 0;
  for (int i = 0; i < fast.size(); ++i) {
    EXPECT_NEAR(fast[i], reference[i], 1e-10 * std::max(1.0, reference[i])) << "node " << i + 1;
    if (reference[i] < rows->node_upper()[i + 1] * (1.0 - 1e-9)) ++binding;
  }
  EXPECT_GT(binding, fast.size() / 4) << "the rows, not the velocity box, bind at many nodes";
}

TEST(Reachability, NewtonsControllableSetsAreTheBisectionsOnPlanar4) {
  ExpectSameAsBisection(testing::Planar4Loops(), 16, 300);
}

TEST(Reachability, NewtonsControllableSetsAreTheBisectionsOnTheTx90l) {
  ExpectSameAsBisection(testing::Tx90lHello(), 32, 500);
}

}  // namespace
}  // namespace sketchmimic
