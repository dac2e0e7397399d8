// End-to-end: `sketchmimic solve`, `retime` and `check` on the shipped
// examples, every output format, and clear exit-2 errors for bad input.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "support/run_command.hpp"
#include "support/cli_fixture.hpp"
#include "support/test_support.hpp"

namespace sketchmimic {
namespace {

using testing::Cli;
using testing::Slurp;

using testing::Quote;
using testing::RunCommand;
using testing::SourcePath;
using ::testing::HasSubstr;

std::string Planar4() { return " --robot " + Quote(SourcePath("robots/planar4.urdf")); }
std::string Loops() { return " --sketch " + Quote(SourcePath("assets/sketches/planar4_loops.csv")); }

int Lines(const std::string& text) { return static_cast<int>(std::count(text.begin(), text.end(), '\n')); }

class CliSolve : public ::testing::Test {
 protected:
  testing::TempDir dir_;
  std::string Path(const std::string& name) const { return dir_.path() + "/" + name; }
};

// The export gate end to end, with an input that stays infeasible whatever the
// solver does: a shoulder too weak to hold planar4 against gravity, tracked at
// the sketch's own tempo (Pollard-style, no retiming can help).
TEST_F(CliSolve, AnInfeasibleTrajectoryIsWrittenOnlyWhenAllowedAndThenMarked) {
  const std::string limits = dir_.path() + "/weak.limits.json";
  std::ofstream(limits) << R"({"gravity": [0, 0, -9.81], "acceleration": {"joint1": 8, "joint2": 12, "joint3": 16,
                              "joint4": 20}, "effort": {"joint1": 300}})";
  const std::string args = " solve" + Planar4() + " --limits " + Quote(limits) + " --point tip" + Loops() + " --method pollard";
  const auto refused = RunCommand(Cli() + args + " --out " + Quote(Path("refused.csv")));
  EXPECT_EQ(refused.exit_code, 1) << refused.err;
  EXPECT_THAT(refused.err, HasSubstr("breaks a limit when re-sampled at 1 kHz"));
  EXPECT_THAT(refused.err, HasSubstr("pass --allow-infeasible to write it anyway"));
  EXPECT_FALSE(testing::FileExists(Path("refused.csv")));
  const auto allowed = RunCommand(Cli() + args + " --allow-infeasible --out " + Quote(Path("allowed.csv")));
  ASSERT_EQ(allowed.exit_code, 0) << allowed.err;
  EXPECT_THAT(Slurp(Path("allowed.csv")), HasSubstr("# INFEASIBLE: breaks a limit at 1 kHz"));
  const auto check = RunCommand(Cli() + " check" + Planar4() + " --limits " + Quote(limits) + " --traj " +
                                Quote(Path("allowed.csv")));
  EXPECT_EQ(check.exit_code, 1) << "check finds the broken limit too";
  EXPECT_THAT(check.out, HasSubstr("NOT feasible"));
}

TEST_F(CliSolve, Planar4SolveWritesAFeasibleTrajectoryThatCheckAccepts) {
  const auto r = RunCommand(Cli() + " solve" + Planar4() + " --point tip" + Loops() + " --alpha 1e-8 --out " +
                            Quote(Path("t.csv")) + " --path-out " + Quote(Path("p.json")) + " --report " +
                            Quote(Path("r.json")));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("feasible at 1 kHz"));
  const std::string csv = Slurp(Path("t.csv"));
  EXPECT_THAT(csv, HasSubstr("t,joint1,joint2,joint3,joint4,qd_joint1"));
  EXPECT_THAT(csv, HasSubstr("tau_joint4"));
  const auto report = nlohmann::json::parse(Slurp(Path("r.json")));
  for (const char* key : {"geometric_mse", "temporal_mse", "duration", "sketch_duration", "feasible", "max_ratio",
                          "solve_ms", "iterations", "status"}) {
    EXPECT_TRUE(report.contains(key)) << key;
  }
  EXPECT_TRUE(report["feasible"].get<bool>());
  EXPECT_LE(report["max_ratio"]["torque"].get<double>(), 1.001);
  EXPECT_EQ(report["sketch_duration"].get<double>(), 3.0);
  const auto check = RunCommand(Cli() + " check" + Planar4() + " --traj " + Quote(Path("t.csv")));
  EXPECT_EQ(check.exit_code, 0) << check.out << check.err;
  EXPECT_THAT(check.out, HasSubstr("feasible"));
  // Retime the written path: time-optimal, then mimicking the sketch.
  const auto optimal = RunCommand(Cli() + " retime" + Planar4() + " --path " + Quote(Path("p.json")) + " --out " +
                                  Quote(Path("opt.csv")) + " --report " + Quote(Path("opt.json")));
  ASSERT_EQ(optimal.exit_code, 0) << optimal.err;
  const auto mimic = RunCommand(Cli() + " retime" + Planar4() + " --path " + Quote(Path("p.json")) + Loops() +
                                " --point tip --beta 1 --gamma 0.01 --out " + Quote(Path("mim.csv")) + " --report " +
                                Quote(Path("mim.json")));
  ASSERT_EQ(mimic.exit_code, 0) << mimic.err;
  const double t_opt = nlohmann::json::parse(Slurp(Path("opt.json")))["duration"].get<double>();
  const double t_mim = nlohmann::json::parse(Slurp(Path("mim.json")))["duration"].get<double>();
  EXPECT_LT(t_opt, t_mim) << "the time-optimal retime is the fastest";
  EXPECT_NEAR(t_mim, report["duration"].get<double>(), 0.01 * t_mim) << "retiming the path with the same weights";
  EXPECT_EQ(RunCommand(Cli() + " check" + Planar4() + " --traj " + Quote(Path("opt.csv"))).exit_code, 0);
}

