#include "support/examples.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <tuple>

#include "robot/kinematics.hpp"
#include "support/test_support.hpp"
#include "io/sketch_io.hpp"

namespace sketchmimic::testing {

namespace {

Example Load(const std::string& robot, const std::string& sketch, const std::string& link) {
  Example e;
  e.model = LoadOrDie(SourcePath("robots/" + robot + ".urdf"));
  auto s = ReadSketchCsv(SourcePath("assets/sketches/" + sketch));
  if (!s.ok()) {
    ADD_FAILURE() << s.status().message();
    std::abort();
  }
  e.sketch = *s;
  e.param = std::make_shared<SketchParameterization>(*SketchParameterization::Create({&e.sketch}, {1.0}));
  e.targets = {MimicTarget{RobotPoint{*e.model->FindLink(link), Eigen::Vector3d::Zero()}, e.sketch, 1.0}};
  return e;
}

}  // namespace

Example Planar4Loops() { return Load("planar4", "planar4_loops.csv", "tip"); }
Example Tx90lHello() { return Load("staubli_tx90l", "hello_tx90l.csv", "tool0"); }

std::vector<MimicTarget> G1GolfTargets(const RobotModel& model) {
  std::vector<MimicTarget> targets;
  for (const auto& [link, file, offset] :
       std::vector<std::tuple<const char*, const char*, Eigen::Vector3d>>{
           {"left_rubber_hand", "golf_left_hand.csv", Eigen::Vector3d::Zero()},
           {"right_rubber_hand", "golf_right_hand.csv", Eigen::Vector3d::Zero()},
           {"head_link", "golf_head.csv", Eigen::Vector3d(0.03, 0.0, 0.40)}}) {
    auto sketch = ReadSketchCsv(SourcePath(std::string("assets/sketches/") + file));
    if (!sketch.ok()) {
      ADD_FAILURE() << sketch.status().message();
      std::abort();
    }
    targets.push_back(MimicTarget{RobotPoint{*model.FindLink(link), offset}, *sketch, 1.0});
  }
  return targets;
}

Sketch ReachableStroke(const RobotModel& model, const RobotPoint& point, double duration) {
  RobotData data(model);
  Sketch s;
  s.source = "reachable";
  const Eigen::VectorXd mid = model.NeutralConfiguration();
  for (int k = 0; k <= 120; ++k) {
    const double u = k / 120.0;
    Eigen::VectorXd q = mid;
    for (int j = 0; j < model.nq(); ++j) {
      const DofLimits& l = model.limits()[j];
      const double range = std::isfinite(l.upper - l.lower) ? 0.25 * (l.upper - l.lower) : 1.0;
      q[j] = std::clamp(mid[j] + range * std::sin(M_PI * u * (1.0 + 0.3 * j)) * (j % 2 ? 0.5 : 1.0), l.lower, l.upper);
    }
    (void)ForwardKinematics(model, data, q);
    s.t.push_back(duration * u);
    s.x.push_back(PointPosition(model, data, point));
  }
  return s;
}

}  // namespace sketchmimic::testing
