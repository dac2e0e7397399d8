// URDF text -> robot model (tinyxml2 index, urdfdom, our checks); if it
// loads, its kinematics and dynamics run once at the neutral configuration.
#include "fuzz_support.hpp"
#include "io/robot_loader.hpp"
#include "robot/dynamics.hpp"
#include "robot/kinematics.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace sketchmimic;
  auto model = ParseUrdf(fuzz::AsText(data, size), "fuzz.urdf", "/nonexistent");
  if (!model.ok() || model->nq() > 64) return 0;
  RobotData rd(*model);
  const Eigen::VectorXd q = model->NeutralConfiguration(), zero = Eigen::VectorXd::Zero(model->nq());
  Eigen::VectorXd tau(model->nq());
  (void)ForwardKinematics(*model, rd, q);
  (void)InverseDynamics(*model, rd, q, zero, zero, tau);
  return 0;
}
