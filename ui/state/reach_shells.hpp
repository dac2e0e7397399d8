// The reach shells of the points the user picks: each sampled once on a
// thread of its own (tens of milliseconds on the G1), then kept, so the
// stroke's out-of-reach colouring and its note never wait for one.
#pragma once

#include <future>
#include <memory>
#include <string>
#include <vector>

#include "robot/reach_shell.hpp"
#include "robot/kinematics.hpp"
#include "sketch/target.hpp"

namespace sketchmimic::ui {

class ReachShells {
 public:
  static constexpr size_t kKept = 32;  ///< A long session's picks: the oldest go first.

  /// The shell of `point` on `model`: null until it is sampled (the first
  /// call starts that). The model is kept alive by the sampling thread.
  const ReachShell* Of(const std::shared_ptr<const RobotModel>& model, const RobotPoint& point);
  /// "tip's stroke leaves its reach on 23 % of its length (magenta,
  /// 0.21-0.48 s): ..." for a drawn point whose stroke goes where the point
  /// cannot; "" when it does not, or its shell is not sampled yet. `brief`:
  /// "94 % beyond reach (magenta, 0.08-1.02 s)" for the point's line.
  std::string Note(const std::shared_ptr<const RobotModel>& model, const MimicTarget& point, bool brief = false);

 private:
  struct Cached {
    const RobotModel* model;
    RobotPoint point;
    std::shared_future<std::shared_ptr<const ReachShell>> shell;
  };
  std::vector<Cached> cache_;
};

}  // namespace sketchmimic::ui
