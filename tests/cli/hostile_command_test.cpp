// The hostile user's round (issue 24): every case here broke a promise
// before the fix it names. A verdict must be true ("feasible",
// "collision-free"), a failed run must leave the user's files as they were,
// and bad arguments get one line naming the option and exit 2.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <csignal>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/file_util.hpp"
#include "support/cli_fixture.hpp"

namespace sketchmimic {
namespace {

namespace fs = std::filesystem;
using testing::Cli;
using testing::Quote;
using testing::RunCommand;
using testing::Slurp;
using testing::SourcePath;
using ::testing::HasSubstr;
using ::testing::Not;

std::string Planar4() { return " --robot " + Quote(SourcePath("robots/planar4.urdf")); }
std::string LoopsSketch() { return SourcePath("assets/sketches/planar4_loops.csv"); }
std::string Loops() { return " solve" + Planar4() + " --point tip --sketch " + Quote(LoopsSketch()); }

int Lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

class CliHostile : public testing::CliTest {
 protected:
  std::string WriteFile(const std::string& name, const std::string& text) {
    std::ofstream(Path(name)) << text;
    return Path(name);
  }
  // The loops solved once per test, at 250 Hz.
  std::string SolvedLoops() {
    const std::string out = Path("loops.csv");
    if (!fs::exists(out)) EXPECT_EQ(RunCommand(Cli() + Loops() + " --quiet --out " + Quote(out)).exit_code, 0);
    return out;
  }
  testing::CommandResult Check(const std::string& traj, const std::string& extra = "") {
    return RunCommand(Cli() + " check" + Planar4() + " --traj " + Quote(traj) + extra);
  }
};

// ------------------------------------------------------------ item 1

TEST_F(CliHostile, ATeleportWithZeroVelocitiesIsNotFeasibleInCsvAndRosYaml) {
  std::string csv = "t,joint1,qd_joint1,qdd_joint1\n", yaml = "joint_names: [joint1]\npoints:\n";
  for (int k = 0; k <= 10; ++k) {
    const double q = k < 5 ? 0.0 : 2.8;
    csv += std::to_string(0.01 * k) + "," + std::to_string(q) + ",0,0\n";
    yaml += "  - positions: [" + std::to_string(q) + "]\n    velocities: [0]\n    accelerations: [0]\n" +
            "    time_from_start: {sec: 0, nanosec: " + std::to_string(10000000 * k) + "}\n";
  }
  for (const std::string& file : {WriteFile("jump.csv", csv), WriteFile("jump.yaml", yaml)}) {
    const auto r = Check(file);
    EXPECT_EQ(r.exit_code, 1) << file << r.out << r.err;
    EXPECT_THAT(r.out, HasSubstr("velocity 186.6667 (joint1 at 0.045 s, from the positions)")) << file;
    EXPECT_THAT(r.out, HasSubstr("positions and velocities disagree: joint1 moves 2.8 rad from t = 0.0400 s")) << file;
    EXPECT_THAT(r.out, HasSubstr("NOT feasible")) << file;
  }
}

TEST_F(CliHostile, OneRadianAddedToOneRowOfTheToolsOwnOutputFails) {
  const std::string good = SolvedLoops();
  ASSERT_EQ(Check(good).exit_code, 0) << Check(good).out;
  std::ifstream in(good);
  std::string line, text;
  int row = 0;
  while (std::getline(in, line)) {
    if (!line.empty() && line[0] != '#' && line[0] != 't' && ++row == 300) {
      const size_t a = line.find(','), b = line.find(',', a + 1), c = line.find(',', b + 1);
      line = line.substr(0, b + 1) + std::to_string(std::stod(line.substr(b + 1, c - b - 1)) + 1.0) + line.substr(c);
    }
    text += line + "\n";
  }
  const auto r = Check(WriteFile("moved.csv", text));
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_THAT(r.out, HasSubstr("(joint2 at "));
  EXPECT_THAT(r.out, HasSubstr("positions and velocities disagree: joint2 moves"));
}

TEST_F(CliHostile, AFileWithPositionsOnlyIsCheckedFromItsPositions) {
  const auto r = Check(WriteFile("pos.csv", "t,joint1\n0,0\n0.01,0\n0.02,2.8\n0.03,2.8\n"));
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_THAT(r.out, HasSubstr("the file gives no velocities and accelerations: derived from its positions"));
  EXPECT_THAT(r.out, HasSubstr("NOT feasible"));
  // A slow one passes.
  std::string slow = "t,joint1\n";
  for (int k = 0; k <= 100; ++k) slow += std::to_string(0.01 * k) + "," + std::to_string(0.01 * (1 - std::cos(0.0314 * k))) + "\n";
  const auto ok = Check(WriteFile("slow.csv", slow));
  EXPECT_EQ(ok.exit_code, 0) << ok.out << ok.err;
}

// ------------------------------------------------------------ item 2

TEST_F(CliHostile, CheckLooksForSelfCollisionByDefaultAndSaysWhatItLeftOut) {
  // The G1 golf swing solved without collisions: its hands pass through its hips.
  const std::string g1 = " --robot " + Quote(SourcePath("robots/unitree_g1_29dof.urdf"));
  const std::string sketches = SourcePath("assets/sketches/");
  const auto solved = RunCommand(Cli() + " solve" + g1 + " --point left_rubber_hand --sketch " +
                                 Quote(sketches + "golf_left_hand.csv") + " --point right_rubber_hand --sketch " +
                                 Quote(sketches + "golf_right_hand.csv") + " --point head_link@0.03,0,0.4 --sketch " +
                                 Quote(sketches + "golf_head.csv") +
                                 " --control-points 24 --no-collision --quiet --out " + Quote(Path("golf.csv")));
  ASSERT_EQ(solved.exit_code, 0) << solved.err;
  const auto r = RunCommand(Cli() + " check" + g1 + " --traj " + Quote(Path("golf.csv")));
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_THAT(r.out, HasSubstr("COLLIDING (checked at every sample and 1 kHz between)"));
  EXPECT_THAT(r.out, HasSubstr("NOT collision-free"));
  EXPECT_THAT(r.out, HasSubstr("not checked: obstacles and floor (none given: --obstacles, --floor)"));
  EXPECT_THAT(r.out, HasSubstr("not checked: link pairs the robot's build keeps close or apart: "));
  // --no-collision says so too.
  const auto blind = RunCommand(Cli() + " check" + g1 + " --traj " + Quote(Path("golf.csv")) + " --no-collision");
  EXPECT_EQ(blind.exit_code, 0) << blind.out;
  EXPECT_THAT(blind.out, HasSubstr("not checked: collisions (--no-collision)"));
}

// ------------------------------------------------------------ items 3, 4

TEST_F(CliHostile, ARobotInsideAnObstacleCollidesAtEveryMarginAndNothingIsWritten) {
  const std::map<std::string, std::string> scenes = {
      {"box", R"({"obstacles": [{"name": "crate", "type": "box", "size": [20, 20, 20]}]})"},
      {"sky", R"({"obstacles": [{"name": "sky", "type": "plane", "normal": [0, 0, 1], "offset": 100}]})"},
      {"pillar", R"({"obstacles": [{"name": "pillar", "type": "cylinder", "radius": 0.05, "length": 10}]})"}};
  const std::string clean = SolvedLoops();
  for (const auto& [name, text] : scenes) {
    const std::string obstacles = " --obstacles " + Quote(WriteFile(name + ".json", text));
    for (const std::string margin : {"", " --collision-margin 0"}) {
      const auto r = RunCommand(Cli() + Loops() + obstacles + margin + " --out " + Quote(Path(name + ".csv")));
      EXPECT_EQ(r.exit_code, 1) << name << margin << r.out << r.err;
      EXPECT_THAT(r.err, HasSubstr("collides in every pose of the robot: ")) << name;
      EXPECT_THAT(r.err, HasSubstr("/ " + std::string(name == "box" ? "crate" : name))) << name;
      EXPECT_THAT(r.err, HasSubstr("(--allow-contact LINK,OBSTACLE)")) << name;
      EXPECT_FALSE(fs::exists(Path(name + ".csv"))) << name << margin;
      // And check says the same of a trajectory solved without the obstacle.
      const auto c = Check(clean, obstacles + margin);
      EXPECT_EQ(c.exit_code, 1) << name << margin << c.out;
      EXPECT_THAT(c.out, HasSubstr("NOT collision-free")) << name;
    }
  }
}

TEST_F(CliHostile, AnObstacleNamedLikeALinkIsRefused) {
  const std::string file = WriteFile("named.json", R"({"obstacles": [{"name": "link3", "type": "box", "size": [0.1, 0.1, 0.1], "xyz": [2, 0, 1]}]})");
  for (const std::string& command : {Cli() + Loops() + " --out " + Quote(Path("t.csv")),
                                     Cli() + " check" + Planar4() + " --traj " + Quote(SolvedLoops())}) {
    const auto r = RunCommand(command + " --obstacles " + Quote(file));
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(Lines(r.err), 1) << r.err;
    EXPECT_THAT(r.err, HasSubstr("named.json: obstacle 'link3' has the name of a link of robot 'planar4'"));
  }
}

// ------------------------------------------------------------ item 5

TEST_F(CliHostile, ACollidingResultGetsOneVerdictAndNoKeptClear) {
  // A 0.5 m box on the loops: stage 1 cannot keep every pair clear within its rounds.
  const std::string box = WriteFile("box.json", R"({"obstacles": [{"name": "box 1", "type": "box", "size": [0.5, 0.5, 0.5], "xyz": [2.8, 0, 1.3]}]})");
  const auto r = RunCommand(Cli() + Loops() + " --obstacles " + Quote(box) + " --out " + Quote(Path("t.csv")));
  if (r.exit_code == 0) {  // it found a clear path: then it says so, and only so
    EXPECT_THAT(r.out, HasSubstr("feasible at 1 kHz, collision-free"));
    EXPECT_THAT(r.out, Not(HasSubstr("COLLID")));
    return;
  }
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_THAT(r.out, HasSubstr("COLLIDES at 1 kHz (every limit holds)"));
  EXPECT_THAT(r.out, Not(HasSubstr("feasible at 1 kHz")));
  EXPECT_THAT(r.err, Not(HasSubstr("kept clear of")));
  EXPECT_FALSE(fs::exists(Path("t.csv")));
}

// ------------------------------------------------------------ item 6

TEST_F(CliHostile, AStrokeOutOfReachAndUnderTheFloorGivesWayAboveItAndIsExported) {
  // 4 s, out to 7 m from the base (planar4 reaches 6 m) and 2 m under it.
  std::string stroke = "t,x,y,z\n";
  for (int i = 0; i <= 120; ++i) {
    const double t = 4.0 * i / 120, u = t / 4.0;
    stroke += std::to_string(t) + "," + std::to_string(3.0 + 4.0 * u) + ",0," +
              std::to_string(1.0 - 3.0 * u + 0.5 * std::sin(M_PI * u)) + "\n";
  }
  const std::string sketch = WriteFile("deep.csv", stroke);
  const std::string floor75 = WriteFile("floor.json", R"({"obstacles": [{"name": "floor", "type": "plane", "normal": [0, 0, 1], "offset": -0.75, "support": true}]})");
  for (const std::string& floor : {std::string(" --floor"), " --obstacles " + Quote(floor75)}) {
    const std::string out = Path("deep_out.csv");
    fs::remove(out);
    const auto r = RunCommand(Cli() + " solve" + Planar4() + " --point tip --sketch " + Quote(sketch) + floor +
                              " --out " + Quote(out));
    ASSERT_EQ(r.exit_code, 0) << floor << r.out << r.err;
    EXPECT_THAT(r.out, HasSubstr("feasible at 1 kHz, collision-free")) << floor;
    EXPECT_THAT(r.err, HasSubstr("much of it is out of reach")) << floor;
    EXPECT_THAT(r.err, HasSubstr("warning: kept clear of tip / floor: from ")) << floor;
    const auto c = Check(out, floor);
    EXPECT_EQ(c.exit_code, 0) << floor << c.out;
  }
}

// ------------------------------------------------------------ item 7

TEST_F(CliHostile, DeeplyNestedJsonAndHugeNumbersGetOneLine) {
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  const std::string deep_value = "{\"gravity\": " + deep + "}";
  const std::map<std::string, std::string> kinds = {
      {"limits", deep_value}, {"path", "{\"joints\": " + deep + "}"}, {"scene", "{\"robot\": " + deep + "}"},
      {"trajectory", "{\"joint_names\": " + deep + "}"}};
  for (const auto& [kind, text] : kinds) {
    const std::string file = WriteFile("deep." + kind + ".json", text);
    const auto r = RunCommand(Cli() + " validate --kind " + kind + Planar4() + " " + Quote(file));
    EXPECT_EQ(r.exit_code, 2) << kind << r.err.substr(0, 300);
    EXPECT_EQ(Lines(r.err), 1) << kind;
    EXPECT_LT(r.err.size(), 400u) << kind;
    EXPECT_THAT(r.err, HasSubstr("nested deeper than the reader's limit")) << kind;
  }
  const auto far = RunCommand(Cli() + " solve" + Planar4() + " --point tip@1e155,0,0 --sketch " + Quote(LoopsSketch()) +
                              " --out " + Quote(Path("t.csv")));
  EXPECT_EQ(far.exit_code, 2) << far.err;
  EXPECT_THAT(far.err, HasSubstr("the offset is out of range"));
  std::string scene = Slurp(SourcePath("assets/scenes/planar4_loops.scene.json"));
  const size_t offset = scene.find("\"offset\": [");
  ASSERT_NE(offset, std::string::npos);
  scene.replace(offset, scene.find(']', offset) + 1 - offset, "\"offset\": [1e308, 0, 0]");
  const std::string robot = "\"robot\": \"" + SourcePath("robots/planar4.urdf") + "\"";
  const size_t r0 = scene.find("\"robot\": ");
  scene.replace(r0, scene.find(',', r0) - r0, robot);
  const auto s = RunCommand(Cli() + " validate --kind scene " + Quote(WriteFile("far.scene.json", scene)));
  EXPECT_EQ(s.exit_code, 2) << s.err;
  EXPECT_THAT(s.err, HasSubstr("offset: 1e+308 is out of range"));
}

// ------------------------------------------------------------ item 8

TEST_F(CliHostile, OutputsToDevicesAndFifosAreStreamedAndSymlinksWrittenThrough) {
  // /dev/null stays the device (the tool runs as root in CI).
  const auto null = RunCommand(Cli() + Loops() + " --quiet --out /dev/null");
  EXPECT_EQ(null.exit_code, 0) << null.err;
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  // A FIFO with a reader gets the whole file.
  const std::string fifo = Path("pipe");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const auto piped = RunCommand("(cat " + Quote(fifo) + " > " + Quote(Path("from_pipe.csv")) + " &) ; " + Cli() + Loops() +
                                " --quiet --out " + Quote(fifo) + "; sleep 0.3");
  EXPECT_EQ(piped.exit_code, 0) << piped.err;
  EXPECT_TRUE(fs::is_fifo(fifo));
  EXPECT_THAT(Slurp(Path("from_pipe.csv")), HasSubstr("t,joint1,"));
  // A FIFO nobody reads: refused at once, not a hang.
  const std::string lonely = Path("lonely");
  ASSERT_EQ(::mkfifo(lonely.c_str(), 0600), 0);
  const auto refused = RunCommand(Cli() + Loops() + " --quiet --out " + Quote(lonely));
  EXPECT_EQ(refused.exit_code, 2) << refused.err;
  EXPECT_THAT(refused.err, HasSubstr("a FIFO that nobody reads"));
  // A symlink is written through and stays a link.
  const std::string target = WriteFile("real.csv", "old");
  fs::create_symlink(target, Path("link.csv"));
  const auto linked = RunCommand(Cli() + Loops() + " --quiet --out " + Quote(Path("link.csv")));
  EXPECT_EQ(linked.exit_code, 0) << linked.err;
  EXPECT_TRUE(fs::is_symlink(Path("link.csv")));
  EXPECT_THAT(Slurp(target), HasSubstr("t,joint1,"));
}

// ------------------------------------------------------------ item 9

TEST_F(CliHostile, AFailedRunWritesNothingAndNeverOverwritesAnInput) {
  const std::string sketch = WriteFile("mine.csv", Slurp(LoopsSketch()));
  const std::string before = Slurp(sketch);
  const std::string solve = " solve" + Planar4() + " --point tip --sketch " + Quote(sketch);
  // --path-out is the sketch and --rate is 0: refused before anything is solved or written.
  const auto rate = RunCommand(Cli() + solve + " --rate 0 --path-out " + Quote(sketch) + " --report " +
                               Quote(Path("r.json")) + " --out " + Quote(Path("t.csv")));
  EXPECT_EQ(rate.exit_code, 2) << rate.err;
  EXPECT_THAT(rate.err, HasSubstr("(--rate)"));
  EXPECT_EQ(Slurp(sketch), before);
  EXPECT_FALSE(fs::exists(Path("r.json")));
  for (const std::string& flag : {" --path-out ", " --report ", " --out "}) {
    const auto same = RunCommand(Cli() + solve + flag + Quote(sketch) + (flag == " --out " ? "" : " --out " + Quote(Path("t.csv"))));
    EXPECT_EQ(same.exit_code, 2) << flag << same.err;
    EXPECT_THAT(same.err, HasSubstr("is the --sketch file: refusing to overwrite an input")) << flag;
    EXPECT_EQ(Slurp(sketch), before) << flag;
  }
  const auto robot = RunCommand(Cli() + solve + " --out " + Quote(SourcePath("robots/planar4.urdf")));
  EXPECT_EQ(robot.exit_code, 2);
  EXPECT_THAT(robot.err, HasSubstr("is the --robot file"));
  const auto folder = RunCommand(Cli() + solve + " --report " + Quote(Path("no/such/r.json")) + " --out " + Quote(Path("t.csv")));
  EXPECT_EQ(folder.exit_code, 2) << folder.err;
  EXPECT_THAT(folder.err, HasSubstr("--report"));
  EXPECT_FALSE(fs::exists(Path("t.csv")));
  // An infeasible result writes no report and no path either.
  const auto infeasible = RunCommand(Cli() + solve + " --limits " +
                                     Quote(WriteFile("weak.limits.json", R"({"effort": {"joint1": 1}})")) +
                                     " --tempo sketch --report " + Quote(Path("r.json")) + " --path-out " +
                                     Quote(Path("p.json")) + " --out " + Quote(Path("t.csv")));
  EXPECT_NE(infeasible.exit_code, 0);
  EXPECT_FALSE(fs::exists(Path("r.json")));
  EXPECT_FALSE(fs::exists(Path("p.json")));
  EXPECT_FALSE(fs::exists(Path("t.csv")));
}

// ------------------------------------------------------------ item 10

TEST_F(CliHostile, ReadersAndOptionsRefuseWhatTheyShould) {
  const std::string good = SolvedLoops();
  const std::map<std::string, std::pair<std::string, std::string>> cases = {
      {"joint twice", {" check" + Planar4() + " --traj " +
                           Quote(WriteFile("twice.json", R"({"joint_names": ["joint1", "joint1"], "points": [{"time_from_start": 0, "positions": [0, 0]}]})")),
                       "'joint1' is listed twice"}},
      {"duplicate yaml key",
       {" check" + Planar4() + " --traj " +
            Quote(WriteFile("dup.yaml", "joint_names: [joint1]\njoint_names: [joint2]\npoints:\n  - positions: [0]\n    time_from_start: {sec: 0, nanosec: 0}\n")),
        "duplicate key 'joint_names'"}},
      {"tolerance nan", {" check" + Planar4() + " --traj " + Quote(good) + " --tolerance nan", "--tolerance must be"}},
      {"tolerance -1", {" check" + Planar4() + " --traj " + Quote(good) + " --tolerance -1", "--tolerance must be"}},
      {"hold with text", {" check" + Planar4() + " --traj " + Quote(good) + " --hold 0.5rad,0,0,0", "--hold value 1 '0.5rad'"}},
      {"contact with itself", {Loops().substr(0) + " --allow-contact link4,link4 --out " + Quote(Path("t.csv")), "names one thing twice"}},
      {"long sketch", {" solve" + Planar4() + " --point tip --sketch " +
                           Quote(WriteFile("long.csv", "t,x,y,z\n0,3,0,1\n10000000,3.5,0,1\n")) +
                           " --tempo sketch --out " + Quote(Path("t.csv")),
                       "(--max-duration)"}},
      {"bom", {" validate --kind sketch " + Quote(WriteFile("bom.csv", "\xEF\xBB\xBFt,x,y,z\n0,1,0,1\n1,2,0,1\n")), ""}},
      {"folder as a mesh", {" validate --kind mesh " + Quote(dir_.path()), "is a directory, not a mesh file"}},
  };
  for (const auto& [what, c] : cases) {
    const auto r = RunCommand(Cli() + c.first);
    if (c.second.empty()) {
      EXPECT_EQ(r.exit_code, 0) << what << r.err;
      continue;
    }
    EXPECT_EQ(r.exit_code, 2) << what << r.out << r.err;
    EXPECT_EQ(Lines(r.err), 1) << what << r.err;
    EXPECT_THAT(r.err, HasSubstr(c.second)) << what;
  }
  EXPECT_FALSE(fs::exists(Path("t.csv")));
  // A path of 100 000 characters is not echoed whole.
  const auto long_path = RunCommand(Cli() + " check" + Planar4() + " --traj " + std::string(100000, 'x') + ".csv");
  EXPECT_EQ(long_path.exit_code, 2);
  EXPECT_LT(long_path.err.size(), 600u);
}

// A write killed by SIGTERM leaves no hidden temporary file beside its target.
TEST_F(CliHostile, ASignalDuringAWriteLeavesNoTemporaryFile) {
  const std::string target = Path("big.txt");
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    InstallTemporaryFileCleanup();
    const std::string content(64 << 20, 'x');
    for (;;) (void)WriteFileAtomic(target, content);  // until killed, almost always inside a write
  }
  ::usleep(400000);
  ::kill(pid, SIGTERM);
  int status = 0;
  ::waitpid(pid, &status, 0);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM);
  for (const auto& entry : fs::directory_iterator(dir_.path())) {
    EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos) << entry.path();
  }
}

