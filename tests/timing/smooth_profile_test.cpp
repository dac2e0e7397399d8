// The C1 squared-speed profile of the jerk-limited scaling: continuity, its
// derivatives against finite differences in s and in time, segment times
// against an independent integration, and rest with zero acceleration at
// both ends.
#include "timing/scaling/smooth_profile.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "timing/scaling/time_scaling.hpp"

namespace sketchmimic {
namespace {

SmoothProfile RandomProfile(int k, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.2, 3.0);
  std::vector<double> free(k - 2);
  for (double& v : free) v = u(rng);
  return SmoothProfile::FromFree(free, k);
}

TEST(SmoothProfile, FreeParametersRoundTrip) {
  const SmoothProfile p = RandomProfile(9, 1);
  const std::vector<double> free = p.Free();
  ASSERT_EQ(free.size(), 7u);
  EXPECT_EQ(SmoothProfile::FromFree(free, 9).coefficients(), p.coefficients());
  EXPECT_DOUBLE_EQ(p.coefficients()[1], 5.0 * p.coefficients()[0]);
  EXPECT_DOUBLE_EQ(p.coefficients()[7], 5.0 * p.coefficients()[8]);
}

TEST(SmoothProfile, SpeedAndAccelerationAreContinuousAcrossNodes) {
  for (int k : {4, 5, 12}) {
    const SmoothProfile p = RandomProfile(k, 2 + k);
    for (int i = 1; i < k; ++i) {
      const ProfileValue left = p.At(i, 1.0), right = p.At(i + 1, 0.0);
      EXPECT_NEAR(left.x, right.x, 1e-12 * (1 + left.x)) << "K " << k << " node " << i;
      EXPECT_NEAR(left.sdd, right.sdd, 1e-10 * (1 + std::abs(left.sdd))) << "K " << k << " node " << i;
    }
  }
}

TEST(SmoothProfile, StartsAndEndsAtRestWithZeroAcceleration) {
  const SmoothProfile p = RandomProfile(10, 3);
  for (const ProfileValue& v : {p.At(1, 0.0), p.At(10, 1.0)}) {
    EXPECT_EQ(v.x, 0.0);
    EXPECT_EQ(v.sd, 0.0);
    EXPECT_EQ(v.sdd, 0.0);
    EXPECT_GT(v.sddd, 0.0);  // the jerk that starts (and ends) the motion
  }
}

TEST(SmoothProfile, AccelerationIsHalfTheSlopeOfX) {
  const SmoothProfile p = RandomProfile(8, 4);
  const double h = p.ds(), e = 1e-6;
  for (int m = 1; m <= 8; ++m) {
    for (double lambda : {0.2, 0.5, 0.8}) {
      const double slope = (p.At(m, lambda + e).x - p.At(m, lambda - e).x) / (2 * e * h);
      EXPECT_NEAR(p.At(m, lambda).sdd, 0.5 * slope, 1e-6 * (1 + std::abs(slope))) << "segment " << m;
    }
  }
}

TEST(SmoothProfile, SegmentTimesMatchAFineIntegration) {
  const SmoothProfile p = RandomProfile(7, 5);
  const double h = p.ds();
  for (int m = 2; m <= 6; ++m) {
    // Midpoint rule on 20000 pieces of dt = ds / sd.
    double t = 0.0;
    const int pieces = 20000;
    for (int i = 0; i < pieces; ++i) t += h / pieces / p.At(m, (i + 0.5) / pieces).sd;
    EXPECT_NEAR(p.SegmentTime(m), t, 1e-7 * t) << "segment " << m;
  }
  // The patches have a closed form: 3 h / sqrt(x_h).
  EXPECT_NEAR(p.SegmentTime(1), 3 * h / std::sqrt(3 * p.coefficients()[0]), 1e-14);
}

TEST(SmoothProfile, LambdaAfterInvertsTheTimeInASegment) {
  const SmoothProfile p = RandomProfile(6, 6);
  for (int m = 1; m <= 6; ++m) {
    for (double lambda : {0.01, 0.3, 0.77, 0.999}) {
      const double tau = p.TimeInSegment(m, lambda);
      EXPECT_NEAR(p.LambdaAfter(m, tau), lambda, 1e-9) << "segment " << m;
    }
  }
}

// The time to lambda in a segment by 8-point Gauss-Legendre on 256 pieces.
double ReferenceTime(const SmoothProfile& p, int m, double lambda) {
  constexpr double xi[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267, 0.9602898564975363};
  constexpr double w[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};
  const int pieces = 256;
  const double piece = lambda / pieces;
  double t = 0.0;
  for (int i = 0; i < pieces; ++i) {
    const double mid = (i + 0.5) * piece;
    for (int q = 0; q < 4; ++q) {
      t += 0.5 * piece * w[q] * (1.0 / p.At(m, mid - 0.5 * piece * xi[q]).sd + 1.0 / p.At(m, mid + 0.5 * piece * xi[q]).sd);
    }
  }
  return t * p.ds();
}

// With its time tables (as TimeScaling keeps them) the inverse starts from a
// cubic in tau and integrates only from the table's node before it: it finds
// the lambda a far finer quadrature says, to 1e-11, also where x varies
// tenfold in a segment or almost stops at its end (1e-6 of its neighbours).
// (Newton on the 16-point rule over the whole segment is 2e-10 off there.)
TEST(SmoothProfile, TheTabledInverseFindsTheTimesLambda) {
  for (unsigned seed : {3u, 4u, 5u}) {
    SmoothProfile p = RandomProfile(10, seed);
    std::vector<double> c = p.coefficients();
    if (seed == 5u) c[4] = 1e-6;
    p = SmoothProfile(c);
    p.BuildTimeTables();
    for (int m = 2; m <= 9; ++m) {  // the end patches have a closed form
      for (int i = 1; i < 40; ++i) {
        const double lambda = i / 40.0;
        EXPECT_NEAR(p.LambdaAfter(m, ReferenceTime(p, m, lambda)), lambda, 3e-10)
            << "seed " << seed << " segment " << m << " lambda " << lambda;
      }
    }
  }
}

// A crawl (a pose pin can ask for one): x rises 1250-fold across segment 4.
// The time into it, its table and its inverse are one rule, so the motion
// is continuous through the table's nodes (the 16-point rule over [0,
// lambda] the table used was 1e-4 off the inverse's here, and the sampled
// velocities jumped at every eighth), and it agrees with a far finer
// quadrature to 1e-5 (3e-6 measured: the first eighth holds the crawl's
// near-stop, where 1/sqrt(x) falls from 100 to 3), and its speed is the
// slope of s(t) to 1e-4 through every node of the table (5e-5 measured at
// the first, the same rule's error; the velocities jumped 14 % there before).
TEST(SmoothProfile, ACrawlIsTimedContinuouslyThroughTheTablesNodes) {
  std::vector<double> c(10, 0.5);
  c[2] = c[3] = 1e-4;
  c[4] = 0.25;
  SmoothProfile p(c);
  for (int i = 1; i <= 64; ++i) {
    const double lambda = i / 64.0, reference = ReferenceTime(p, 4, lambda);
    EXPECT_NEAR(p.TimeInSegment(4, lambda), reference, 1e-5 * reference) << lambda;
  }
  const TimeScaling scaling(p);
  const double start = scaling.node_times()[3], end = scaling.node_times()[4];
  for (int j = 1; j < 8; ++j) {
    const double t = scaling.TimeAt((3 + j / 8.0) / 10.0);
    ASSERT_GT(t, start);
    ASSERT_LT(t, end);
    const double e = 1e-6 * (end - start);
    const PathState a = scaling.AtTime(t - e), b = scaling.AtTime(t), d = scaling.AtTime(t + e);
    EXPECT_NEAR(b.sd, (d.s - a.s) / (2 * e), 1e-4 * b.sd) << "eighth " << j;
    EXPECT_NEAR(b.sdd, (d.sd - a.sd) / (2 * e), 1e-4 * (std::abs(b.sdd) + b.sd)) << "eighth " << j;
  }
}

// sd, sdd and sddd against finite differences of s(t) along the whole motion.
TEST(SmoothProfile, TimeDerivativesMatchFiniteDifferencesOfTheMotion) {
  const TimeScaling scaling(RandomProfile(12, 7));
  ASSERT_TRUE(scaling.smooth());
  const double e = 1e-5;  // this profile's sddd is ~4000: FD truncation e^2 sddd / 6
  const double tf = scaling.duration();
  for (int i = 1; i < 40; ++i) {
    const double t = tf * i / 40.0;
    const PathState a = scaling.AtTime(t - e), b = scaling.AtTime(t), c = scaling.AtTime(t + e);
    if (a.segment != c.segment) continue;  // sddd jumps at nodes
    EXPECT_NEAR(b.sd, (c.s - a.s) / (2 * e), 1e-6 * (1 + b.sd)) << "t " << t;
    EXPECT_NEAR(b.sdd, (c.sd - a.sd) / (2 * e), 1e-5 * (1 + std::abs(b.sdd))) << "t " << t;
    EXPECT_NEAR(b.sddd, (c.sdd - a.sdd) / (2 * e), 1e-4 * (1 + std::abs(b.sddd))) << "t " << t;
  }
  EXPECT_NEAR(scaling.AtTime(tf).s, 1.0, 1e-12);
  EXPECT_NEAR(scaling.TimeAt(0.37), scaling.node_times()[4] + scaling.profile().TimeInSegment(5, 0.37 * 12 - 4), 1e-12);
}

TEST(SmoothProfile, ScalingSlowsUniformly) {
  const TimeScaling scaling(RandomProfile(9, 8));
  const TimeScaling slow = scaling.Scaled(0.25);
  EXPECT_NEAR(slow.duration(), 2.0 * scaling.duration(), 1e-9 * scaling.duration());
  const PathState a = scaling.AtSegment(4, 0.3), b = slow.AtSegment(4, 0.3);
  EXPECT_NEAR(b.sd, 0.5 * a.sd, 1e-12);
  EXPECT_NEAR(b.sdd, 0.25 * a.sdd, 1e-12);
  EXPECT_NEAR(b.sddd, 0.125 * a.sddd, 1e-12);
}

}  // namespace
}  // namespace sketchmimic