// Sketches of different lengths (issue 14, defect 5) are never silently cut
// to the shortest: by default each keeps its timing on the longest's clock
// (the shorter one holds its end), --align trim keeps only the overlap, and
// either way a note says what happened to which sketch.
TEST_F(CliSolve, SketchesOfDifferentLengthsAreAlignedAndSaidSo) {
  std::ifstream in(SourcePath("assets/sketches/planar4_loops.csv"));
  std::ofstream shorter(Path("elbow.csv"));
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line[0] == 't') {
      shorter << line << "\n";
      continue;
    }
    double t, x, y, z;
    char c;
    std::istringstream(line) >> t >> c >> x >> c >> y >> c >> z;
    if (t <= 1.0) shorter << t << "," << 0.5 * x << "," << y << "," << 0.5 * z << "\n";
  }
  shorter.close();
  const std::string both = Planar4() + " --point tip" + Loops() + " --point link3 --sketch " + Quote(Path("elbow.csv"));
  const auto held = RunCommand(Cli() + " solve" + both + " --out " + Quote(Path("held.csv")) + " --report " +
                               Quote(Path("held.json")));
  ASSERT_EQ(held.exit_code, 0) << held.err;
  EXPECT_THAT(held.err, HasSubstr("the sketches differ in length (--align hold)"));
  EXPECT_THAT(held.err, HasSubstr("elbow.csv (1.00 s) holds its last position for 2.00 s of the 3.00 s timeline"));
  EXPECT_NEAR(nlohmann::json::parse(Slurp(Path("held.json")))["sketch_duration"].get<double>(), 3.0, 1e-6);
  const auto trimmed = RunCommand(Cli() + " solve" + both + " --align trim --out " + Quote(Path("trim.csv")) +
                                  " --report " + Quote(Path("trim.json")));
  ASSERT_EQ(trimmed.exit_code, 0) << trimmed.err;
  EXPECT_THAT(trimmed.err, HasSubstr("loses 2.00 s: only the 1.00 s all strokes cover are kept"));
  EXPECT_NEAR(nlohmann::json::parse(Slurp(Path("trim.json")))["sketch_duration"].get<double>(), 0.9981, 1e-9) << "the last sample of the shorter sketch";
  const auto bad = RunCommand(Cli() + " solve" + both + " --align longest --out " + Quote(Path("x.csv")));
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_THAT(bad.err, HasSubstr("--align"));
}

