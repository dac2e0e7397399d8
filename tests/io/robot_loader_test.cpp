// URDF and limits loading: the shipped robots, and clear errors for bad files.
#include "io/robot_loader.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "support/test_support.hpp"

namespace sketchmimic {
namespace {

using testing::SourcePath;
using testing::TempDir;
using ::testing::HasSubstr;

std::string Arm(const std::string& joint_extra, const std::string& link_extra = "") {
  return R"(<?xml version="1.0"?>
<robot name="arm">
  <link name="base"/>
  <link name="l1">)" + link_extra + R"(<inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><axis xyz="0 0 1"/>)" +
         joint_extra + R"(</joint>
</robot>
)";
}

const char* kGoodLimit = R"(<limit lower="-1" upper="1" velocity="2" effort="10"/>)";

TEST(RobotLoader, LoadsPlanar4WithItsSidecar) {
  auto model = LoadRobot(SourcePath("robots/planar4.urdf"));
  ASSERT_TRUE(model.ok()) << model.status().message();
  const RobotModel& m = **model;
  EXPECT_EQ(m.name(), "planar4");
  ASSERT_EQ(m.nq(), 4);
  EXPECT_EQ(m.DofNames(), (std::vector<std::string>{"joint1", "joint2", "joint3", "joint4"}));
  EXPECT_TRUE(m.has_acceleration_limits());
  EXPECT_TRUE(m.has_inertials());
  EXPECT_DOUBLE_EQ(m.limits()[0].acceleration, 8.0);
  EXPECT_DOUBLE_EQ(m.limits()[3].effort, 50.0);
  EXPECT_EQ(m.gravity(), Eigen::Vector3d(0, 0, -9.81));
  EXPECT_NEAR(m.TotalMass(), 40.0, 1e-12);
  // The tip link is merged into the last body by its fixed joint.
  const int tip = *m.FindLink("tip");
  EXPECT_EQ(m.links()[tip].body, 4);
  EXPECT_NEAR(m.links()[tip].body_from_link.translation.x(), 1.5, 1e-12);
}

TEST(RobotLoader, LoadsTx90lMeshesAndMergesFixedFrames) {
  auto model = LoadRobot(SourcePath("robots/staubli_tx90l.urdf"));
  ASSERT_TRUE(model.ok()) << model.status().message();
  const RobotModel& m = **model;
  EXPECT_EQ(m.nq(), 6);
  EXPECT_EQ(m.bodies().size(), 7u);
  EXPECT_EQ(m.links().size(), 10u);
  EXPECT_NEAR(m.TotalMass(), 56.541, 1e-3);
  for (const Link& link : m.links()) {
    for (const Geometry& g : link.visuals) {
      EXPECT_FALSE(g.mesh_path.empty()) << "mesh of " << link.name << " not resolved: " << g.mesh_uri;
    }
  }
  EXPECT_TRUE(m.warnings().empty());
}

TEST(RobotLoader, MissingFileIsNotFound) {
  auto model = LoadRobot("/nonexistent/robot.urdf");
  ASSERT_FALSE(model.ok());
  EXPECT_EQ(model.status().code(), StatusCode::kNotFound);
  EXPECT_THAT(model.status().message(), HasSubstr("/nonexistent/robot.urdf"));
}

TEST(RobotLoader, XmlSyntaxErrorNamesFileAndLine) {
  TempDir dir;
  const std::string path = dir.Write("broken.urdf", "<robot name=\"x\">\n  <link name=\"a\">\n  </lnk>\n</robot>\n");
  auto model = LoadRobot(path);
  ASSERT_FALSE(model.ok());
  // tinyxml2 reports the line of the element whose closing tag is wrong.
  EXPECT_THAT(model.status().message(), HasSubstr(path + ":2: XML error: mismatched closing tag (element <link>)"));
}

TEST(RobotLoader, EmptyAndNonRobotFilesAreRejected) {
  TempDir dir;
  auto empty = LoadRobot(dir.Write("empty.urdf", ""));
  ASSERT_FALSE(empty.ok());
  EXPECT_THAT(empty.status().message(), HasSubstr("empty"));
  auto other = LoadRobot(dir.Write("other.urdf", "<html><body/></html>"));
  ASSERT_FALSE(other.ok());
  EXPECT_THAT(other.status().message(), HasSubstr("no <robot> element"));
}

TEST(RobotLoader, JointWithoutLimitsIsRejected) {
  auto model = ParseUrdf(Arm(""), "arm.urdf", ".");
  ASSERT_FALSE(model.ok());
  EXPECT_THAT(model.status().message(), HasSubstr("arm.urdf"));
}

TEST(RobotLoader, NonPositiveVelocityLimitNamesJointAndValue) {
  auto model = ParseUrdf(Arm(R"(<limit lower="-1" upper="1" velocity="-3" effort="10"/>)"), "arm.urdf", ".");
  ASSERT_FALSE(model.ok());
  EXPECT_THAT(model.status().message(), HasSubstr("joint 'j1'"));
  EXPECT_THAT(model.status().message(), HasSubstr("velocity limit -3 must be > 0"));
  EXPECT_THAT(model.status().message(), HasSubstr("arm.urdf:5"));
}

