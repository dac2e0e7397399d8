// Sketch CSV -> sketch; if valid, its parameterization and curvature knots.
#include "fuzz_support.hpp"
#include "sketch/parameterization.hpp"
#include "io/sketch_io.hpp"
#include "spline/knots.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace sketchmimic;
  auto sketch = ParseSketchCsv(fuzz::AsText(data, size), "fuzz.csv");
  if (!sketch.ok()) return 0;
  auto param = SketchParameterization::Create({&*sketch}, {1.0});
  if (!param.ok()) return 0;
  (void)CurvatureBasedBasis(param->curves(), 8);
  return 0;
}
