// The one export pipeline, for the CLI and the editor alike: a result becomes
// the samples a controller file holds — sampled at the chosen rate (or a
// fixed-rate result thinned to it), refused when it breaks a limit at the
// 1 kHz check unless explicitly allowed (and then marked INFEASIBLE), and
// annotated with a header naming the robot and the origin. Writing the
// samples in a file format is io/trajectory_io.hpp's job.
#pragma once

#include <string>

#include "core/status.hpp"
#include "robot/robot_model.hpp"
#include "solve/metrics.hpp"
#include "timing/sampling.hpp"
#include "timing/scaling/time_scaling.hpp"

namespace sketchmimic {

struct ExportOptions {
  double rate_hz = 250.0;         ///< Output sample rate (Hz).
  bool allow_infeasible = false;  ///< Export even when a limit breaks (the file says so).
  std::string origin = "sketchmimic trajectory";  ///< First header line, e.g. "sketchmimic trajectory (editor export)".
  /// A section of the motion only (the editor's loop range): robot seconds
  /// [section_from, section_to], written from t = 0. section_to <= 0: all of it.
  double section_from = 0.0, section_to = 0.0;
};

/// Checks the rate: (0, 100000] Hz.
Status ValidateExportOptions(const ExportOptions& options);

/// Samples `trajectory` for a file. kInfeasible (nothing sampled) when the
/// metrics say a limit breaks and options.allow_infeasible is false. A
/// section is sampled from its start at the rate (and at its end) and moved
/// to start at t = 0; when it starts or ends moving, its header says so and
/// at what speed (a controller must be in that state to run it).
Expected<SampledTrajectory> ExportSamples(const RobotModel& model, const Trajectory& trajectory,
                                          const SolveMetrics& metrics, const ExportOptions& options);

/// The same for a trajectory that exists only as samples at `source_rate_hz`
/// (Pollard-style tracking): thinned to options.rate_hz.
Expected<SampledTrajectory> ExportSamples(const RobotModel& model, const SampledTrajectory& samples,
                                          double source_rate_hz, const SolveMetrics& metrics,
                                          const ExportOptions& options);

}  // namespace sketchmimic
