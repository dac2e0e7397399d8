// End-to-end jerk limits and limit margins: `solve` holds the shipped jerk
// limits by default (qddd columns, report keys, zero acceleration at both
// ends), `--no-jerk` gives the paper's scaling (which `check` then rejects
// against the jerk limits), and `--limit-scale` leaves a margin that `check`
// measures against the full limits.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "support/cli_fixture.hpp"

namespace sketchmimic {
namespace {

using testing::Cli;
using testing::Quote;
using testing::RunCommand;
using testing::SourcePath;
using ::testing::HasSubstr;
using ::testing::Not;

std::string Planar4() { return " --robot " + Quote(SourcePath("robots/planar4.urdf")); }
std::string Solve() {
  return " solve" + Planar4() + " --point tip --sketch " + Quote(SourcePath("assets/sketches/planar4_loops.csv")) +
         " --alpha 1e-7";
}

using testing::Slurp;

class CliJerk : public testing::CliTest {};

TEST_F(CliJerk, SolvesHoldTheShippedJerkLimitsByDefault) {
  const auto r = RunCommand(Cli() + Solve() + " --rate 1000 --out " + Quote(Path("t.csv")) + " --report " +
                            Quote(Path("r.json")));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("jerk-limited; the jerk-free time-optimal duration on this path is "));
  EXPECT_THAT(r.out, HasSubstr(", jerk "));
  const std::string csv = Slurp(Path("t.csv"));
  EXPECT_THAT(csv, HasSubstr("tau_joint4,qddd_joint1,qddd_joint2,qddd_joint3,qddd_joint4\n"));
  const auto report = Report("r.json");
  EXPECT_TRUE(report["jerk_limited"].get<bool>());
  EXPECT_LE(report["max_ratio"]["jerk"].get<double>(), 1.001);
  EXPECT_GT(report["jerk_free_duration"].get<double>(), 0.0);
  EXPECT_LE(report["jerk_free_duration"].get<double>(), report["duration"].get<double>());
  const auto check = RunCommand(Cli() + " check" + Planar4() + " --traj " + Quote(Path("t.csv")));
  EXPECT_EQ(check.exit_code, 0) << check.out << check.err;
  EXPECT_THAT(check.out, HasSubstr(", jerk "));
  EXPECT_THAT(check.out, Not(HasSubstr("starts with acceleration")));
}

TEST_F(CliJerk, NoJerkGivesThePapersScalingWhichBreaksTheJerkLimits) {
  const auto r = RunCommand(Cli() + Solve() + " --no-jerk --rate 1000 --out " + Quote(Path("t.csv")) + " --report " +
                            Quote(Path("r.json")));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(Slurp(Path("t.csv")), Not(HasSubstr("qddd_")));
  EXPECT_FALSE(Report("r.json")["jerk_limited"].get<bool>());
  EXPECT_TRUE(Report("r.json")["max_ratio"]["jerk"].is_null());
  const std::string check = Cli() + " check" + Planar4() + " --traj " + Quote(Path("t.csv"));
  const auto strict = RunCommand(check);
  EXPECT_EQ(strict.exit_code, 1) << strict.out;
  EXPECT_THAT(strict.out, HasSubstr("at zero acceleration"));
  EXPECT_THAT(strict.out, HasSubstr("NOT feasible"));
  const auto relaxed = RunCommand(check + " --no-jerk");
  EXPECT_EQ(relaxed.exit_code, 0) << relaxed.out;
}

TEST_F(CliJerk, LimitScaleLeavesAMarginThatCheckMeasures) {
  ASSERT_EQ(RunCommand(Cli() + Solve() + " --out " + Quote(Path("full.csv")) + " --report " + Quote(Path("full.json")))
                .exit_code,
            0);
  const auto r = RunCommand(Cli() + Solve() + " --limit-scale 0.8 --rate 1000 --out " + Quote(Path("t.csv")) +
                            " --report " + Quote(Path("r.json")));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_GT(Report("r.json")["duration"].get<double>(), Report("full.json")["duration"].get<double>());
  // Against the full limits nothing comes above 80 % (the planning limits), within the check's tolerance.
  const auto check = RunCommand(Cli() + " check" + Planar4() + " --tolerance 0 --traj " + Quote(Path("t.csv")));
  ASSERT_EQ(check.exit_code, 0) << check.out;
  const std::string ratios = check.out.substr(check.out.find("worst ratios:"));
  for (const char* kind : {"velocity ", "acceleration ", "jerk "}) {
    const size_t at = ratios.find(kind);
    ASSERT_NE(at, std::string::npos) << kind;
    EXPECT_LE(std::stod(ratios.substr(at + std::string(kind).size())), 0.8 * 1.001) << kind << " in " << ratios;
  }
  // Retime takes the same margin.
  ASSERT_EQ(RunCommand(Cli() + Solve() + " --out " + Quote(Path("x.csv")) + " --path-out " + Quote(Path("p.json")))
                .exit_code,
            0);
  const auto retimed = RunCommand(Cli() + " retime" + Planar4() + " --path " + Quote(Path("p.json")) +
                                  " --limit-scale 0.7 --no-jerk --out " + Quote(Path("rt.csv")));
  ASSERT_EQ(retimed.exit_code, 0) << retimed.err;
  EXPECT_EQ(RunCommand(Cli() + " check" + Planar4() + " --no-jerk --traj " + Quote(Path("rt.csv"))).exit_code, 0);
}

TEST_F(CliJerk, ALimitScaleOutsideZeroToOneIsAUsageError) {
  for (const char* bad : {"0", "1.5", "-0.2", "nan"}) {
    const auto r = RunCommand(Cli() + Solve() + " --limit-scale " + bad + " --out " + Quote(Path("t.csv")));
    EXPECT_EQ(r.exit_code, 2) << bad << ": " << r.err;
    EXPECT_THAT(r.err, HasSubstr("--limit-scale must be in (0, 1]")) << bad;
    EXPECT_FALSE(testing::FileExists(Path("t.csv")));
  }
}

}  // namespace
}  // namespace sketchmimic
