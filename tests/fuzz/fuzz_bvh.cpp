// BVH motion capture; if it parses (and is small: frames x joints <= 2e4), three
// joints' trajectories as sketches.
#include "fuzz_support.hpp"
#include "io/bvh_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace sketchmimic;
  auto motion = ParseBvh(fuzz::AsText(data, size), "fuzz.bvh");
  if (!motion.ok() || motion->num_frames() * static_cast<double>(motion->joints.size()) > 2e4) return 0;
  // The first, a middle and the last joint: mapping every joint of a deep hierarchy costs
  // joints x frames x depth, and kept the fuzzer off the parser (under 500 inputs a second).
  const size_t n = motion->joints.size();
  for (size_t j : {size_t{0}, n / 2, n - 1}) (void)BvhJointSketch(*motion, motion->joints[j].name, BvhPlacement{});
  return 0;
}
