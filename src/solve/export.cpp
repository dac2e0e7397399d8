#include "solve/export.hpp"

#include <cmath>

#include "core/guard.hpp"
#include "core/text.hpp"
#include "solve/collision_check.hpp"

namespace sketchmimic {

namespace {

// The gate and the header, shared by both kinds of result.
Status Gate(const RobotModel& model, const SolveMetrics& metrics, const ExportOptions& options) {
  if ((metrics.feasible && metrics.collision_free()) || options.allow_infeasible) return Status::Ok();
  if (metrics.feasible) {
    return Status(StatusCode::kInfeasible,
                  "the trajectory collides (" + DescribeClearance(metrics.clearance) + "); not exported");
  }
  return Status(StatusCode::kInfeasible, "the trajectory breaks a limit when re-sampled at 1 kHz (" +
                                             DescribeRatios(model, metrics.ratios, metrics.torque_checked) +
                                             "); not exported");
}

void Annotate(const RobotModel& model, const SolveMetrics& metrics, const ExportOptions& options,
              SampledTrajectory& samples) {
  samples.header_notes.push_back(options.origin + " for robot '" + model.name() + "'");
  if (!metrics.feasible) {
    samples.header_notes.push_back("INFEASIBLE: breaks a limit at 1 kHz (" +
                                   DescribeRatios(model, metrics.ratios, metrics.torque_checked) + ")");
  }
  if (!metrics.collision_free()) {
    samples.header_notes.push_back("COLLIDES: " + DescribeClearance(metrics.clearance));
  }
}

}  // namespace

Status ValidateExportOptions(const ExportOptions& options) {
  if (!(options.rate_hz > 0.0) || !std::isfinite(options.rate_hz) || options.rate_hz > 1e5) {
    return InvalidInput("sample rate " + FormatNumber(options.rate_hz) + " Hz must be in (0, 100000]");
  }
  return Status::Ok();
}

Expected<SampledTrajectory> ExportSamples(const RobotModel& model, const Trajectory& trajectory,
                                          const SolveMetrics& metrics, const ExportOptions& options) {
  return GuardApi("exporting a trajectory", [&]() -> Expected<SampledTrajectory> {
    SM_RETURN_IF_ERROR(ValidateExportOptions(options));
    SM_RETURN_IF_ERROR(Gate(model, metrics, options));
    auto sampled = SampleTrajectory(model, trajectory, options.rate_hz);
    if (!sampled.ok()) return sampled.status();
    Annotate(model, metrics, options, *sampled);
    return sampled;
  });
}

Expected<SampledTrajectory> ExportSamples(const RobotModel& model, const SampledTrajectory& samples,
                                          double source_rate_hz, const SolveMetrics& metrics,
                                          const ExportOptions& options) {
  return GuardApi("exporting a trajectory", [&]() -> Expected<SampledTrajectory> {
    SM_RETURN_IF_ERROR(ValidateExportOptions(options));
    SM_RETURN_IF_ERROR(Gate(model, metrics, options));
    auto thinned = ThinSamples(samples, source_rate_hz, options.rate_hz);
    if (!thinned.ok()) return thinned.status();
    Annotate(model, metrics, options, *thinned);
    return thinned;
  });
}

}  // namespace sketchmimic
