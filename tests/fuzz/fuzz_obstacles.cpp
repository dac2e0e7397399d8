// Obstacle files, written back when they parse. Mesh files are looked for in a
// folder that does not exist, so mesh entries fail to load (their parsing up to
// the load is still fuzzed).
#include "fuzz_support.hpp"
#include "io/obstacles_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace sketchmimic;
  auto obstacles = ParseObstacles(fuzz::AsText(data, size), "fuzz.obstacles.json", "/nonexistent");
  if (obstacles.ok()) (void)ObstaclesToJsonText(*obstacles);
  return 0;
}
