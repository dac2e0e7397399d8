// NAME.collision.json, checked against planar4 and written back when it parses.
#include "fuzz_support.hpp"
#include "io/collision_pairs_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace sketchmimic;
  auto pairs = ParseCollisionPairs(fuzz::AsText(data, size), "fuzz.collision.json");
  if (!pairs.ok()) return 0;
  (void)CheckCollisionPairs(*pairs, fuzz::Planar4());
  (void)CollisionPairsToJsonText(*pairs);
  return 0;
}
