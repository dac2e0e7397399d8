// Editing a stroke after drawing it (issue 14): a move keeps the timing and
// fades out along the stroke; a re-timing keeps the shape and puts each
// handle's point at its new time.
#include "sketch/stroke_edit.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace sketchmimic {
namespace {

// A quarter circle of radius 1 m drawn in 2 s, slow then fast (t ~ s^2).
Sketch Arc() {
  Sketch s;
  for (int k = 0; k <= 100; ++k) {
    const double u = k / 100.0;
    s.t.push_back(2.0 * std::sqrt(u) + 1e-3 * k);
    s.x.push_back(Eigen::Vector3d(std::cos(0.5 * M_PI * u), 0.0, std::sin(0.5 * M_PI * u)));
  }
  return s;
}

TEST(StrokeEdit, AMoveKeepsTheTimingAndFadesAlongTheStroke) {
  const Sketch s = Arc();
  const Eigen::Vector3d delta(0.0, 0.0, 0.1);
  const Sketch moved = MoveStrokeSamples(s, 50, delta, 0.1);
  EXPECT_EQ(moved.t, s.t) << "the timing is kept";
  EXPECT_TRUE((moved.x[50] - s.x[50]).isApprox(delta)) << "the grabbed sample moves by the drag";
  const std::vector<double> arc = ArcLengths(s);
  for (int k = 0; k <= 100; ++k) {
    const double d = std::abs(arc[k] - arc[50]), w = std::exp(-(d / 0.1) * (d / 0.1));
    EXPECT_NEAR((moved.x[k] - s.x[k]).norm(), w > 1e-6 ? 0.1 * w : 0.0, 1e-9) << k;
  }
  EXPECT_EQ(moved.x.front(), s.x.front()) << "far samples stay";
  EXPECT_EQ(MoveStrokeSamples(s, 10, delta, 0.0).x[11], s.x[11]) << "no falloff: one sample";
  EXPECT_EQ(MoveStrokeSamples(s, 500, delta, 0.1), s) << "no such sample: nothing moves";
}

TEST(StrokeEdit, HandlesSitAtEvenArcLengths) {
  const Sketch s = Arc();
  const std::vector<double> h = TimingHandles(s, 4);
  ASSERT_EQ(h.size(), 5u);
  EXPECT_DOUBLE_EQ(h.front(), s.t.front());
  EXPECT_DOUBLE_EQ(h.back(), s.t.back());
  // Half way along the arc is at u = 0.5: t = 2 sqrt(0.5) (+ the tiny ramp).
  EXPECT_NEAR(h[2], 2.0 * std::sqrt(0.5) + 0.05, 2e-3);
  for (size_t k = 1; k < h.size(); ++k) EXPECT_GT(h[k], h[k - 1]);
}

TEST(StrokeEdit, ARetimingKeepsTheShapeAndMovesTheHandlesPoints) {
  const Sketch s = Arc();
  const std::vector<double> from = TimingHandles(s, 4);
  std::vector<double> to = from;
  to[2] = from[2] - 0.2;   // half way sooner (still after handle 1)
  to[4] = from[4] + 1.0;   // and the end a second later
  const Sketch r = RetimeStroke(s, from, to);
  // The same points (and one at each interior handle), each drawn sample at its new time.
  EXPECT_LE(r.size(), s.size() + 3);
  for (size_t k = 0, j = 0; k < s.size(); ++k) {
    while (j < r.size() && !(r.x[j] == s.x[k])) ++j;
    ASSERT_LT(j, r.size()) << "sample " << k << " is kept";
  }
  EXPECT_NEAR(r.duration(), s.duration() + 1.0, 1e-9);
  for (size_t k = 1; k < r.t.size(); ++k) ASSERT_GT(r.t[k], r.t[k - 1]) << k;
  for (size_t k = 0; k < from.size(); ++k) {
    EXPECT_TRUE(r.PositionAt(to[k]).isApprox(s.PositionAt(from[k]), 1e-9)) << "handle " << k;
  }
  const Sketch same = RetimeStroke(s, from, from);
  for (size_t k = 0; k < s.t.size(); ++k) EXPECT_NEAR(same.t[k], s.t[k], 1e-12) << "handles left in place: " << k;
}

// Issue 27, item 12: a stop-and-go stroke (fast, a 0.4 s pause with the
// pointer still, fast again) smoothed: the same points in the same order, the
// same start and end times, the pause's repeats gone, and a speed that varies
// less the stronger the smoothing; strength 0 changes nothing.
Sketch StopAndGo() {
  Sketch s;
  double t = 0.0;
  for (int k = 0; k <= 40; ++k, t += 0.01) s.t.push_back(t), s.x.push_back(Eigen::Vector3d(0.02 * k, 0.0, 0.0));
  for (int k = 0; k < 40; ++k, t += 0.01) s.t.push_back(t), s.x.push_back(Eigen::Vector3d(0.8, 0.0, 0.0));
  for (int k = 1; k <= 40; ++k, t += 0.01) s.t.push_back(t), s.x.push_back(Eigen::Vector3d(0.8, 0.0, 0.02 * k));
  return s;
}

// The spread of the speed over time (its standard deviation over its mean).
double SpeedSpread(const Sketch& s) {
  const double mean = s.Length() / s.duration();
  double var = 0.0;
  for (size_t k = 1; k < s.size(); ++k) {
    const double dt = s.t[k] - s.t[k - 1], v = (s.x[k] - s.x[k - 1]).norm() / dt;
    var += (v - mean) * (v - mean) * dt / s.duration();
  }
  return std::sqrt(var) / mean;
}

TEST(StrokeEdit, SmoothingTheTimingKeepsTheShapeAndEvensTheSpeed) {
  const Sketch s = StopAndGo();
  EXPECT_EQ(SmoothStrokeTiming(s, 0.0), s);
  double spread = SpeedSpread(s);
  for (const double strength : {0.1, 0.4, 1.0}) {
    const Sketch out = SmoothStrokeTiming(s, strength);
    ASSERT_TRUE(ValidateSketch(out).ok()) << strength << ": " << ValidateSketch(out).message();
    EXPECT_EQ(out.t.front(), s.t.front());
    EXPECT_EQ(out.t.back(), s.t.back());
    EXPECT_EQ(out.x.front(), s.x.front());
    EXPECT_EQ(out.x.back(), s.x.back());
    EXPECT_NEAR(out.Length(), s.Length(), 1e-12) << "the same polyline";
    // Every point is one of the stroke's, in order: the shape is the same.
    size_t from = 0;
    for (const Eigen::Vector3d& p : out.x) {
      while (from < s.size() && s.x[from] != p) ++from;
      EXPECT_LT(from, s.size()) << "a point that was not in the stroke";
    }
    EXPECT_EQ(out.size(), s.size() - 40) << "the pause's 40 repeated points go";
    const double now = SpeedSpread(out);
    EXPECT_LT(now, spread) << "smoother at " << strength;
    spread = now;
  }
  EXPECT_LT(spread, 0.25) << "close to a constant speed at full strength";
}

}  // namespace
}  // namespace sketchmimic
