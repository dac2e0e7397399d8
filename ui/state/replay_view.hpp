// The shown result replayed in MuJoCo (sim/simulate.hpp), as the editor
// shows it: the simulated robot's poses (a ghost beside the planned one),
// each joint's tracking error for the plots, the steps where a motor was
// saturated for the timeline, and the verdict. Built on the worker thread.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "sim/simulate.hpp"
#include "state/result_view.hpp"

namespace sketchmimic::ui {

struct ReplayView {
  const ResultView* of = nullptr;  ///< The result replayed (compared by address, never dereferenced).
  SimulateReport report;           ///< Its figures (without the 1 kHz samples).
  PoseTrack poses;                 ///< The simulated robot (200 Hz), through the hold after the motion.
  std::vector<float> t;                   ///< Plot samples (100 Hz).
  std::vector<std::vector<float>> error;  ///< [joint][sample]: planned minus simulated (rad or m).
  std::vector<bool> saturated;            ///< [sample]: some motor at its effort limit.
  /// "tracked: worst 0.47 mrad (joint_6), 0 contacts" or "NOT tracked: ...".
  std::string summary;
};

/// The view of `report` (simulated with keep_samples) of `view`'s result,
/// `planned` the samples it was simulated from.
std::shared_ptr<const ReplayView> BuildReplayView(const RobotModel& model, const ResultView& view,
                                                  const SampledTrajectory& planned, SimulateReport report);

}  // namespace sketchmimic::ui