// Tempo (issue 14, "keep my tempo"): --tempo sketch keeps a feasible slow
// sketch's duration (within 2 %) and slows an infeasible one where it must;
// the report says which tempo; a wrong value or method is refused.
TEST_F(CliSolve, TempoSketchKeepsTheSketchsPace) {
  std::ifstream in(SourcePath("assets/sketches/planar4_loops.csv"));
  std::ofstream slow(Path("slow.csv"));
  std::string line;
  while (std::getline(in, line)) {
    const size_t comma = line.find(',');
    if (line.empty() || line[0] == '#' || line[0] == 't') {  // comments and the header
      slow << line << "\n";
      continue;
    }
    slow << std::stod(line.substr(0, comma)) * 6.0 << line.substr(comma) << "\n";
  }
  slow.close();
  for (const std::string tempo : {"sketch", "relative"}) {
    const auto r = RunCommand(Cli() + " solve" + Planar4() + " --point tip --sketch " + Quote(Path("slow.csv")) +
                              " --tempo " + tempo + " --quiet --out " + Quote(Path(tempo + ".csv")) + " --report " +
                              Quote(Path(tempo + ".json")));
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  const auto sketch = nlohmann::json::parse(Slurp(Path("sketch.json")));
  const auto relative = nlohmann::json::parse(Slurp(Path("relative.json")));
  EXPECT_EQ(sketch["tempo"], "sketch");
  EXPECT_EQ(relative["tempo"], "relative");
  const double t_sketch = sketch["sketch_duration"].get<double>();
  EXPECT_NEAR(sketch["duration"].get<double>(), t_sketch, 0.02 * t_sketch);
  EXPECT_LT(relative["duration"].get<double>(), 0.7 * t_sketch) << "relative tempo finishes as fast as it can";
  EXPECT_EQ(RunCommand(Cli() + " check" + Planar4() + " --traj " + Quote(Path("sketch.csv"))).exit_code, 0);
  // The loops as drawn are too fast: slowed, never below the sketch's duration.
  const auto fast = RunCommand(Cli() + " solve" + Planar4() + " --point tip" + Loops() + " --tempo sketch --quiet --out " +
                               Quote(Path("fast.csv")) + " --report " + Quote(Path("fast.json")));
  ASSERT_EQ(fast.exit_code, 0) << fast.err;
  const auto f = nlohmann::json::parse(Slurp(Path("fast.json")));
  EXPECT_GT(f["duration"].get<double>(), f["sketch_duration"].get<double>());
  EXPECT_TRUE(f["feasible"].get<bool>());
  const auto bad = RunCommand(Cli() + " solve" + Planar4() + " --point tip" + Loops() + " --tempo fast --out " +
                              Quote(Path("x.csv")));
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_THAT(bad.err, ::testing::HasSubstr("--tempo"));
  const auto coupled = RunCommand(Cli() + " solve" + Planar4() + " --point tip" + Loops() +
                                  " --tempo sketch --method coupled --out " + Quote(Path("x.csv")));
  EXPECT_NE(coupled.exit_code, 0);
  EXPECT_THAT(coupled.err, ::testing::HasSubstr("--method decoupled"));
}

TEST_F(CliSolve, Tx90lHelloSolves) {
  const auto r = RunCommand(Cli() + " solve --robot " + Quote(SourcePath("robots/staubli_tx90l.urdf")) +
                            " --point tool0 --sketch " + Quote(SourcePath("assets/sketches/hello_tx90l.csv")) +
                            " --control-points 48 --out " + Quote(Path("h.csv")) + " --rate 1000");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto check = RunCommand(Cli() + " check --robot " + Quote(SourcePath("robots/staubli_tx90l.urdf")) +
                                " --traj " + Quote(Path("h.csv")));
  EXPECT_EQ(check.exit_code, 0) << check.out;
}

TEST_F(CliSolve, JsonAndRosFormats) {
  for (const std::string format : {"json", "ros", "ros1"}) {
    const std::string out = Path("t." + format + (format == "json" ? "" : ".yaml"));
    const auto r = RunCommand(Cli() + " solve" + Planar4() + " --point tip" + Loops() + " --quiet --format " + format +
                              " --rate 50 --out " + Quote(out));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::string text = Slurp(out);
    if (format == "json") {
      const auto doc = nlohmann::json::parse(text);
      EXPECT_EQ(doc["joint_names"].size(), 4u);
      EXPECT_EQ(doc["points"][0]["positions"].size(), 4u);
      EXPECT_EQ(doc["points"][0]["time_from_start"].get<double>(), 0.0);
      EXPECT_TRUE(doc["points"].back().contains("effort"));
    } else {
      // ROS 2's builtin_interfaces/Duration has sec/nanosec, ROS 1's secs/nsecs.
      EXPECT_THAT(text, HasSubstr("joint_names: ['joint1', 'joint2', 'joint3', 'joint4']"));
      EXPECT_THAT(text, HasSubstr(format == "ros" ? "time_from_start: {sec: 0, nanosec: 0}"
                                                  : "time_from_start: {secs: 0, nsecs: 0}"));
      EXPECT_THAT(text, HasSubstr("    effort: ["));
      const auto check = RunCommand(Cli() + " check" + Planar4() + " --traj " + Quote(out));
      EXPECT_EQ(check.exit_code, 0) << check.out << check.err;
    }
  }
}

TEST_F(CliSolve, CheckRejectsATrajectoryThatBreaksALimit) {
  std::ofstream(Path("fast.csv")) << "t,joint1,joint2,joint3,joint4,qd_joint1,qd_joint2,qd_joint3,qd_joint4,"
                                     "qdd_joint1,qdd_joint2,qdd_joint3,qdd_joint4\n"
                                     "0,0,0,0,0,0,0,0,0,0,0,0,0\n"
                                     "0.1,0.1,0,0,0,3.0,0,0,0,0,0,0,0\n";
  const auto r = RunCommand(Cli() + " check" + Planar4() + " --traj " + Quote(Path("fast.csv")));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.out, HasSubstr("velocity 2.0000 (joint1"));
  EXPECT_THAT(r.out, HasSubstr("NOT feasible"));
}

