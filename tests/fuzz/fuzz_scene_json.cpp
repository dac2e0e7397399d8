// Scene JSON (the editor's files).
#include "fuzz_support.hpp"
#include "io/scene_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace sketchmimic;
  auto scene = ParseSceneJson(fuzz::AsText(data, size), "fuzz.scene.json", "/nonexistent");
  if (scene.ok()) (void)FormatSceneJson(*scene);
  return 0;
}
