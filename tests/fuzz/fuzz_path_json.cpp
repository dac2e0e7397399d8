// Joint path JSON for planar4.
#include "fuzz_support.hpp"
#include "io/path_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace sketchmimic;
  const RobotModel& model = fuzz::Planar4();
  auto path = ParsePathJson(fuzz::AsText(data, size), "fuzz.json", model, model.NeutralConfiguration());
  if (path.ok()) {
    Eigen::VectorXd q, dq, ddq;
    path->Evaluate(0.5, &q, &dq, &ddq);
  }
  return 0;
}
