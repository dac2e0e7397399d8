#include "solve/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/text.hpp"
#include "geometric/initial_path.hpp"
#include "robot/robot_data.hpp"
#include "solve/certificate.hpp"

namespace sketchmimic {

const char* ResultStatusName(ResultStatus status) {
  switch (status) {
    case ResultStatus::kOk: return "ok";
    case ResultStatus::kInfeasible: return "infeasible";
  }
  return "unknown";
}

std::string Verdict(const SolveMetrics& m) {
  const bool checked = m.clearance.checked, clear = m.collision_free();
  if (m.preview) return "PREVIEW: jerk-free timing, not checked yet (the certified result follows)";
  if (!m.feasible) return std::string("NOT feasible at 1 kHz") + (clear ? "" : ", and collides");
  if (!clear) return "COLLIDES at 1 kHz (every limit holds)";
  return checked ? "feasible at 1 kHz, collision-free" : "feasible at 1 kHz (collisions not checked)";
}

SolveMetrics OfFullLimits(SolveMetrics m, double limit_scale) {
  if (limit_scale == m.limit_scale) return m;
  const double f = limit_scale / m.limit_scale;
  for (const LimitKind kind : kDynamicLimits) m.ratios[kind].ratio *= f;
  m.agreement.ratio *= f;  // what a motion may disagree by grows with the limits
  m.limit_scale = limit_scale;
  return m;
}

SolveMetrics WithObjective(SolveMetrics metrics, double beta, double gamma) {
  metrics.objective_beta = beta;
  metrics.objective_gamma = gamma;
  metrics.objective = metrics.geometric_mse + beta * metrics.temporal_mse + gamma * metrics.duration;
  return metrics;
}

SketchTiming MakeSketchTiming(const SketchParameterization& param, int segments) {
  SketchTiming timing;
  timing.duration = param.duration();
  timing.normalized.resize(segments + 1);
  timing.initial_speed.resize(segments + 1);
  const double h = 1.0 / segments;
  for (int i = 0; i <= segments; ++i) {
    const double s = i * h;
    timing.normalized[i] = param.TimeAt(s) / param.duration();
    const double dt_ds = param.AverageTimeDerivative(s, 2.0 * h);
    timing.initial_speed[i] = dt_ds > 0.0 ? 1.0 / dt_ds : 1.0 / param.duration();
  }
  timing.normalized.front() = 0.0;
  timing.normalized.back() = 1.0;
  return timing;
}

double GeometricMse(const RobotModel& model, const std::vector<MimicTarget>& targets,
                    const SketchParameterization& param, const JointPath& path) {
  RobotData data(model);
  double weight_sum = 0.0;
  for (int k = 0; k < static_cast<int>(targets.size()); ++k) weight_sum += param.weights()[k];
  return GeometricError(model, data, targets, param, path, 1001) / std::max(weight_sum, 1e-300);
}

double TemporalMse(const SketchParameterization& param, const TimeScaling& scaling) {
  const int samples = 1001;
  std::vector<double> normalized(samples);
  for (int i = 0; i < samples; ++i) normalized[i] = param.TimeAt(static_cast<double>(i) / (samples - 1)) / param.duration();
  return RelativeTemporalError(scaling, normalized);
}

SolveMetrics ComputeMetrics(const RobotModel& model, const std::vector<MimicTarget>& targets,
                            const SketchParameterization& param, const Trajectory& trajectory, bool check_torque,
                            double tolerance) {
  SolveMetrics m;
  m.geometric_mse = GeometricMse(model, targets, param, trajectory.path);
  m.temporal_mse = TemporalMse(param, trajectory.scaling);
  m.duration = trajectory.duration();
  m.sketch_duration = param.duration();
  m.torque_checked = check_torque && model.has_inertials();
  m.balance_checked = m.torque_checked && model.stance();
  // The certificate every solver's verdict comes from (solve/certificate.hpp).
  CertificateOptions certify;
  certify.tolerance = tolerance;
  certify.torque = check_torque;
  auto certificate = CertifyTrajectory(model, trajectory, certify);
  if (certificate.ok()) {
    m.ratios = certificate->limits.ratios;
    m.agreement = certificate->limits.agreement;
    m.feasible = certificate->feasible();
  }
  m.jerk_limited = model.has_jerk_limits() && trajectory.scaling.smooth();
  m.binding = AnalyzeBinding(model, trajectory, m.torque_checked).summary;
  return m;
}

std::string TimeSpanWarning(const RobotModel& model, const std::vector<MimicTarget>& targets) {
  if (targets.size() < 2) return {};
  double start = -1e300, end = 1e300, longest = 0.0;
  std::string spans;
  for (const MimicTarget& t : targets) {
    if (t.stroke.size() < 2) return {};
    const double t0 = t.stroke.t.front(), t1 = t.stroke.t.back();
    start = std::max(start, t0);
    end = std::min(end, t1);
    longest = std::max(longest, t1 - t0);
    const int link = t.point.link;
    const std::string name = link >= 0 && link < static_cast<int>(model.links().size()) ? model.links()[link].name
                                                                                          : "a point";
    spans += StrFormat("%s%s %.2f-%.2f s", spans.empty() ? "" : ", ", name.c_str(), t0, t1);
  }
  const double common = std::max(0.0, end - start);
  if (common >= 0.98 * longest) return {};
  return StrFormat("the strokes cover different times (%s): only their common %.2f s (%.2f-%.2f s) is mimicked, "
                   "the rest of the longer strokes is left out",
                   spans.c_str(), common, start, end);
}

}  // namespace sketchmimic
