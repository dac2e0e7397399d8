// Sketch CSV reading and validation, and the common arc-length parameterization.
#include "io/sketch_io.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "sketch/parameterization.hpp"
#include "support/test_support.hpp"

namespace sketchmimic {
namespace {

using ::testing::HasSubstr;

TEST(SketchCsv, ParsesCommentsExtraColumnsAndAnyOrder) {
  auto s = ParseSketchCsv("# drawn in the editor\n\nz,t,x,y,pressure\n0,0,1,2,0.5\n0.5,0.1,1.5,2,0.5\n", "a.csv");
  ASSERT_TRUE(s.ok()) << s.status().message();
  ASSERT_EQ(s->size(), 2u);
  EXPECT_EQ(s->x[1], Eigen::Vector3d(1.5, 2, 0.5));
  EXPECT_DOUBLE_EQ(s->t[1], 0.1);
}

TEST(SketchCsv, RejectsBadInputWithFileAndLine) {
  EXPECT_THAT(ParseSketchCsv("t,x,y,z\n0,0,0,0\n", "one.csv").status().message(),
              HasSubstr("at least 2 samples, got 1"));
  EXPECT_THAT(ParseSketchCsv("t,x,y,z\n0,0,0,0\n0,1,0,0\n", "dup.csv").status().message(),
              HasSubstr("dup.csv:3: time must increase"));
  EXPECT_THAT(ParseSketchCsv("t,x,y,z\n0,0,0,0\n1,nan,0,0\n", "nan.csv").status().message(),
              HasSubstr("nan.csv:3: column 'x': value 'nan' is not finite"));
  EXPECT_THAT(ParseSketchCsv("t,x,y,z\n0,0,0,0\n1,1e999,0,0\n", "inf.csv").status().message(),
              HasSubstr("inf.csv:3"));
  EXPECT_THAT(ParseSketchCsv("t,x,y,z\n0,0,0,0\n1,0,0,0\n", "still.csv").status().message(),
              HasSubstr("zero length"));
  EXPECT_THAT(ParseSketchCsv("t,x,y\n0,0,0\n", "cols.csv").status().message(),
              HasSubstr("cols.csv:1: header must name the columns t,x,y,z"));
  EXPECT_THAT(ParseSketchCsv("t,x,y,z\n0,0,0\n", "short.csv").status().message(),
              HasSubstr("short.csv:2: expected 4 values, got 3"));
  EXPECT_THAT(ParseSketchCsv("t,x,y,z\n0,0,0,abc\n", "word.csv").status().message(),
              HasSubstr("'abc' is not a number"));
  EXPECT_THAT(ParseSketchCsv("", "empty.csv").status().message(), HasSubstr("empty"));
  EXPECT_THAT(ParseSketchCsv(std::string("t,x\0,y", 7), "bin.csv").status().message(), HasSubstr("binary"));
}

TEST(SketchCsv, RoundTripsThroughFormat) {
  Sketch s;
  s.t = {0.0, 0.25, 1.0};
  s.x = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0.5, 0), Eigen::Vector3d(2, 1, 1)};
  auto back = ParseSketchCsv(FormatSketchCsv(s), "round.csv");
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(back->t, s.t);
  EXPECT_EQ(back->x, s.x);
}

Sketch Line(double duration, double speed_change) {
  // A straight 2 m line drawn slowly then fast (speed_change > 1).
  Sketch s;
  s.source = "line";
  for (int i = 0; i <= 200; ++i) {
    const double u = i / 200.0;
    s.t.push_back(duration * u);
    const double progress = u < 0.5 ? u / speed_change : 0.5 / speed_change + (u - 0.5) * (2.0 - 1.0 / speed_change);
    s.x.emplace_back(2.0 * progress, 0.0, 0.0);
  }
  return s;
}

TEST(Parameterization, SingleSketchIsArcLength) {
  const Sketch s = Line(2.0, 3.0);
  auto p = SketchParameterization::Create({&s}, {1.0});
  ASSERT_TRUE(p.ok()) << p.status().message();
  EXPECT_DOUBLE_EQ(p->duration(), 2.0);
  for (double u : {0.0, 0.1, 0.37, 0.5, 0.8, 1.0}) {
    // Uniform speed in s: position is proportional to s (to the tiny time share mixed in).
    EXPECT_NEAR(p->PositionAt(0, u).x(), 2.0 * u, 5e-3) << "s = " << u;
    EXPECT_NEAR(p->ParameterAtTime(p->TimeAt(u)), u, 1e-12);
  }
  // Slow first half of the time covers a sixth of the length.
  EXPECT_NEAR(p->TimeAt(1.0 / 6.0), 1.0, 0.01);
}

TEST(Parameterization, SeveralSketchesShareOneClock) {
  const Sketch a = Line(1.0, 1.0);
  Sketch b = a;
  for (auto& x : b.x) x *= 3.0;  // a point moving 3 times farther at the same times
  auto p = SketchParameterization::Create({&a, &b}, {1.0, 1.0});
  ASSERT_TRUE(p.ok());
  for (double u : {0.2, 0.5, 0.9}) EXPECT_NEAR(p->PositionAt(1, u).x(), 3.0 * p->PositionAt(0, u).x(), 1e-12);
  Sketch late = a;
  for (double& t : late.t) t += 5.0;
  EXPECT_FALSE(SketchParameterization::Create({&a, &late}, {1.0, 1.0}).ok());
}

TEST(Parameterization, PausesKeepTimeIncreasing) {
  Sketch s;
  s.t = {0, 1, 2, 3};
  s.x = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(2, 0, 0)};
  auto p = SketchParameterization::Create({&s}, {1.0});
  ASSERT_TRUE(p.ok());
  double last = -1.0;
  for (int i = 0; i <= 100; ++i) {
    const double t = p->TimeAt(i / 100.0);
    EXPECT_GE(t, last);
    last = t;
  }
  EXPECT_GT(p->TimeAt(0.5 + 1e-3) - p->TimeAt(0.5 - 1e-3), 0.5) << "the pause must take time in s";
}

}  // namespace
}  // namespace sketchmimic
