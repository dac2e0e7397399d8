// sketchmimic-paper (bench/paper/) in quick mode: every section, figure and
// scene of docs/results.md, and its refusal to overwrite the published page.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "io/scene_io.hpp"
#include "support/run_command.hpp"
#include "support/cli_fixture.hpp"
#include "support/test_support.hpp"

namespace sketchmimic {
namespace {

using testing::Slurp;

using testing::Quote;
using testing::RunCommand;
using ::testing::HasSubstr;

std::string Paper() { return Quote(testing::BuiltExecutable("sketchmimic-paper")); }

TEST(PaperHarness, QuickRunWritesEverySectionFigureAndScene) {
  testing::TempDir dir;
  const auto r = RunCommand(Paper() + " --quick --no-render --out-dir " + Quote(dir.path()) +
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

TEST(PaperHarness, QuickModeRefusesToOverwriteThePublishedPage) {
  const auto r = RunCommand(Paper() + " --quick");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--out-dir"));
}

}  // namespace
}  // namespace sketchmimic
