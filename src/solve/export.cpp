#include "solve/export.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/guard.hpp"
#include "core/text.hpp"
#include "solve/certificate.hpp"
#include "solve/collision_check.hpp"
#include "timing/sampling.hpp"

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
                                             DescribeLimits(model, metrics.ratios, metrics.agreement, metrics.torque_checked) +
                                             "); not exported");
}

void Annotate(const RobotModel& model, const SolveMetrics& metrics, const ExportOptions& options,
              SampledTrajectory& samples) {
  samples.header_notes.push_back(options.origin + " for robot '" + model.name() + "'");
  if (!metrics.feasible) {
    samples.header_notes.push_back("INFEASIBLE: breaks a limit at 1 kHz (" +
                                   DescribeLimits(model, metrics.ratios, metrics.agreement, metrics.torque_checked) + ")");
  }
  if (!metrics.collision_free()) {
    samples.header_notes.push_back("COLLIDES: " + DescribeClearance(metrics.clearance));
  }
}

// The section [from, to] at the rate from its start (and at its end), from t = 0.
Expected<SampledTrajectory> SampleSection(const RobotModel& model, const Trajectory& trajectory,
                                          const ExportOptions& options) {
  const double duration = trajectory.duration(), from = options.section_from, to = options.section_to;
  if (!(from >= 0.0) || !(to > from + 1e-9) || !(to <= duration + 1e-9)) {
    return InvalidInput("the section " + FormatNumber(from) + " .. " + FormatNumber(to) +
                        " s is not a stretch of the " + FormatNumber(duration) + " s motion");
  }
  const double end = std::min(to, duration);
  const double steps = std::floor((end - from) * options.rate_hz + 1e-9);
  if (steps > 50'000'000) return InvalidInput("the section would have more than 50000001 samples");
  std::vector<double> times;
  for (long k = 0; k <= static_cast<long>(steps); ++k) times.push_back(from + k / options.rate_hz);
  if (end - times.back() > 1e-9) times.push_back(end);
  auto sampled = SampleTrajectoryAt(model, trajectory, times, /*torques=*/true, nullptr);
  if (!sampled.ok()) return sampled.status();
  for (double& t : sampled->t) t -= from;
  return sampled;
}

// Where the section starts and ends in motion, the header says at what speed.
void NoteSection(double duration, const ExportOptions& options, SampledTrajectory& samples) {
  const double start = samples.qd.row(0).cwiseAbs().maxCoeff();
  const double end = samples.qd.row(samples.samples() - 1).cwiseAbs().maxCoeff();
  std::string note = "SECTION: robot time " + FormatNumber(options.section_from) + " .. " +
                     FormatNumber(std::min(options.section_to, duration)) + " s of the " + FormatNumber(duration) +
                     " s motion, written from t = 0";
  if (start > 1e-6 || end > 1e-6) {
    note += "; it starts moving (up to " + FormatNumber(start) + " rad/s) and ends at up to " + FormatNumber(end) +
            " rad/s: a controller runs it only from its first sample's state";
  }
  samples.header_notes.push_back(note);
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
    auto sampled = options.section_to > 0.0 ? SampleSection(model, trajectory, options)
                                            : SampleTrajectory(model, trajectory, options.rate_hz);
    if (!sampled.ok()) return sampled.status();
    Annotate(model, metrics, options, *sampled);
    if (options.section_to > 0.0) NoteSection(trajectory.duration(), options, *sampled);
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
