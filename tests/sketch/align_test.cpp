// Strokes of different lengths on one clock (issue 14, defect 5): held,
// stretched or trimmed as chosen, and described, never silently truncated.
#include "sketch/align.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "sketch/parameterization.hpp"

namespace sketchmimic {
namespace {

using ::testing::HasSubstr;

// A straight stroke along x from `x0`, one sample every 10 ms over [start, end].
MimicTarget Line(double start, double end, double x0) {
  MimicTarget t;
  t.point.link = 1;
  const int n = static_cast<int>(std::lround((end - start) / 0.01));
  for (int k = 0; k <= n; ++k) {
    const double time = start + (end - start) * k / n;
    t.stroke.t.push_back(time);
    t.stroke.x.push_back(Eigen::Vector3d(x0 + 0.1 * (time - start), 0.0, 0.0));
  }
  return t;
}

// The tip's 5.91 s and link2's 2.10 s of the defect.
std::vector<MimicTarget> TwoTakes() { return {Line(0.0, 5.91, 0.0), Line(0.0, 2.10, 1.0)}; }

TEST(StrokeAlignment, KeysRoundTrip) {
  for (StrokeAlignment a : {StrokeAlignment::kHold, StrokeAlignment::kStretch, StrokeAlignment::kTrim}) {
    EXPECT_EQ(StrokeAlignmentFromKey(StrokeAlignmentKey(a)), a);
  }
  EXPECT_FALSE(StrokeAlignmentFromKey("longest").has_value());
}

TEST(StrokeAlignment, StrokesOfOneLengthAreLeftAlone) {
  const std::vector<MimicTarget> same = {Line(0.0, 2.0, 0.0), Line(0.0, 2.0, 1.0)};
  EXPECT_FALSE(StrokesDiffer(same));
  for (StrokeAlignment a : {StrokeAlignment::kHold, StrokeAlignment::kStretch, StrokeAlignment::kTrim}) {
    EXPECT_EQ(AlignStrokes(same, a), same);
    EXPECT_EQ(DescribeAlignment(same, {"tip", "link2"}, a), "");
  }
}

TEST(StrokeAlignment, HoldKeepsEachTimingAndTheWholeTimeline) {
  const auto takes = TwoTakes();
  ASSERT_TRUE(StrokesDiffer(takes));
  const auto held = AlignStrokes(takes, StrokeAlignment::kHold);
  EXPECT_EQ(held[0].stroke, takes[0].stroke) << "the longest is untouched";
  // link2 moves as drawn, then stays where it ended until the timeline's end.
  EXPECT_NEAR(held[1].stroke.t.back(), 5.91, 1e-9);
  EXPECT_TRUE(held[1].stroke.PositionAt(1.0).isApprox(takes[1].stroke.PositionAt(1.0)));
  EXPECT_TRUE(held[1].stroke.PositionAt(4.0).isApprox(takes[1].stroke.x.back()));
  auto param = ParameterizeTargets(held);
  ASSERT_TRUE(param.ok()) << param.status().message();
  EXPECT_NEAR(param->duration(), 5.91, 1e-9) << "not truncated to the shorter stroke";
  EXPECT_EQ(DescribeAlignment(takes, {"tip", "link2"}, StrokeAlignment::kHold),
            "link2 (2.10 s) holds its last position for 3.81 s of the 5.91 s timeline");
}

TEST(StrokeAlignment, HoldAlsoCoversALaterStart) {
  const std::vector<MimicTarget> takes = {Line(0.0, 3.0, 0.0), Line(1.0, 2.0, 1.0)};
  const auto held = AlignStrokes(takes, StrokeAlignment::kHold);
  EXPECT_NEAR(held[1].stroke.t.front(), 0.0, 1e-12);
  EXPECT_NEAR(held[1].stroke.t.back(), 3.0, 1e-9);
  EXPECT_TRUE(held[1].stroke.PositionAt(0.5).isApprox(takes[1].stroke.x.front()));
  EXPECT_THAT(DescribeAlignment(takes, {"tip", "elbow"}, StrokeAlignment::kHold),
              HasSubstr("elbow (1.00 s) holds its first position for 1.00 s and holds its last position for 1.00 s"));
}

TEST(StrokeAlignment, StretchSpansTheLongestUniformly) {
  const auto takes = TwoTakes();
  const auto stretched = AlignStrokes(takes, StrokeAlignment::kStretch);
  EXPECT_NEAR(stretched[1].stroke.t.back(), 5.91, 1e-9);
  EXPECT_EQ(stretched[1].stroke.x, takes[1].stroke.x) << "same shape, slower";
  // Half way in time is half way along the (uniformly drawn) line.
  EXPECT_TRUE(stretched[1].stroke.PositionAt(5.91 / 2).isApprox(takes[1].stroke.PositionAt(1.05), 1e-9));
  EXPECT_EQ(DescribeAlignment(takes, {"tip", "link2"}, StrokeAlignment::kStretch),
            "link2 (2.10 s) is stretched to the 5.91 s timeline");
}

TEST(StrokeAlignment, TrimSaysWhatIsLost) {
  const auto takes = TwoTakes();
  const auto trimmed = AlignStrokes(takes, StrokeAlignment::kTrim);
  EXPECT_NEAR(trimmed[0].stroke.t.back(), 2.10, 1e-9);
  EXPECT_TRUE(trimmed[0].stroke.x.back().isApprox(takes[0].stroke.PositionAt(2.10)));
  EXPECT_EQ(DescribeAlignment(takes, {"tip", "link2"}, StrokeAlignment::kTrim),
            "tip (5.91 s) loses 3.81 s: only the 2.10 s all strokes cover are kept");
}

TEST(StrokeAlignment, UndrawnPointsStayUndrawn) {
  auto takes = TwoTakes();
  takes.push_back(MimicTarget{});
  const auto held = AlignStrokes(takes, StrokeAlignment::kHold);
  ASSERT_EQ(held.size(), 3u);
  EXPECT_FALSE(held[2].drawn());
}

}  // namespace
}  // namespace sketchmimic
