#include "robot/robot_data.hpp"

namespace sketchmimic {

RobotData::RobotData(const RobotModel& model)
    : nq(model.nq()), num_bodies(static_cast<int>(model.bodies().size())) {
  const size_t nb = model.bodies().size();
  parent_from_body.assign(nb, Transform::Identity());
  world_from_body.assign(nb, Transform::Identity());
  for (auto* vec : {&w, &v, &dw, &dv, &n, &f, &dw2, &dv2, &n2, &f2, &n3, &f3}) {
    vec->assign(nb, Eigen::Vector3d::Zero());
  }
  composite_inertia.assign(nb, Matrix6d::Zero());
}

}  // namespace sketchmimic
