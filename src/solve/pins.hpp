// Pose pins (issue 27, item 9): "this sample of this point's stroke is passed
// at this time". The user names a stroke sample; stage 2 needs the common
// path parameter s where the motion passes it (timing/timing_problem.hpp
// TimePin). The result reports when each pin was passed and says which
// were missed and why.
#pragma once

#include <string>
#include <vector>

#include "core/status.hpp"
#include "robot/robot_model.hpp"
#include "sketch/align.hpp"
#include "sketch/parameterization.hpp"
#include "sketch/target.hpp"
#include "solve/metrics.hpp"
#include "timing/scaling/time_scaling.hpp"
#include "timing/timing_problem.hpp"

namespace sketchmimic {

/// Each pin on the path, in the pins' order. InvalidInput (naming the pin by
/// its 1-based number and point) for a point or sample that does not
/// exist, a sample where the motion starts (it is at 0 s by definition), or
/// two pins whose times run against their order along the path.
Expected<std::vector<TimePin>> PinsOnPath(const RobotModel& model, const std::vector<MimicTarget>& targets,
                                          const SketchParameterization& param, const std::vector<PosePin>& pins);

/// The pins of `original`'s strokes as samples of `aligned`'s (AlignStrokes
/// of them): "hold" inserts a held first sample into a stroke that starts
/// later and "trim" cuts what is outside the overlap, so a sample is found
/// by its time; "stretch" keeps every sample. InvalidInput for a pin cut
/// by "trim" or out of its stroke.
Expected<std::vector<PosePin>> AlignPins(const std::vector<MimicTarget>& original,
                                         const std::vector<MimicTarget>& aligned, const std::vector<PosePin>& pins,
                                         StrokeAlignment alignment);

/// When `scaling` passes each pin; `earliest` (empty, or one per pin): when
/// the fastest timing within the limits does.
std::vector<PinOutcome> PinOutcomes(const RobotModel& model, const std::vector<MimicTarget>& targets,
                                    const std::vector<PosePin>& pins, const std::vector<TimePin>& on_path,
                                    const TimeScaling& scaling, const std::vector<double>& earliest);

/// One warning per missed pin: which, when it was passed, by how much, and
/// when the limits say it is the earliest possible.
std::vector<std::string> PinWarnings(const RobotModel& model, const std::vector<MimicTarget>& targets,
                                     const std::vector<PinOutcome>& outcomes);

/// "tip sample 40 at 2.5 s".
std::string DescribePin(const RobotModel& model, const std::vector<MimicTarget>& targets, const PosePin& pin);

}  // namespace sketchmimic
