// Trajectory files for planar4: the bytes as CSV, as the JSON and as the ROS
// YAML this tool writes; short ones (a quarter second: 250 inverse dynamics at
// 1 kHz, the same code at any length) also go through `check`'s limit scan.
#include "fuzz_support.hpp"
#include "io/trajectory_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace sketchmimic;
  const RobotModel& model = fuzz::Planar4();
  const std::string text = fuzz::AsText(data, size);
  const Eigen::VectorXd hold = model.NeutralConfiguration();
  for (auto tr : {ParseTrajectoryCsv(text, "fuzz.csv", model, hold), ParseTrajectoryJson(text, "fuzz.json", model, hold),
                  ParseTrajectoryRosYaml(text, "fuzz.yaml", model, hold)}) {
    if (tr.ok() && tr->samples() > 0 && tr->t.back() - tr->t.front() < 0.25) {
      (void)CheckSamples(model, *tr, true);
    }
  }
  return 0;
}