TEST_F(CliSolve, BadInputsExitTwoWithOneLineNamingTheProblem) {
  std::ofstream(Path("nan.csv")) << "t,x,y,z\n0,1,0,1\n0.5,nan,0,1\n";
  std::ofstream(Path("path_bad.json")) << R"({"joints": ["elbow"], "knots": [0,0,0,0,1,1,1,1], "control_points": [[0],[0],[0],[0]]})";
  const std::string out = " --out " + Quote(Path("x.csv"));
  const std::vector<std::pair<std::string, std::string>> cases = {
      {" solve" + Planar4() + " --point tip --sketch /no/such.csv" + out, "/no/such.csv"},
      {" solve" + Planar4() + " --point tip --sketch " + Quote(Path("nan.csv")) + out, "nan.csv:3: column 'x'"},
      {" solve" + Planar4() + " --point hand" + Loops() + out, "has no link 'hand'"},
      {" solve" + Planar4() + " --point tip@1,2" + Loops() + out, "expected LINK@x,y,z"},
      {" solve" + Planar4() + " --point tip" + Loops() + " --alpha -1" + out, "alpha must be"},
      {" solve" + Planar4() + " --point tip" + Loops() + " --control-points 2" + out, "at least 4 control points"},
      {" solve" + Planar4() + " --point tip" + Loops() + " --format xml" + out, "unknown trajectory format 'xml'"},
      {" solve" + Planar4() + " --point base" + Loops() + out, "fixed to the robot's base"},
      {" retime" + Planar4() + " --path " + Quote(Path("path_bad.json")) + out, "joint 'elbow' is not a movable joint"},
      {" retime" + Planar4() + " --path " + Quote(Path("path_bad.json")) + " --beta 1" + out, "--beta > 0 needs"},
      {" check" + Planar4() + " --traj " + Quote(Path("nan.csv")), "nan.csv:3: column 'x': value 'nan' is not finite"},
      {" check" + Planar4() + " --traj " + Quote(SourcePath("assets/sketches/planar4_loops.csv")),
       "column 'x' names no movable joint"},
      {" solve --robot /no/robot.urdf --point tip" + Loops() + out, "/no/robot.urdf"},
  };
  for (const auto& [args, expected] : cases) {
    const auto r = RunCommand(Cli() + args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
    EXPECT_EQ(Lines(r.err), 1) << args << "\n" << r.err;
    EXPECT_THAT(r.err, HasSubstr(expected)) << args;
  }
  EXPECT_FALSE(testing::FileExists(Path("x.csv"))) << "nothing is written on bad input";
}

TEST_F(CliSolve, PathFilesWithExtraKeysAndPartialJointsLoad) {
  std::ofstream(Path("p.json")) << R"({"generator": "other tool", "joints": ["joint2", "joint1"], "degree": 3,
      "knots": [0,0,0,0,0.5,1,1,1,1], "control_points": [[0,0],[0.2,0.1],[0.4,0.3],[0.5,0.5],[0.6,0.6]],
      "metadata": {"units": "rad"}})";
  const auto r = RunCommand(Cli() + " retime" + Planar4() + " --path " + Quote(Path("p.json")) +
                            " --hold 0,0,0.3,0 --out " + Quote(Path("o.csv")));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // joint3 is held at 0.3 (it is not in the file).
  const std::string csv = Slurp(Path("o.csv"));
  std::istringstream lines(csv);
  std::string line;
  while (std::getline(lines, line) && (line.empty() || line[0] == '#' || line[0] == 't')) {
  }
  EXPECT_THAT(line, HasSubstr(",0.3,"));
}

