// `solve --pin POINT:INDEX@SECONDS` (issue 27, item 9): pins met and listed
// in the report, a pin the limits cannot meet said with its time and by how
// much, and every malformed or contradictory pin an exit-2 error that names
// it and writes nothing.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "support/cli_fixture.hpp"
#include "support/run_command.hpp"
#include "support/test_support.hpp"

namespace sketchmimic {
namespace {

using testing::Cli;
using testing::Quote;
using testing::RunCommand;
using testing::Slurp;
using testing::SourcePath;
using ::testing::HasSubstr;

class CliPins : public ::testing::Test {
 protected:
  std::string Solve(const std::string& extra) const {
    return Cli() + " solve --robot " + Quote(SourcePath("robots/planar4.urdf")) + " --point tip --sketch " +
           Quote(SourcePath("assets/sketches/planar4_loops.csv")) + " --out " + Quote(Path("t.csv")) + " --report " +
           Quote(Path("r.json")) + extra;
  }
  std::string Path(const std::string& name) const { return dir_.path() + "/" + name; }
  testing::TempDir dir_;
};

TEST_F(CliPins, PinsAreMetAndListedInTheReport) {
  const auto r = RunCommand(Solve(" --pin tip:60@2 --pin 1:120@4.5"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("pin 1: tip sample 60 asked 2.0000 s, passed at 2.0000 s (met)"));
  EXPECT_THAT(r.out, HasSubstr("pin 2: tip sample 120 asked 4.5000 s, passed at 4.5000 s (met)"));
  EXPECT_THAT(r.out, HasSubstr("feasible at 1 kHz"));
  const auto report = nlohmann::json::parse(Slurp(Path("r.json")));
  ASSERT_EQ(report["pins"].size(), 2u);
  EXPECT_EQ(report["pins"][0]["point"], "tip");
  EXPECT_EQ(report["pins"][1]["sample"], 120);
  for (const auto& pin : report["pins"]) {
    EXPECT_TRUE(pin["met"].get<bool>());
    EXPECT_NEAR(pin["achieved"].get<double>(), pin["time"].get<double>(), 1e-3);
  }
  EXPECT_TRUE(report["feasible"].get<bool>());
  EXPECT_EQ(RunCommand(Cli() + " check --robot " + Quote(SourcePath("robots/planar4.urdf")) + " --traj " +
                       Quote(Path("t.csv")))
                .exit_code,
            0);
}

TEST_F(CliPins, APinTheLimitsCannotMeetIsSaidWithWhenItIsPassed) {
  const auto r = RunCommand(Solve(" --pin tip:60@0.5"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("pin 1 (tip sample 60 at 0.5 s) is missed: the motion passes it at"));
  EXPECT_THAT(r.err, HasSubstr("s late; the limits let it get there no sooner than"));
  EXPECT_THAT(r.out, HasSubstr("(MISSED)"));
  const auto report = nlohmann::json::parse(Slurp(Path("r.json")));
  EXPECT_FALSE(report["pins"][0]["met"].get<bool>());
  EXPECT_GT(report["pins"][0]["earliest"].get<double>(), 0.5);
}

TEST_F(CliPins, BadPinsAreClearErrorsAndWriteNothing) {
  const std::pair<const char*, const char*> cases[] = {
      {" --pin tip:3", "expected POINT:INDEX@SECONDS"},
      {" --pin tip@3", "expected POINT:INDEX@SECONDS"},
      {" --pin :3@2", "expected POINT:INDEX@SECONDS"},
      {" --pin foo:3@2", "no --point 'foo'"},
      {" --pin 2:3@2", "no --point '2'"},
      {" --pin tip:x@2", "the sample index must be a whole number"},
      {" --pin tip:-1@2", "the sample index must be a whole number"},
      {" --pin tip:3@soon", "SECONDS must be a number"},
      {" --pin tip:3@nan", "SECONDS must be a number"},
      {" --pin tip:3@-1", "pin 1: its time must be a number of seconds"},
      {" --pin tip:500@2", "pin 1 (tip sample 500 at 2 s): the stroke has samples 0..180"},
      {" --pin tip:0@1", "the motion starts there, at 0 s"},
      {" --pin tip:30@0", "only the start is passed at 0 s"},
      {" --pin tip:120@2 --pin tip:60@3", "pin 2 (tip sample 60 at 3 s) comes before pin 1 (tip sample 120 at 2 s)"},
      {" --pin tip:60@2 --pin tip:60@3", "is the same place as pin 2"},
      {" --pin tip:60@2 --method pollard", "--pin works with --method decoupled or decoupled+"},
  };
  for (const auto& [args, message] : cases) {
    const auto r = RunCommand(Solve(args));
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.err;
    EXPECT_THAT(r.err, HasSubstr(message)) << args;
    EXPECT_FALSE(testing::FileExists(Path("t.csv"))) << args;
    EXPECT_FALSE(testing::FileExists(Path("r.json"))) << args;
  }
}

}  // namespace
}  // namespace sketchmimic
