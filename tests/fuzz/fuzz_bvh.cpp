// BVH motion capture; if it parses, every joint's trajectory as a sketch.
#include "fuzz_support.hpp"
#include "sketch/bvh.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace sketchmimic;
  auto motion = ParseBvh(fuzz::AsText(data, size), "fuzz.bvh");
  if (!motion.ok() || motion->num_frames() * static_cast<double>(motion->joints.size()) > 2e5) return 0;
  for (const auto& joint : motion->joints) (void)BvhJointSketch(*motion, joint.name, BvhPlacement{});
  return 0;
}
