// `sketchmimic simulate` end to end: a certified result is tracked (exit 0,
// the report and the simulated trajectory written), the same motion at
// twice its speed is not (exit 1, what failed first), and bad input is
// refused with exit 2 naming the option or file, writing nothing.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <iomanip>
#include <sstream>

#include "support/cli_fixture.hpp"

namespace sketchmimic {
namespace {

using testing::Cli;
using testing::Quote;
using testing::RunCommand;
using testing::Slurp;
using testing::SourcePath;
using ::testing::HasSubstr;

std::string Planar4() { return " --robot " + Quote(SourcePath("robots/planar4.urdf")); }
std::string Loops() { return Quote(SourcePath("assets/sketches/planar4_loops.csv")); }

class CliSimulate : public testing::CliTest {
 protected:
  // A certified planar4 result (self-collision checked, as solve does by default).
  std::string Solved() {
    const std::string out = Path("loops.csv");
    const auto r = RunCommand(Cli() + " solve" + Planar4() + " --point tip --sketch " + Loops() + " --out " + Quote(out));
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return out;
  }
  // The same motion twice as fast (times halved, velocities doubled, accelerations x4).
  std::string Doubled(const std::string& csv) {
    std::istringstream in(Slurp(csv));
    std::ostringstream out;
    std::string line, header;
    std::vector<std::string> names;
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == '#') continue;
      if (names.empty()) {
        std::stringstream ss(line);
        for (std::string c; std::getline(ss, c, ',');) names.push_back(c);
        out << line << "\n";
        continue;
      }
      std::stringstream ss(line);
      size_t k = 0;
      for (std::string c; std::getline(ss, c, ','); ++k) {
        double v = std::stod(c);
        const std::string& n = names[k];
        if (n == "t") v /= 2;
        else if (n.rfind("qddd_", 0) == 0) v *= 8;
        else if (n.rfind("qdd_", 0) == 0) v *= 4;
        else if (n.rfind("qd_", 0) == 0) v *= 2;
        out << (k ? "," : "") << std::setprecision(17) << v;
      }
      out << "\n";
    }
    return dir_.Write("fast.csv", out.str());
  }
};

TEST_F(CliSimulate, ACertifiedResultIsTrackedAndItsReplayWritten) {
  const std::string traj = Solved();
  const auto r = RunCommand(Cli() + " simulate" + Planar4() + " --traj " + Quote(traj) + " --point tip --sketch " +
                            Loops() + " --report " + Quote(Path("sim.json")) + " --out " + Quote(Path("sim.csv")));
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_THAT(r.out, HasSubstr("MuJoCo 2.2.2, pd controller"));
  EXPECT_THAT(r.out, HasSubstr("point tip: drifted up to"));
  EXPECT_THAT(r.out, HasSubstr("no contact among the"));
  EXPECT_THAT(r.out, HasSubstr("\ntracked (within 0.02 rad, 10 mm"));
  const auto report = Report("sim.json");
  EXPECT_TRUE(report["tracked"].get<bool>());
  EXPECT_EQ(report["joints"].size(), 4u);
  EXPECT_EQ(report["timestep"].get<double>(), 0.001);
  EXPECT_LE(report["joints"][0]["max_error"].get<double>(), 0.02);
  EXPECT_TRUE(report["points"][0].contains("stroke_distance_simulated"));
  // The replay at 1 kHz, readable by check.
  EXPECT_THAT(Slurp(Path("sim.csv")), HasSubstr("MuJoCo replay at 1000 Hz"));
  const auto check = RunCommand(Cli() + " check" + Planar4() + " --traj " + Quote(Path("sim.csv")) + " --no-jerk");
  EXPECT_NE(check.exit_code, 2) << check.err;
}

// Standing, the replay's file has the pelvis's pose on the free base beside
// the joints (base_x ... base_qz), and check reads it back.
TEST_F(CliSimulate, AStandingReplayWritesTheBasesPoseBesideTheJoints) {
  const std::string g1 = " --robot " + Quote(SourcePath("robots/unitree_g1_29dof.urdf"));
  const std::string feet = " --stance left_ankle_roll_link,right_ankle_roll_link";
  const std::string still = dir_.Write("still.csv", "t,waist_yaw_joint\n0,0\n0.5,0\n");
  const auto r = RunCommand(Cli() + " simulate" + g1 + feet + " --traj " + Quote(still) + " --out " +
                            Quote(Path("sim.csv")) + " --report " + Quote(Path("sim.json")));
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  std::istringstream in(Slurp(Path("sim.csv")));
  std::string line, header;
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (header.empty()) {
      header = line;
      continue;
    }
    std::vector<double> row;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) row.push_back(std::stod(c));
    rows.push_back(std::move(row));
  }
  EXPECT_THAT(header, HasSubstr(",base_x,base_y,base_z,base_qw,base_qx,base_qy,base_qz"));
  ASSERT_GT(rows.size(), 1000u);  // 1.5 s at 2 kHz with the hold
  for (const auto& row : {rows.front(), rows.back()}) {
    const size_t b = row.size() - 7;
    EXPECT_LT(std::hypot(row[b], row[b + 1], row[b + 2]), 0.005) << "the pelvis stays where it stood";
    const double norm = std::sqrt(row[b + 3] * row[b + 3] + row[b + 4] * row[b + 4] + row[b + 5] * row[b + 5] +
                                  row[b + 6] * row[b + 6]);
    EXPECT_NEAR(norm, 1.0, 1e-9) << "a unit quaternion";
    EXPECT_GT(row[b + 3], 0.999) << "upright";
  }
  const auto check = RunCommand(Cli() + " check" + g1 + feet + " --traj " + Quote(Path("sim.csv")));
  EXPECT_NE(check.exit_code, 2) << check.err;
}