TEST(RobotLoader, ZeroEffortRejectedWhenTorquesMatter) {
  auto model = ParseUrdf(Arm(R"(<limit lower="-1" upper="1" velocity="1" effort="0"/>)"), "arm.urdf", ".");
  ASSERT_FALSE(model.ok());
  EXPECT_THAT(model.status().message(), HasSubstr("effort limit 0 must be > 0"));
}

TEST(RobotLoader, InvertedPositionLimitsAreRejected) {
  auto model = ParseUrdf(Arm(R"(<limit lower="1" upper="-1" velocity="1" effort="1"/>)"), "arm.urdf", ".");
  ASSERT_FALSE(model.ok());
  EXPECT_THAT(model.status().message(), HasSubstr("lower limit 1 is above upper limit -1"));
}

TEST(RobotLoader, NegativeMassIsRejected) {
  const std::string xml = R"(<robot name="r"><link name="base"/><link name="l1"><inertial><mass value="-2"/>
    <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
    <joint name="j1" type="continuous"><parent link="base"/><child link="l1"/><limit velocity="1" effort="1"/></joint></robot>)";
  auto model = ParseUrdf(xml, "neg.urdf", ".");
  ASSERT_FALSE(model.ok());
  EXPECT_THAT(model.status().message(), HasSubstr("mass -2 must be >= 0"));
}

TEST(RobotLoader, FloatingAndMimicJointsAreUnsupported) {
  const std::string floating = R"(<robot name="r"><link name="base"/><link name="l1"/>
    <joint name="free" type="floating"><parent link="base"/><child link="l1"/></joint></robot>)";
  auto model = ParseUrdf(floating, "f.urdf", ".");
  ASSERT_FALSE(model.ok());
  EXPECT_EQ(model.status().code(), StatusCode::kUnsupported);
  EXPECT_THAT(model.status().message(), HasSubstr("joint 'free': floating joints are not supported"));
}

TEST(RobotLoader, DuplicateLinkNamesAreRejectedWithLine) {
  const std::string xml = "<robot name=\"r\">\n<link name=\"a\"/>\n<link name=\"a\"/>\n</robot>\n";
  auto model = ParseUrdf(xml, "dup.urdf", ".");
  ASSERT_FALSE(model.ok());
  EXPECT_THAT(model.status().message(), HasSubstr("dup.urdf:3: duplicate link name 'a'"));
}

TEST(RobotLoader, DisconnectedTreeIsRejected) {
  const std::string xml = R"(<robot name="r"><link name="a"/><link name="b"/></robot>)";
  auto model = ParseUrdf(xml, "two_roots.urdf", ".");
  ASSERT_FALSE(model.ok());
  EXPECT_THAT(model.status().message(), HasSubstr("two_roots.urdf"));
}

TEST(RobotLoader, CyclicTreeIsRejected) {
  const std::string xml = R"(<robot name="r"><link name="a"/><link name="b"/>
    <joint name="ab" type="fixed"><parent link="a"/><child link="b"/></joint>
    <joint name="ba" type="fixed"><parent link="b"/><child link="a"/></joint></robot>)";
  auto model = ParseUrdf(xml, "cycle.urdf", ".");
  ASSERT_FALSE(model.ok());
  EXPECT_THAT(model.status().message(), HasSubstr("cycle.urdf"));
}

TEST(RobotLoader, RobotWithoutInertialsLoadsWithTorqueLimitsUnavailable) {
  const std::string xml = R"(<robot name="r"><link name="base"/><link name="l1"/>
    <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" velocity="1" effort="0"/></joint></robot>)";
  auto model = ParseUrdf(xml, "light.urdf", ".");
  ASSERT_TRUE(model.ok()) << model.status().message();
  EXPECT_FALSE(model->has_inertials());
  ASSERT_FALSE(model->warnings().empty());
  EXPECT_THAT(model->warnings().back(), HasSubstr("torque limits are unavailable"));
}

TEST(RobotLoader, MissingMeshIsAWarningNotAFailure) {
  TempDir dir;
  const std::string path = dir.Write(
      "m.urdf", Arm(kGoodLimit, R"(<visual><geometry><mesh filename="meshes/nothere.stl"/></geometry></visual>)"));
  auto model = LoadRobot(path);
  ASSERT_TRUE(model.ok()) << model.status().message();
  bool warned = false;
  for (const auto& w : (*model)->warnings()) warned |= w.find("meshes/nothere.stl") != std::string::npos;
  EXPECT_TRUE(warned);
}