TEST_F(CliHostile, ASceneRefusesWhatTheCliRefuses) {
  std::string scene = Slurp(SourcePath("assets/scenes/planar4_loops.scene.json"));
  const size_t r0 = scene.find("\"robot\": ");
  scene.replace(r0, scene.find(',', r0) - r0, "\"robot\": \"" + SourcePath("robots/planar4.urdf") + "\"");
  const auto validate = [&](const std::string& text) {
    return RunCommand(Cli() + " validate --kind scene " + Quote(WriteFile("s.scene.json", text)));
  };
  ASSERT_EQ(validate(scene).exit_code, 0) << validate(scene).err;
  std::string allow = scene;
  allow.replace(allow.find("\"collision\": {"), 14, "\"collision\": {\"allow\": [[\"link4\", \"hook\"]], ");
  EXPECT_THAT(validate(allow).err, HasSubstr("collision.allow[0]: robot 'planar4' has no link and the scene no obstacle named 'hook'"));
  std::string points = scene;
  const size_t k = points.rfind("\"control_points\": ");
  ASSERT_NE(k, std::string::npos);
  points.replace(k, points.find_first_of(",}\n", k) - k, "\"control_points\": 4294967312");
  const auto big = validate(points);
  EXPECT_EQ(big.exit_code, 2);
  EXPECT_THAT(big.err, HasSubstr("solver.control_points: expected 0 (automatic) or an integer in [4, 1000], got 4294967312"));
  std::string robot = scene;
  robot.replace(robot.find("\"robot\": "), robot.find(',', robot.find("\"robot\": ")) - robot.find("\"robot\": "), "\"robot\": 42");
  EXPECT_THAT(validate(robot).err, HasSubstr("robot: expected the path of the robot's URDF, got 42"));
}

}  // namespace
}  // namespace sketchmimic
