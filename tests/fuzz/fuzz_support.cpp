#include "fuzz_support.hpp"

#include <cstdio>
#include <cstdlib>

#include "io/robot_loader.hpp"

namespace sketchmimic::fuzz {

const RobotModel& Planar4() {
  static const std::shared_ptr<const RobotModel> model = [] {
    auto m = LoadRobot(std::string(SKETCHMIMIC_SOURCE_DIR) + "/robots/planar4.urdf");
    if (!m.ok()) {
      std::fprintf(stderr, "fuzz: %s\n", m.status().message().c_str());
      std::abort();
    }
    return *m;
  }();
  return *model;
}

}  // namespace sketchmimic::fuzz