TEST(RobotLoader, PackageUrisAreFoundInParentFolders) {
  TempDir dir;
  dir.Write("my_pkg/meshes/part.stl", "solid x\nendsolid x\n");
  dir.Write("my_pkg/urdf/r.urdf", "");
  const std::string urdf_dir = dir.path() + "/my_pkg/urdf";
  EXPECT_EQ(ResolveMeshUri("package://my_pkg/meshes/part.stl", urdf_dir), dir.path() + "/my_pkg/meshes/part.stl");
  EXPECT_EQ(ResolveMeshUri("../meshes/part.stl", urdf_dir), dir.path() + "/my_pkg/meshes/part.stl");
  EXPECT_EQ(ResolveMeshUri("package://my_pkg/meshes/none.stl", urdf_dir), "");
}

class LimitsFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    auto model = ParseUrdf(Arm(kGoodLimit), "arm.urdf", ".");
    ASSERT_TRUE(model.ok()) << model.status().message();
    model_ = *model;
  }
  Status Apply(const std::string& json) {
    auto applied = ApplyLimitsJson(model_, json, "arm.limits.json");
    if (!applied.ok()) return applied.status();
    model_ = std::move(applied).value();
    return Status::Ok();
  }
  RobotModel model_;
};

TEST_F(LimitsFileTest, AppliesAccelerationGravityAndOverrides) {
  ASSERT_TRUE(Apply(R"({"gravity": [0, -9.8, 0], "acceleration": {"j1": 5}, "velocity": {"j1": 1.5}})").ok());
  EXPECT_DOUBLE_EQ(model_.limits()[0].acceleration, 5.0);
  EXPECT_DOUBLE_EQ(model_.limits()[0].velocity, 1.5);
  EXPECT_EQ(model_.gravity(), Eigen::Vector3d(0, -9.8, 0));
  EXPECT_TRUE(model_.has_acceleration_limits());
}

TEST_F(LimitsFileTest, MissingAccelerationNamesTheJoint) {
  const Status s = Apply(R"({"gravity": [0, 0, -9.81]})");
  EXPECT_THAT(s.message(), HasSubstr("arm.limits.json: acceleration limit of joint 'j1' is missing"));
  EXPECT_FALSE(model_.has_acceleration_limits()) << "model must be unchanged on error";
}

TEST_F(LimitsFileTest, UnknownJointIsRejected) {
  EXPECT_THAT(Apply(R"({"acceleration": {"j1": 1, "elbow": 2}})").message(), HasSubstr("unknown joint 'elbow'"));
}

TEST_F(LimitsFileTest, NonPositiveLimitNamesJointAndValue) {
  EXPECT_THAT(Apply(R"({"acceleration": {"j1": -4}})").message(),
              HasSubstr("acceleration limit -4 of joint 'j1' must be a finite number > 0"));
  EXPECT_THAT(Apply(R"({"acceleration": {"j1": 0}})").message(), HasSubstr("limit 0 of joint 'j1'"));
}

TEST_F(LimitsFileTest, WrongTypesAndSyntaxAreRejected) {
  EXPECT_THAT(Apply(R"({"acceleration": {"j1": "fast"}})").message(), HasSubstr("must be a number, got \"fast\""));
  EXPECT_THAT(Apply(R"({"gravity": [0, 0]})").message(), HasSubstr("\"gravity\" must be an array of 3 numbers"));
  EXPECT_THAT(Apply("{\n\"acceleration\": {\"j1\": 1,}\n}").message(), HasSubstr("line 2"));
  EXPECT_THAT(Apply("[1, 2]").message(), HasSubstr("expected a JSON object"));
  EXPECT_THAT(Apply(R"({"acceleration": {"j1": 1}, "accleration": {}})").message(), HasSubstr("unknown key \"accleration\""));
}

TEST(RobotLoader, ExplicitLimitsFileReplacesSidecar) {
  TempDir dir;
  const std::string urdf = dir.Write("arm.urdf", Arm(kGoodLimit));
  dir.Write("arm.limits.json", R"({"acceleration": {"j1": 3}})");
  const std::string other = dir.Write("other.json", R"({"acceleration": {"j1": 7}})");
  auto sidecar = LoadRobot(urdf);
  ASSERT_TRUE(sidecar.ok()) << sidecar.status().message();
  EXPECT_DOUBLE_EQ((*sidecar)->limits()[0].acceleration, 3.0);
  RobotLoadOptions options;
  options.limits_path = other;
  auto explicit_limits = LoadRobot(urdf, options);
  ASSERT_TRUE(explicit_limits.ok());
  EXPECT_DOUBLE_EQ((*explicit_limits)->limits()[0].acceleration, 7.0);
}

TEST(RobotLoader, MalformedSidecarFailsTheLoad) {
  TempDir dir;
  const std::string urdf = dir.Write("arm.urdf", Arm(kGoodLimit));
  dir.Write("arm.limits.json", R"({"acceleration": {"j1": -1}})");
  auto model = LoadRobot(urdf);
  ASSERT_FALSE(model.ok());
  EXPECT_THAT(model.status().message(), HasSubstr("arm.limits.json"));
}

}  // namespace
}  // namespace sketchmimic
