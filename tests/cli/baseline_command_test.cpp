// End-to-end: `sketchmimic solve --method ...` for the paper's baselines, and
// `sketchmimic bench paper` in quick mode (tables, figures, scenes).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "io/scene_io.hpp"
#include "support/run_command.hpp"
#include "support/test_support.hpp"

namespace sketchmimic {
namespace {

using testing::Quote;
using testing::RunCommand;
using testing::SourcePath;
using ::testing::HasSubstr;

std::string Cli() { return Quote(testing::BuiltExecutable("sketchmimic")); }
std::string Loops() {
  return " --robot " + Quote(SourcePath("robots/planar4.urdf")) + " --point tip --sketch " +
         Quote(SourcePath("assets/sketches/planar4_loops.csv"));
}

std::string Slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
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
    const auto check = RunCommand(Cli() + " check --robot " + Quote(SourcePath("robots/planar4.urdf")) + " --traj " +
                                  Quote(out));
    EXPECT_EQ(check.exit_code, 0) << check.out << check.err;
  }
}

TEST(CliMethods, UnknownMethodIsAUsageError) {
  testing::TempDir dir;
  const auto r = RunCommand(Cli() + " solve" + Loops() + " --method fastest --out " + Quote(dir.path() + "/t.csv"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--method"));
  EXPECT_FALSE(testing::FileExists(dir.path() + "/t.csv"));
}

TEST(CliBenchPaper, QuickRunWritesEverySectionFigureAndScene) {
  testing::TempDir dir;
  const auto r = RunCommand(Cli() + " bench paper --quick --no-render --out-dir " + Quote(dir.path()) +
                            " --scenes-dir " + Quote(dir.path() + "/scenes"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string md = Slurp(dir.path() + "/results.md");
  for (const char* section : {"## Table I", "## Fig. 5", "### Pollard", "## Fig. 6", "## Fig. 7", "## Hello"}) {
    EXPECT_THAT(md, HasSubstr(section));
    EXPECT_THAT(r.out, HasSubstr(section));  // the page is what the command printed
  }
  EXPECT_THAT(md, HasSubstr("quick mode"));
  EXPECT_THAT(md, ::testing::Not(HasSubstr("FAIL")));
  for (const char* fig : {"fig3_alpha", "fig5_methods", "fig6_hammer", "fig7_golf", "hello_tx90l"}) {
    EXPECT_TRUE(testing::FileExists(dir.path() + "/results/" + fig + ".png")) << fig;
  }
  for (const char* scene : {"planar4_loops", "planar4_hammer", "g1_golf", "tx90l_hello"}) {
    auto s = ReadSceneFile(dir.path() + "/scenes/" + std::string(scene) + ".scene.json");
    ASSERT_TRUE(s.ok()) << s.status().message();
    EXPECT_TRUE(s->result.has_value()) << scene;
    EXPECT_TRUE(testing::FileExists(s->robot_resolved)) << s->robot_resolved;
  }
}

TEST(CliBenchPaper, QuickModeRefusesToOverwriteThePublishedPage) {
  const auto r = RunCommand(Cli() + " bench paper --quick");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--out-dir"));
}

}  // namespace
}  // namespace sketchmimic
