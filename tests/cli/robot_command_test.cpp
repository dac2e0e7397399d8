// End-to-end: `sketchmimic robot info` on shipped and broken robots.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>

#include "support/run_command.hpp"
#include "support/cli_fixture.hpp"
#include "support/test_support.hpp"

namespace sketchmimic {
namespace {

using testing::Cli;

using testing::BuiltExecutable;
using testing::Quote;
using testing::RunCommand;
using testing::SourcePath;
using ::testing::HasSubstr;

int Lines(const std::string& text) { return static_cast<int>(std::count(text.begin(), text.end(), '\n')); }

TEST(CliRobotInfo, PrintsJointsLimitsAndMass) {
  const auto r = RunCommand(Cli() + " robot info " + Quote(SourcePath("robots/staubli_tx90l.urdf")));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("staubli_tx90l"));
  EXPECT_THAT(r.out, HasSubstr("total mass   56.541 kg"));
  EXPECT_THAT(r.out, HasSubstr("joint_6"));
  EXPECT_THAT(r.out, HasSubstr("13.26"));  // joint_6 velocity limit
  EXPECT_THAT(r.out, HasSubstr("38"));     // joint_6 acceleration limit from the sidecar
}

TEST(CliRobotInfo, MalformedUrdfExitsTwoWithOneLine) {
  testing::TempDir dir;
  const std::string bad = dir.Write("bad.urdf", "<robot name='x'><link name='a'></robot>");
  const auto r = RunCommand(Cli() + " robot info " + Quote(bad));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(Lines(r.err), 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr(bad + ":1: XML error"));
}

TEST(CliRobotInfo, MalformedLimitsExitsTwoWithOneLine) {
  testing::TempDir dir;
  const std::string limits = dir.Write("l.json", R"({"acceleration": {"joint1": 1, "joint2": 0}})");
  const auto r = RunCommand(Cli() + " robot info " + Quote(SourcePath("robots/planar4.urdf")) + " --limits " + Quote(limits));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(Lines(r.err), 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr("acceleration limit 0 of joint 'joint2'"));
}

TEST(CliRobotInfo, MissingFileAndBadUsageExitTwo) {
  EXPECT_EQ(RunCommand(Cli() + " robot info /no/such.urdf").exit_code, 2);
  const auto usage = RunCommand(Cli() + " robot info");
  EXPECT_EQ(usage.exit_code, 2);
  EXPECT_EQ(Lines(usage.err), 1) << usage.err;
  EXPECT_EQ(RunCommand(Cli() + " frobnicate").exit_code, 2);
}

}  // namespace
}  // namespace sketchmimic
