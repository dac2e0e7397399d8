// Trajectory CSV for planar4; short ones (a quarter second: 250 inverse dynamics at
// 1 kHz, the same code at any length) also go through `check`'s limit scan.
#include "fuzz_support.hpp"
#include "io/trajectory_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace sketchmimic;
  const RobotModel& model = fuzz::Planar4();
  auto tr = ParseTrajectoryCsv(fuzz::AsText(data, size), "fuzz.csv", model, model.NeutralConfiguration());
  if (tr.ok() && tr->samples() > 0 && tr->t.back() - tr->t.front() < 0.25) (void)CheckSampledTrajectory(model, *tr, true);
  return 0;
}
