// End-to-end: `sketchmimic solve --method ...` for the paper's baselines.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "support/run_command.hpp"
#include "support/cli_fixture.hpp"
#include "support/test_support.hpp"

namespace sketchmimic {
namespace {

using testing::Cli;

using testing::Quote;
using testing::RunCommand;
using testing::SourcePath;
using ::testing::HasSubstr;

std::string Loops() {
  return " --robot " + Quote(SourcePath("robots/planar4.urdf")) + " --point tip --sketch " +
         Quote(SourcePath("assets/sketches/planar4_loops.csv"));
}

TEST(CliMethods, EveryBaselineWritesATrajectoryThatCheckAccepts) {
  testing::TempDir dir;
  for (const std::string method : {"pollard", "coupled", "iterative"}) {
    SCOPED_TRACE(method);
    const std::string out = dir.path() + "/" + method + ".csv";
    const auto r = RunCommand(Cli() + " solve" + Loops() + " --method " + method +
                              " --beta 0 --segments 30 --max-iterations 3 --rate 1000 --out " + Quote(out));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_THAT(r.out, HasSubstr("method " + method));
    EXPECT_THAT(r.out, HasSubstr("feasible at 1 kHz"));
    // The paper's baselines plan without the robot's jerk limits, and say so.
    EXPECT_THAT(r.err, HasSubstr("ignores the robot's jerk limits"));
    const std::string check_args = " check --robot " + Quote(SourcePath("robots/planar4.urdf")) + " --traj " + Quote(out);
    const auto check = RunCommand(Cli() + check_args + " --no-jerk");
    EXPECT_EQ(check.exit_code, 0) << check.out << check.err;
    // Checked with them, the acceleration steps break the jerk limit.
    const auto with_jerk = RunCommand(Cli() + check_args);
    EXPECT_EQ(with_jerk.exit_code, 1) << with_jerk.out << with_jerk.err;
    EXPECT_THAT(with_jerk.out, HasSubstr("jerk"));
  }
}

TEST(CliMethods, UnknownMethodIsAUsageError) {
  testing::TempDir dir;
  const auto r = RunCommand(Cli() + " solve" + Loops() + " --method fastest --out " + Quote(dir.path() + "/t.csv"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--method"));
  EXPECT_FALSE(testing::FileExists(dir.path() + "/t.csv"));
}

}  // namespace
}  // namespace sketchmimic
