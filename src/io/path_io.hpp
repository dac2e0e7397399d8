// Joint path files (JSON):
//   {"joints": [names], "degree": 3, "knots": [full clamped knot vector on [0,1]],
//    "control_points": [[one value per joint], ...]}
// Other keys are ignored, so files from other tools with extra metadata load.
#pragma once

#include <string>

#include "core/status.hpp"
#include "robot/robot_model.hpp"
#include "spline/bspline.hpp"

namespace sketchmimic {

/// Parses a path for a robot. Joints named in the file must exist in the
/// robot; robot joints the file leaves out are held at `hold`.
Expected<JointPath> ParsePathJson(const std::string& text, const std::string& source, const RobotModel& model,
                                  const Eigen::VectorXd& hold);
Expected<JointPath> ReadPathJson(const std::string& path, const RobotModel& model, const Eigen::VectorXd& hold);

std::string FormatPathJson(const JointPath& path, const std::vector<std::string>& joint_names);
Status WritePathJson(const std::string& file, const JointPath& path, const std::vector<std::string>& joint_names);

}  // namespace sketchmimic
