// The bad-input corpus (tests/data/bad/MANIFEST.tsv): every malformed or
// hostile file gets exactly one clear line from the reader the tool uses,
// naming the file and what is wrong, and exit code 2 — never a crash or a hang.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "support/run_command.hpp"
#include "support/cli_fixture.hpp"
#include "support/test_support.hpp"

namespace sketchmimic {
namespace {

using testing::Cli;

namespace fs = std::filesystem;
using testing::Quote;
using testing::RunCommand;
using testing::SourcePath;
using ::testing::HasSubstr;

struct BadFile {
  std::string file, kind, expected;
  int exit_code = 2;
};

void PrintTo(const BadFile& b, std::ostream* os) { *os << b.file; }

std::vector<BadFile> Manifest() {
  std::ifstream in(SourcePath("tests/data/bad/MANIFEST.tsv"));
  std::vector<BadFile> entries;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::stringstream ss(line);
    BadFile b;
    std::string code;
    std::getline(ss, b.file, '\t');
    std::getline(ss, b.kind, '\t');
    std::getline(ss, code, '\t');
    std::getline(ss, b.expected);
    b.exit_code = std::stoi(code);
    entries.push_back(b);
  }
  return entries;
}

int Lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

TEST(BadInput, CorpusIsLargeAndEveryFileIsListed) {
  const auto entries = Manifest();
  EXPECT_GE(entries.size(), 40u);
  std::set<std::string> listed;
  for (const auto& e : entries) listed.insert(e.file);
  for (const auto& f : fs::directory_iterator(SourcePath("tests/data/bad"))) {
    const std::string name = f.path().filename().string();
    if (name == "MANIFEST.tsv") continue;
    EXPECT_TRUE(listed.count(name)) << name << " is in tests/data/bad but not in MANIFEST.tsv";
  }
}

class BadInputFile : public ::testing::TestWithParam<BadFile> {};

TEST_P(BadInputFile, GetsOneClearLineAndTheRightExitCode) {
  const BadFile& b = GetParam();
  const std::string path = SourcePath("tests/data/bad/" + b.file);
  ASSERT_TRUE(testing::FileExists(path)) << path;
  const std::string robot = " --robot " + Quote(SourcePath("robots/planar4.urdf"));
  if (b.kind == "check") {  // the file reads; its verdict is what is expected
    const auto r = RunCommand("timeout 60 " + Cli() + " check" + robot + " --traj " + Quote(path));
    EXPECT_EQ(r.exit_code, b.exit_code) << r.out << r.err;
    EXPECT_THAT(r.out, HasSubstr(b.expected));
    EXPECT_THAT(r.out, HasSubstr(b.exit_code == 0 ? "\nfeasible\n" : "NOT "));
    return;
  }
  const auto r = RunCommand("timeout 60 " + Cli() + " validate --kind " + b.kind + robot + " " + Quote(path));
  EXPECT_EQ(r.exit_code, b.exit_code) << r.out << r.err;
  if (b.exit_code == 0) {
    EXPECT_THAT(r.out, HasSubstr(b.expected));
    EXPECT_EQ(r.err, "");
    return;
  }
  EXPECT_EQ(Lines(r.err), 1) << r.err;
  EXPECT_THAT(r.err, ::testing::StartsWith("sketchmimic: "));
  EXPECT_THAT(r.err, HasSubstr(b.file)) << "the message must name the file";
  EXPECT_THAT(r.err, HasSubstr(b.expected));
}

std::string Name(const ::testing::TestParamInfo<BadFile>& info) {
  std::string n = info.param.file;
  for (char& c : n) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return n;
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadInputFile, ::testing::ValuesIn(Manifest()), Name);

// The same files through the commands a user would run them with.
TEST(BadInput, CommandsRefuseTheCorpusWithExitTwo) {
  testing::TempDir dir;
  const std::string planar4 = Quote(SourcePath("robots/planar4.urdf"));
  const std::string bad = SourcePath("tests/data/bad/");
  const std::string out = Quote(dir.path() + "/out.csv");
  const std::vector<std::pair<std::string, std::string>> runs = {
      {"robot info " + Quote(bad + "cyclic_tree.urdf"), "cyclic_tree.urdf"},
      {"robot info " + planar4 + " --limits " + Quote(bad + "huge_acceleration.limits.json"), "out of range"},
      {"solve --robot " + planar4 + " --point tip --sketch " + Quote(bad + "nan_sketch.csv") + " --out " + out,
       "nan_sketch.csv:3"},
      {"retime --robot " + planar4 + " --path " + Quote(bad + "decreasing_knots_path.json") + " --out " + out,
       "knots must not decrease"},
      {"check --robot " + planar4 + " --traj " + Quote(bad + "nan_traj.csv"), "nan_traj.csv:3"},
      {"mocap --bvh " + Quote(bad + "huge_frame_count.bvh") + " --joint Hips --out " + out, "10000000 frames"},
  };
  for (const auto& [args, expected] : runs) {
    const auto r = RunCommand("timeout 60 " + Cli() + " " + args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
    EXPECT_EQ(Lines(r.err), 1) << args << "\n" << r.err;
    EXPECT_THAT(r.err, HasSubstr(expected)) << args;
    EXPECT_FALSE(testing::FileExists(dir.path() + "/out.csv")) << args << ": nothing may be written";
  }
}

// A 100 MB stroke, made here: refused up front with its size, not parsed for minutes.
TEST(BadInput, HundredMegabyteStrokeIsRefusedWithItsSize) {
  testing::TempDir dir;
  const std::string path = dir.path() + "/huge_stroke.csv";
  {
    std::ofstream out(path);
    out << "t,x,y,z\n";
    const std::string row = "0.000000000,1.000000000,0.000000000,1.000000000\n";
    std::string block;
    for (int i = 0; i < 4096; ++i) block += row;
    while (out.tellp() < 100ll * 1000 * 1000) out << block;
  }
  ASSERT_GE(fs::file_size(path), 100'000'000u);
  const auto r = RunCommand(Cli() + " validate " + Quote(path));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("huge_stroke.csv: file is 95.4 MiB, over the 64.0 MiB limit"));
}

}  // namespace
}  // namespace sketchmimic