// decoupled+ (issue 15): every method's report has J under the solve's
// weights; the time-aware one also says what it started from, comes out
// lower, passes the 1 kHz check, and refuses the sketch's own pace.
TEST_F(CliSolve, DecoupledPlusReportsALowerObjectiveThanDecoupled) {
  const std::string common = Planar4() + " --point tip" + Loops() + " --segments 60 --control-points 16";
  const auto plain = RunCommand(Cli() + " solve" + common + " --out " + Quote(Path("d.csv")) + " --report " +
                                Quote(Path("d.json")));
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  const auto plus = RunCommand(Cli() + " solve" + common + " --method decoupled+ --out " + Quote(Path("dp.csv")) +
                               " --report " + Quote(Path("dp.json")));
  ASSERT_EQ(plus.exit_code, 0) << plus.err;
  EXPECT_THAT(plus.out, HasSubstr("from the decoupled solve after"));
  const nlohmann::json d = nlohmann::json::parse(Slurp(Path("d.json")));
  const nlohmann::json dp = nlohmann::json::parse(Slurp(Path("dp.json")));
  for (const nlohmann::json* r : {&d, &dp}) {
    const double j = (*r)["geometric_mse"].get<double>() + 1.0 * (*r)["temporal_mse"].get<double>() +
                     0.01 * (*r)["duration"].get<double>();
    EXPECT_NEAR((*r)["objective"].get<double>(), j, 1e-12);
    EXPECT_EQ((*r)["objective_weights"]["beta"], 1.0);
    EXPECT_EQ((*r)["status"], "ok");
  }
  EXPECT_FALSE(d.contains("time_aware"));
  EXPECT_NEAR(dp["time_aware"]["decoupled_objective"].get<double>(), d["objective"].get<double>(), 1e-9);
  EXPECT_GE(dp["time_aware"]["outer_iterations"].get<int>(), 1);
  EXPECT_LT(dp["objective"].get<double>(), 0.9 * d["objective"].get<double>());
  const auto check = RunCommand(Cli() + " check" + Planar4() + " --traj " + Quote(Path("dp.csv")));
  EXPECT_EQ(check.exit_code, 0) << check.out << check.err;
  const auto paced = RunCommand(Cli() + " solve" + common + " --method decoupled+ --tempo sketch --out " +
                                Quote(Path("x.csv")));
  EXPECT_NE(paced.exit_code, 0);
  EXPECT_THAT(paced.err, HasSubstr("--tempo sketch works with --method decoupled only"));
}

// assimp, FCL and Ipopt are plug-ins loaded on first use (core/plugin.hpp):
// a command that needs none of them runs without them, and one that needs a
// missing one says which file it could not load.
TEST_F(CliSolve, CommandsThatNeedNoPlugInRunWithoutThemAndTheOthersSayWhich) {
  ASSERT_EQ(RunCommand(Cli() + " solve" + Planar4() + Loops() + " --point tip --out " + Quote(Path("t.csv")) +
                       " --path-out " + Quote(Path("p.json")))
                .exit_code,
            0);
  testing::TempDir empty;
  const std::string none = "SKETCHMIMIC_PLUGIN_DIR=" + Quote(empty.path()) + " ";
  const auto help = RunCommand(none + Cli() + " --help");
  EXPECT_EQ(help.exit_code, 0) << help.err;
  const auto retimed = RunCommand(none + Cli() + " retime" + Planar4() + " --path " + Quote(Path("p.json")) +
                                  " --out " + Quote(Path("opt.csv")));
  EXPECT_EQ(retimed.exit_code, 0) << retimed.err;
  const auto meshes =
      RunCommand(none + Cli() + " robot info " + Quote(SourcePath("robots/staubli_tx90l.urdf")));
  // The robot is described; its collision geometry is "not loaded", with why.
  EXPECT_EQ(meshes.exit_code, 0) << meshes.err;
  EXPECT_THAT(meshes.out, HasSubstr("not loaded"));
  EXPECT_THAT(meshes.out, HasSubstr("cannot load the assimp plug-in: " + empty.path() + "/libsketchmimic_assimp.so"));
}

}  // namespace
}  // namespace sketchmimic
