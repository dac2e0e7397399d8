// Trajectory files: the ROS 2 YAML parses as YAML and has exactly the
// fields of trajectory_msgs/msg/JointTrajectory (builtin_interfaces Duration
// sec/nanosec), the ROS 1 layout keeps secs/nsecs, and every format this tool
// writes (CSV, JSON, ROS 2, ROS 1) reads back to the same samples; broken
// files get one line naming the file and the field.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <set>

#include "io/trajectory_io.hpp"
#include "support/test_support.hpp"

namespace sketchmimic {
namespace {

using ::testing::HasSubstr;

const RobotModel& Planar4() {
  static const auto model = testing::LoadOrDie(testing::SourcePath("robots/planar4.urdf"));
  return *model;
}

// A small smooth-looking trajectory with jerk columns.
SampledTrajectory Sample() {
  SampledTrajectory tr;
  tr.joint_names = Planar4().DofNames();
  const int m = 5, n = 4;
  tr.q.resize(m, n);
  tr.qd.resize(m, n);
  tr.qdd.resize(m, n);
  tr.qddd.resize(m, n);
  for (int k = 0; k < m; ++k) {
    tr.t.push_back(0.004 * k + (k == m - 1 ? 1.5 : 0.0));  // a last time past a whole second
    for (int j = 0; j < n; ++j) {
      tr.q(k, j) = 0.1 * k + 0.01 * j;
      tr.qd(k, j) = 0.2 * k - 0.03 * j;
      tr.qdd(k, j) = -0.5 * k + j;
      tr.qddd(k, j) = 3.0 * k - j;
    }
  }
  return tr;
}

std::set<std::string> Keys(const YAML::Node& map) {
  std::set<std::string> keys;
  for (const auto& kv : map) keys.insert(kv.first.as<std::string>());
  return keys;
}

TEST(TrajectoryFormats, Ros2YamlHasExactlyTheMessageFields) {
  const YAML::Node doc = YAML::Load(FormatTrajectoryRosYaml(Sample()));
  EXPECT_EQ(Keys(doc), (std::set<std::string>{"header", "joint_names", "points"}));
  EXPECT_EQ(Keys(doc["header"]), (std::set<std::string>{"stamp", "frame_id"}));
  EXPECT_EQ(Keys(doc["header"]["stamp"]), (std::set<std::string>{"sec", "nanosec"}));
  ASSERT_EQ(doc["joint_names"].size(), 4u);
  EXPECT_EQ(doc["joint_names"][0].as<std::string>(), "joint1");
  ASSERT_EQ(doc["points"].size(), 5u);
  for (const auto& p : doc["points"]) {
    EXPECT_EQ(Keys(p), (std::set<std::string>{"positions", "velocities", "accelerations", "effort", "time_from_start"}));
    EXPECT_EQ(Keys(p["time_from_start"]), (std::set<std::string>{"sec", "nanosec"}));
    EXPECT_EQ(p["positions"].size(), 4u);
  }
  const YAML::Node last = doc["points"][4]["time_from_start"];
  EXPECT_EQ(last["sec"].as<int>(), 1);
  EXPECT_EQ(last["nanosec"].as<int>(), 516000000);
}

TEST(TrajectoryFormats, Ros1YamlKeepsSecsAndNsecs) {
  const YAML::Node doc = YAML::Load(FormatTrajectoryRosYaml(Sample(), true));
  EXPECT_EQ(Keys(doc["header"]["stamp"]), (std::set<std::string>{"secs", "nsecs"}));
  EXPECT_EQ(Keys(doc["points"][0]["time_from_start"]), (std::set<std::string>{"secs", "nsecs"}));
  EXPECT_EQ(ParseTrajectoryFormat("ros1").value(), TrajectoryFormat::kRos1);
  EXPECT_EQ(ParseTrajectoryFormat("ros").value(), TrajectoryFormat::kRos);
}

TEST(TrajectoryFormats, EveryFormatReadsBackToTheSameSamples) {
  testing::TempDir dir;
  const SampledTrajectory tr = Sample();
  for (const auto& [format, name] : {std::pair{TrajectoryFormat::kCsv, "t.csv"}, {TrajectoryFormat::kJson, "t.json"},
                                     {TrajectoryFormat::kRos, "t.yaml"}, {TrajectoryFormat::kRos1, "t_ros1.yml"}}) {
    SCOPED_TRACE(name);
    const std::string path = dir.path() + "/" + name;
    ASSERT_TRUE(WriteTrajectory(path, tr, format).ok());
    auto back = ReadTrajectoryFile(path, Planar4(), Planar4().NeutralConfiguration());
    ASSERT_TRUE(back.ok()) << back.status().message();
    ASSERT_EQ(back->samples(), tr.samples());
    for (int k = 0; k < tr.samples(); ++k) EXPECT_NEAR(back->t[k], tr.t[k], 1e-9);
    EXPECT_LT((back->q - tr.q).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_LT((back->qd - tr.qd).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_LT((back->qdd - tr.qdd).cwiseAbs().maxCoeff(), 1e-9);
    // Jerks where the format carries them (ROS messages have no field for them).
    if (format == TrajectoryFormat::kCsv || format == TrajectoryFormat::kJson) {
      ASSERT_EQ(back->qddd.rows(), tr.samples());
      EXPECT_LT((back->qddd - tr.qddd).cwiseAbs().maxCoeff(), 1e-9);
    }
  }
}

// A standing replay's base pose (simulate --stance --out) reads back from
// CSV and JSON; ROS's JointTrajectory has no field for it and says so.
TEST(TrajectoryFormats, AFloatingBasesPoseReadsBackFromCsvAndJson) {
  testing::TempDir dir;
  SampledTrajectory tr = Sample();
  tr.base.resize(tr.samples(), 7);
  for (int k = 0; k < tr.samples(); ++k) {
    const double a = 0.1 * k;
    tr.base.row(k) << 0.01 * k, -0.02 * k, 0.79, std::cos(a / 2), 0.0, 0.0, std::sin(a / 2);
  }
  for (const auto& [format, name] : {std::pair{TrajectoryFormat::kCsv, "t.csv"}, {TrajectoryFormat::kJson, "t.json"}}) {
    SCOPED_TRACE(name);
    const std::string path = dir.path() + "/" + name;
    ASSERT_TRUE(WriteTrajectory(path, tr, format).ok());
    auto back = ReadTrajectoryFile(path, Planar4(), Planar4().NeutralConfiguration());
    ASSERT_TRUE(back.ok()) << back.status().message();
    ASSERT_EQ(back->base.rows(), tr.samples());
    EXPECT_EQ(back->base, tr.base);
  }
  EXPECT_THAT(FormatTrajectoryRosYaml(tr), ::testing::HasSubstr("the floating base's pose is not part of"));
  // Half a pose is refused, naming the column it lacks.
  std::string csv = FormatTrajectoryCsv(tr);
  const size_t at = csv.find(",base_qz");
  ASSERT_NE(at, std::string::npos);
  csv.replace(at, 8, ",bogus");
  auto broken = ParseTrajectoryCsv(csv, "half.csv", Planar4(), Planar4().NeutralConfiguration());
  ASSERT_FALSE(broken.ok());
  EXPECT_THAT(broken.status().message(), ::testing::HasSubstr("column 'bogus' names no movable joint"));
  csv = FormatTrajectoryCsv(tr);
  std::string header = csv.substr(0, csv.find('\n'));
  const size_t col = header.find(",base_qz");
  csv.erase(col, 8);
  for (size_t line = csv.find('\n'); line != std::string::npos && line + 1 < csv.size(); line = csv.find('\n', line + 1)) {
    const size_t end = csv.find('\n', line + 1);
    const size_t last = csv.rfind(',', end);
    if (last > line) csv.erase(last, end - last);
  }
  broken = ParseTrajectoryCsv(csv, "half.csv", Planar4(), Planar4().NeutralConfiguration());
  ASSERT_FALSE(broken.ok());
  EXPECT_THAT(broken.status().message(), ::testing::HasSubstr("column 'base_qz' is missing"));
}

TEST(TrajectoryFormats, ContentDecidesWithoutAnExtension) {
  testing::TempDir dir;
  const std::string path = dir.path() + "/trajectory";
  ASSERT_TRUE(WriteTrajectory(path, Sample(), TrajectoryFormat::kRos).ok());
  auto yaml = ReadTrajectoryFile(path, Planar4(), Planar4().NeutralConfiguration());
  ASSERT_TRUE(yaml.ok()) << yaml.status().message();
  ASSERT_TRUE(WriteTrajectory(path, Sample(), TrajectoryFormat::kJson).ok());
  auto json = ReadTrajectoryFile(path, Planar4(), Planar4().NeutralConfiguration());
  ASSERT_TRUE(json.ok()) << json.status().message();
}

TEST(TrajectoryFormats, BrokenFilesGetOneLineNamingTheField) {
  const Eigen::VectorXd hold = Planar4().NeutralConfiguration();
  const auto yaml = [&](const std::string& text) { return ParseTrajectoryRosYaml(text, "t.yaml", Planar4(), hold); };
  EXPECT_THAT(yaml("points: [").status().message(), HasSubstr("t.yaml:"));
  EXPECT_THAT(yaml("joint_names: [joint1]\npoints:\n  - positions: [0]\n    velocities: [0]\n    accelerations: [0]\n")
                  .status()
                  .message(),
              HasSubstr("missing time_from_start"));
  EXPECT_THAT(yaml("joint_names: [elbow]\npoints:\n  - positions: [0]\n    velocities: [0]\n    accelerations: [0]\n"
                   "    time_from_start: {sec: 0, nanosec: 0}\n")
                  .status()
                  .message(),
              HasSubstr("'elbow' names no movable joint"));
  EXPECT_THAT(yaml("joint_names: [joint1, joint2]\npoints:\n  - positions: [0]\n    velocities: [0, 0]\n"
                   "    accelerations: [0, 0]\n    time_from_start: {sec: 0, nanosec: 0}\n")
                  .status()
                  .message(),
              HasSubstr("points[0].positions: expected 2 values (one per joint), got 1"));
  EXPECT_THAT(yaml("joint_names: [joint1]\npoints:\n  - positions: [0]\n    velocities: [0]\n    accelerations: [0]\n"
                   "    time_from_start: {sec: 0, nanosec: 2000000000}\n")
                  .status()
                  .message(),
              HasSubstr("nanoseconds must be in [0, 1e9)"));
  const auto json = [&](const std::string& text) { return ParseTrajectoryJson(text, "t.json", Planar4(), hold); };
  EXPECT_THAT(json("{\"joint_names\": [\"joint1\"], \"points\": [{\"positions\": [0]}]}").status().message(),
              HasSubstr("t.json: points[0]: missing \"time_from_start\""));
  EXPECT_THAT(json("{\"joint_names\": [\"joint1\"], \"points\": [{\"time_from_start\": 1, \"positions\": [0], "
                   "\"velocities\": [0], \"accelerations\": [0]}, {\"time_from_start\": 0.5, \"positions\": [0], "
                   "\"velocities\": [0], \"accelerations\": [0]}]}")
                  .status()
                  .message(),
              HasSubstr("time_from_start must increase"));
}

}  // namespace
}  // namespace sketchmimic
