// BVH parsing and skeleton kinematics: a hand-checked synthetic skeleton and
// the CMU golf swing's physical plausibility.
#include "io/bvh_io.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "support/test_support.hpp"

namespace sketchmimic {
namespace {

using ::testing::HasSubstr;

const char* kArm = R"(HIERARCHY
ROOT base
{
  OFFSET 0 0 0
  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
  JOINT elbow
  {
    OFFSET 0 10 0
    CHANNELS 3 Zrotation Xrotation Yrotation
    End Site
    {
      OFFSET 0 5 0
    }
  }
}
MOTION
Frames: 2
Frame Time: 0.5
1 2 3 0 0 0 0 0 0
0 0 0 90 0 0 90 0 0
)";

TEST(Bvh, SyntheticArmFollowsItsRotations) {
  auto motion = ParseBvh(kArm, "arm.bvh");
  ASSERT_TRUE(motion.ok()) << motion.status().message();
  ASSERT_EQ(motion->joints.size(), 3u);
  EXPECT_EQ(motion->joints[2].name, "elbow_end");
  // Frame 0: translated by (1, 2, 3), no rotation.
  auto p0 = motion->Positions(0);
  EXPECT_LT((p0[1] - Eigen::Vector3d(1, 12, 3)).norm(), 1e-12);
  EXPECT_LT((p0[2] - Eigen::Vector3d(1, 17, 3)).norm(), 1e-12);
  // Frame 1: base turns 90 deg about z (y -> -x), elbow another 90 deg.
  auto p1 = motion->Positions(1);
  EXPECT_LT((p1[1] - Eigen::Vector3d(-10, 0, 0)).norm(), 1e-12);
  EXPECT_LT((p1[2] - Eigen::Vector3d(-10, -5, 0)).norm(), 1e-12);
  // As a sketch: scaled, Y-up to Z-up, timed by the frame time.
  BvhPlacement placement;
  placement.scale = 0.1;
  auto s = BvhJointSketch(*motion, "elbow_end", placement);
  ASSERT_TRUE(s.ok());
  EXPECT_DOUBLE_EQ(s->t[1], 0.5);
  EXPECT_LT((s->x[0] - Eigen::Vector3d(0.1, -0.3, 1.7)).norm(), 1e-12);
}

TEST(Bvh, CmuGolfSwingIsPhysicallyPlausible) {
  auto motion = ReadBvh(testing::SourcePath("assets/mocap/cmu/64_08.bvh"));
  ASSERT_TRUE(motion.ok()) << motion.status().message();
  EXPECT_EQ(motion->num_frames(), 365);
  EXPECT_NEAR(motion->frame_time, 1.0 / 120.0, 1e-6);
  const int hip = motion->FindJoint("LeftUpLeg"), knee = motion->FindJoint("LeftLeg");
  ASSERT_GE(hip, 0);
  ASSERT_GE(knee, 0);
  const BvhPlacement placement;
  double peak = 0.0;
  auto hand = BvhJointSketch(*motion, "LeftHand", placement, 1);
  ASSERT_TRUE(hand.ok()) << hand.status().message();
  for (int f = 1; f < motion->num_frames(); ++f) {
    const auto p = motion->Positions(f);
    // Bones are rigid: the femur stays about 0.42 m long.
    EXPECT_NEAR(placement.scale * (p[hip] - p[knee]).norm(), 0.418, 0.01) << "frame " << f;
  }
  for (size_t k = 1; k < hand->size(); ++k) {
    peak = std::max(peak, (hand->x[k] - hand->x[k - 1]).norm() / (hand->t[k] - hand->t[k - 1]));
  }
  EXPECT_GT(peak, 3.0) << "a golf swing's downswing is fast";
  EXPECT_LT(peak, 12.0);
}

TEST(Bvh, MalformedFilesAreRejectedWithLines) {
  EXPECT_THAT(ParseBvh("hello", "x.bvh").status().message(), HasSubstr("expected HIERARCHY"));
  EXPECT_THAT(ParseBvh("HIERARCHY\nROOT a\n{\nOFFSET 0 0\n}\n", "x.bvh").status().message(), HasSubstr("x.bvh:5"));
  EXPECT_THAT(ParseBvh("HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\nCHANNELS 1 Wrotation\n}\n", "x.bvh").status().message(),
              HasSubstr("unknown channel 'Wrotation'"));
  std::string truncated = kArm;
  truncated.resize(truncated.size() - 12);
  EXPECT_THAT(ParseBvh(truncated, "t.bvh").status().message(), HasSubstr("the file ends in frame 2 of 2"));
  std::string nan = kArm;
  nan.replace(nan.find("1 2 3"), 1, "nan");
  EXPECT_THAT(ParseBvh(nan, "n.bvh").status().message(), HasSubstr("n.bvh:19: frame 1, value 1: 'nan' is not a finite number"));
  EXPECT_FALSE(BvhJointSketch(*ParseBvh(kArm, "a"), "nose", BvhPlacement{}).ok());
}

}  // namespace
}  // namespace sketchmimic
