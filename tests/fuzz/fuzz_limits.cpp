// Limits JSON applied to planar4.
#include "fuzz_support.hpp"
#include "io/robot_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace sketchmimic;
  RobotModel model = fuzz::Planar4();
  (void)ApplyLimitsJson(model, fuzz::AsText(data, size), "fuzz.limits.json");
  return 0;
}