TEST_F(CliSimulate, TheSameMotionAtTwiceItsSpeedIsNotTracked) {
  const std::string fast = Doubled(Solved());
  const auto r = RunCommand(Cli() + " simulate" + Planar4() + " --traj " + Quote(fast) + " --report " +
                            Quote(Path("sim.json")));
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_THAT(r.out, HasSubstr("NOT tracked: "));
  const auto report = Report("sim.json");
  EXPECT_FALSE(report["tracked"].get<bool>());
  EXPECT_FALSE(report["first_failure"].get<std::string>().empty());
}

TEST_F(CliSimulate, AShippedScenesStoredResultIsReplayedWithItsPointsAndCollisions) {
  const auto r = RunCommand(Cli() + " simulate --scene " + Quote(SourcePath("assets/scenes/tx90l_hello.scene.json")));
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_THAT(r.out, HasSubstr("(its result at 1 kHz)"));
  EXPECT_THAT(r.out, HasSubstr("point tool0: drifted up to"));
  EXPECT_THAT(r.out, HasSubstr("farthest from its stroke"));
}

TEST_F(CliSimulate, BadInputIsRefusedWithExitTwoAndNothingWritten) {
  const std::string traj = Solved();
  const std::string base = Cli() + " simulate" + Planar4() + " --traj " + Quote(traj);
  struct Case {
    std::string args, says;
  };
  const std::vector<Case> cases = {
      {" --controller bang-bang", "--controller must be pd or computed-torque"},
      {" --kp -1", "--kp and --kd must be finite numbers >= 0"},
      {" --kd nan", "--kp and --kd"},
      {" --settle-time 100", "--hold must be in [0, 60] s"},
      {" --max-error 0", "thresholds"},
      {" --out " + Quote(traj), "--out"},
      {" --report " + Quote(SourcePath("robots/planar4.urdf")), "--report"},
      {" --point nowhere", "nowhere"},
      {" --point tip --sketch a.csv --sketch b.csv", "one --sketch per --point"},
      {" --scene x.scene.json", "--scene brings its robot"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.args);
    const auto r = RunCommand(base + c.args + " --report " + Quote(Path("never.json")));
    EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
    EXPECT_THAT(r.err, HasSubstr(c.says));
    EXPECT_FALSE(testing::FileExists(Path("never.json")));
  }
  const auto missing = RunCommand(Cli() + " simulate" + Planar4() + " --traj " + Quote(Path("none.csv")));
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_THAT(missing.err, HasSubstr("none.csv"));
  const auto nothing = RunCommand(Cli() + " simulate");
  EXPECT_EQ(nothing.exit_code, 2);
  EXPECT_THAT(nothing.err, HasSubstr("give --robot and --traj, or --scene"));
  const auto unsolved =
      RunCommand(Cli() + " simulate --scene " + Quote(SourcePath("assets/scenes/planar4_loops_music.scene.json")));
  EXPECT_EQ(unsolved.exit_code, 2);
  EXPECT_THAT(unsolved.err, HasSubstr("no solved result"));
  const std::string bare = dir_.Write("bare.urdf", R"(<robot name="bare">
  <link name="base"/><link name="arm"/>
  <joint name="j" type="revolute"><parent link="base"/><child link="arm"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" velocity="1" effort="1"/></joint>
</robot>)");
  const std::string hour = dir_.Write("hour.csv", "t,joint1,joint2,joint3,joint4\n0,0,0,0,0\n601,0,0,0,0\n");
  const auto too_long = RunCommand(Cli() + " simulate" + Planar4() + " --traj " + Quote(hour));
  EXPECT_EQ(too_long.exit_code, 2);
  EXPECT_THAT(too_long.err, HasSubstr("at most 600 s are simulated"));
  const std::string still = dir_.Write("still.csv", "t,j\n0,0\n1,0\n");
  const auto no_inertia = RunCommand(Cli() + " simulate --robot " + Quote(bare) + " --traj " + Quote(still));
  EXPECT_EQ(no_inertia.exit_code, 2);
  EXPECT_THAT(no_inertia.err, HasSubstr("no <inertial>"));
}

}  // namespace
}  // namespace sketchmimic
