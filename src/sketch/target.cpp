#include "sketch/target.hpp"

#include <cmath>

namespace sketchmimic {

Status ValidateTargets(const RobotModel& model, const std::vector<MimicTarget>& targets) {
  if (targets.empty()) return InvalidInput("no robot point to mimic a sketch with");
  for (const MimicTarget& t : targets) {
    SM_RETURN_IF_ERROR(ValidatePoint(model, t.point));
    if (model.links()[t.point.link].body == 0) {
      return InvalidInput("point on link '" + model.links()[t.point.link].name +
                          "' is fixed to the robot's base: no joint moves it");
    }
    if (!std::isfinite(t.weight) || t.weight < 0.0) {
      return InvalidInput("weight " + std::to_string(t.weight) + " of the point on link '" +
                          model.links()[t.point.link].name + "' must be >= 0");
    }
  }
  return Status::Ok();
}

Expected<SketchParameterization> ParameterizeTargets(const std::vector<MimicTarget>& targets) {
  std::vector<const Sketch*> sketches;
  std::vector<double> weights;
  for (const MimicTarget& t : targets) {
    sketches.push_back(&t.stroke);
    weights.push_back(t.weight);
  }
  return SketchParameterization::Create(sketches, weights);
}

}  // namespace sketchmimic
