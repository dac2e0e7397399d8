// End-to-end collisions: a planar4 stroke that drove the arm through the floor
// stays above it at every 1 kHz sample with --obstacles (and `check
// --obstacles` agrees, while it rejects the floor-blind result), a stroke
// that runs through the floor gives way with a warning and stays clear, and
// `robot collision-pairs` writes the shipped kind of file.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "support/cli_fixture.hpp"

namespace sketchmimic {
namespace {

using testing::Cli;
using testing::Quote;
using testing::RunCommand;
using testing::Slurp;
using testing::SourcePath;
using ::testing::HasSubstr;
using ::testing::Not;

std::string Planar4() { return " --robot " + Quote(SourcePath("robots/planar4.urdf")); }
std::string Floor() { return " --obstacles " + Quote(SourcePath("assets/obstacles/floor.obstacles.json")); }
std::string Loops() {
  return " solve" + Planar4() + " --point tip --sketch " + Quote(SourcePath("assets/sketches/planar4_loops.csv"));
}

class CliCollision : public testing::CliTest {
 protected:
  // A tip stroke that ends 1.4 m under the floor.
  std::string BelowTheFloor() {
    std::ofstream out(Path("below.csv"));
    out << "t,x,y,z\n";
    for (int i = 0; i <= 60; ++i) {
      const double t = i / 30.0;
      out << t << "," << 3.0 + 0.5 * std::cos(t) << ",0," << 1.0 - 1.2 * t << "\n";
    }
    return Path("below.csv");
  }
};

TEST_F(CliCollision, AFloorKeepsThePlanar4LoopsAboveItAtEverySample) {
  // Without the floor the arm swings metres under it: check --obstacles says so.
  ASSERT_EQ(RunCommand(Cli() + Loops() + " --no-collision --rate 1000 --out " + Quote(Path("blind.csv"))).exit_code, 0);
  const auto blind = RunCommand(Cli() + " check" + Planar4() + " --traj " + Quote(Path("blind.csv")) + Floor());
  EXPECT_EQ(blind.exit_code, 1) << blind.out << blind.err;
  EXPECT_THAT(blind.out, HasSubstr("COLLIDING (checked at every sample and 1 kHz between): "));
  EXPECT_THAT(blind.out, HasSubstr("; closest link"));
  EXPECT_THAT(blind.out, HasSubstr("/ floor overlap"));
  EXPECT_THAT(blind.out, HasSubstr("NOT collision-free"));
  // With it: collision-free at 1 kHz in the solve's own check, the report and check.
  const auto r = RunCommand(Cli() + Loops() + Floor() + " --rate 1000 --out " + Quote(Path("t.csv")) + " --report " +
                            Quote(Path("r.json")));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("collision-free at 1 kHz: closest "));
  const auto c = Report("r.json")["collision"];
  EXPECT_TRUE(c["collision_free"].get<bool>());
  EXPECT_GE(c["min_distance"].get<double>(), 0.01 - 1e-4);
  EXPECT_EQ(c["margin"].get<double>(), 0.01);
  EXPECT_EQ(c["samples_within_margin"].get<int>(), 0);
  const auto check = RunCommand(Cli() + " check" + Planar4() + " --traj " + Quote(Path("t.csv")) + Floor());
  EXPECT_EQ(check.exit_code, 0) << check.out << check.err;
  EXPECT_THAT(check.out, HasSubstr("collision-free at every sample"));
  // The floor file says the robot stands on it: the base and the first link,
  // on it in the neutral pose, may touch it, and check says it left them out.
  EXPECT_THAT(check.out, HasSubstr("not checked: allowed contacts: 2 pairs (support 2)"));
}

// An obstacle's own margin (issue 26's new-setting exercise): the same floor
// asking for 8 cm keeps the tip of a stroke drawn through it 8 cm above it,
// where the scene's 1 cm margin let it come to about 1 cm; the verdict, the
// report and `check` all hold the pair to the floor's own margin.
TEST_F(CliCollision, AnObstaclesOwnMarginIsKeptAndSaid) {
  const std::string wide = Path("wide_floor.json");
  std::ofstream(wide) << R"({"obstacles": [{"name": "floor", "type": "plane", "normal": [0, 0, 1], "offset": 0.0,)"
                         R"( "support": true, "margin": 0.08}]})";
  const std::string through = " solve" + Planar4() + " --point tip --sketch " + Quote(BelowTheFloor());
  ASSERT_EQ(RunCommand(Cli() + through + Floor() + " --rate 1000 --out " + Quote(Path("near.csv"))).exit_code, 0);
  const auto near = RunCommand(Cli() + " check" + Planar4() + " --traj " + Quote(Path("near.csv")) + " --obstacles " +
                               Quote(wide));
  EXPECT_EQ(near.exit_code, 1) << near.out << near.err;
  EXPECT_THAT(near.out, HasSubstr("(its own 80 mm)"));
  const auto r = RunCommand(Cli() + through + " --obstacles " + Quote(wide) + " --rate 1000 --out " +
                            Quote(Path("far.csv")) + " --report " + Quote(Path("r.json")));
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_THAT(r.out, HasSubstr("(margin 10 mm; its own 80 mm)"));
  const auto c = Report("r.json")["collision"];
  EXPECT_TRUE(c["collision_free"].get<bool>());
  EXPECT_EQ(c["min_pair_margin"].get<double>(), 0.08);
  EXPECT_THAT(c["min_pair"].get<std::string>(), HasSubstr("/ floor"));
  EXPECT_GE(c["min_distance"].get<double>(), 0.08 - 1e-4);
  const auto far = RunCommand(Cli() + " check" + Planar4() + " --traj " + Quote(Path("far.csv")) + " --obstacles " +
                              Quote(wide));
  EXPECT_EQ(far.exit_code, 0) << far.out << far.err;
  // A margin out of range is refused, naming the file and the key.
  const std::string bad = Path("bad_floor.json");
  std::ofstream(bad) << R"({"obstacles": [{"name": "floor", "type": "plane", "normal": [0, 0, 1], "offset": 0.0,)"
                        R"( "margin": -0.1}]})";
  const auto refused = RunCommand(Cli() + Loops() + " --obstacles " + Quote(bad) + " --out " + Quote(Path("x.csv")));
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_THAT(refused.err, HasSubstr("bad_floor.json"));
  EXPECT_THAT(refused.err, HasSubstr("\"margin\" must be a number of metres in [0, 1]"));
}

TEST_F(CliCollision, AStrokeThroughTheFloorGivesWayAndSaysWhere) {
  const auto r = RunCommand(Cli() + " solve" + Planar4() + " --point tip --sketch " + Quote(BelowTheFloor()) + Floor() +
                            " --out " + Quote(Path("t.csv")) + " --report " + Quote(Path("r.json")));
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_THAT(r.err, HasSubstr("warning: kept clear of tip / floor: from "));
  EXPECT_THAT(r.err, HasSubstr("the robot is up to "));
  // Regression (issue 27, item 5): it also said "16 control points are too
  // few for this stroke (try 32)"; at 32 the RMS was the same. The floor, not
  // the control points, keeps the tip away: no advice that cannot help.
  EXPECT_THAT(r.err, Not(HasSubstr("control points")));
  EXPECT_THAT(r.err, Not(HasSubstr("out of reach")));
  EXPECT_TRUE(Report("r.json")["collision"]["collision_free"].get<bool>());
  const auto check = RunCommand(Cli() + " check" + Planar4() + " --traj " + Quote(Path("t.csv")) + Floor());
  EXPECT_EQ(check.exit_code, 0) << check.out << check.err;
}

TEST_F(CliCollision, BadCollisionArgumentsExitTwoWithOneLine) {
  const std::string out = " --out " + Quote(Path("t.csv"));
  const auto margin = RunCommand(Cli() + Loops() + " --collision-margin -1" + out);
  EXPECT_EQ(margin.exit_code, 2);
  EXPECT_THAT(margin.err, HasSubstr("--collision-margin must be in [0, 1] m, got -1"));
  const auto missing = RunCommand(Cli() + Loops() + " --obstacles " + Quote(Path("nope.json")) + out);
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_THAT(missing.err, HasSubstr("nope.json"));
  const auto one_name = RunCommand(Cli() + Loops() + " --allow-contact tip" + out);
  EXPECT_EQ(one_name.exit_code, 2);
  EXPECT_THAT(one_name.err, HasSubstr("--allow-contact takes two names separated by a comma"));
  const auto unknown = RunCommand(Cli() + Loops() + " --allow-contact tip,table" + out);
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_THAT(unknown.err, HasSubstr("no link with collision geometry or obstacle is named 'table'"));
}

TEST_F(CliCollision, CollisionPairsWritesTheSkippedPairsAndKeepsUserPairs) {
  const std::string file = Path("p.json");
  {
    std::ofstream out(file);
    out << R"({"robot": "planar4", "disabled": [{"a": "link1", "b": "link4", "reason": "user"}]})";
  }
  const auto r = RunCommand(Cli() + " robot collision-pairs " + Quote(SourcePath("robots/planar4.urdf")) +
                            " --samples 500 --out " + Quote(file));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("link pairs not checked (adjacent 6, user 1) from 500 samples"));
  const std::string text = Slurp(file);
  EXPECT_THAT(text, HasSubstr(R"("a":"link1","b":"link4","reason":"user")"));
  EXPECT_THAT(text, HasSubstr(R"("a":"link1","b":"link2","reason":"adjacent")"));
}

}  // namespace
}  // namespace sketchmimic

namespace sketchmimic {
namespace {

// A ball beside planar4's loops: the path kept clear of it ends in a pose
// the shoulder can barely hold, so the fastest timing crawls there for
// years. The refusal says where the time goes (it said only "too tight").
TEST(CliCollisionCrawl, APathThatCrawlsAtItsEndIsRefusedSayingWhere) {
  testing::TempDir dir;
  const std::string ball = dir.path() + "/ball.json";
  std::ofstream(ball) << R"({"obstacles": [{"name": "ball", "type": "sphere", "xyz": [1.4, 0, 1.6], "radius": 0.12}]})";
  const auto r = testing::RunCommand(testing::Cli() + Loops() + " --obstacles " + testing::Quote(ball) +
                                     " --floor --control-points 16 --out " + testing::Quote(dir.path() + "/t.csv"));
  EXPECT_EQ(r.exit_code, 1) << r.err;  // infeasible, as every "no feasible motion"
  EXPECT_THAT(r.err, HasSubstr("the limits are too tight for this path"));
  EXPECT_THAT(r.err, HasSubstr("of it at the path's end"));
  EXPECT_FALSE(testing::FileExists(dir.path() + "/t.csv"));
}

}  // namespace
}  // namespace sketchmimic
