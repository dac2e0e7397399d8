#include "io/report_io.hpp"

#include <nlohmann/json.hpp>

#include "core/guard.hpp"
#include "core/file_util.hpp"

namespace sketchmimic {

std::string FormatReportJson(const SolveMetrics& m) {
  nlohmann::json doc;
  doc["status"] = ResultStatusName(m.status());
  doc["geometric_mse"] = m.geometric_mse;
  doc["temporal_mse"] = m.temporal_mse;
  doc["duration"] = m.duration;
  doc["sketch_duration"] = m.sketch_duration;
  // J = f_g + beta f_t + gamma t_f with the weights the solve used (every method).
  doc["objective"] = m.objective;
  doc["objective_weights"] = {{"beta", m.objective_beta}, {"gamma", m.objective_gamma}};
  if (m.outer_iterations > 0 || m.decoupled_objective > 0.0) {
    doc["time_aware"] = {{"outer_iterations", m.outer_iterations}, {"decoupled_objective", m.decoupled_objective}};
  }
  doc["feasible"] = m.feasible;
  const auto ratio = [&m](LimitKind kind, bool checked) {
    return checked ? nlohmann::json(m.ratios[kind].ratio) : nlohmann::json(nullptr);
  };
  doc["max_ratio"] = {{"velocity", ratio(LimitKind::kVelocity, true)},
                      {"acceleration", ratio(LimitKind::kAcceleration, true)},
                      {"torque", ratio(LimitKind::kTorque, m.torque_checked)},
                      {"jerk", ratio(LimitKind::kJerk, m.jerk_limited)},
                      {"balance", ratio(LimitKind::kBalance, m.balance_checked)}};
  doc["limit_scale"] = m.limit_scale;  // max_ratio is to the full limits: at most limit_scale when feasible
  doc["jerk_limited"] = m.jerk_limited;
  doc["tempo"] = TempoName(m.tempo);
  nlohmann::json share = nlohmann::json::object();
  for (int k = 0; k < kLimitKinds; ++k) share[LimitKindName(static_cast<LimitKind>(k))] = m.binding.share[k];
  nlohmann::json joints = nlohmann::json::array();
  for (const BindingJoint& j : m.binding.top_joints) joints.push_back({{"joint", j.name}, {"share", j.share}});
  doc["binding"] = {{"share", share}, {"joints", joints}};
  if (m.jerk_limited) doc["jerk_free_duration"] = m.jerk_free_duration;
  if (m.clearance.checked) {
    const ClearanceReport& c = m.clearance;
    doc["collision"] = {{"collision_free", c.clear()},
                        {"margin", c.margin},
                        {"min_distance", c.min_distance},
                        {"min_pair", c.min_pair},
                        {"min_time", c.min_time},
                        {"samples", c.samples},
                        {"samples_within_margin", c.violations.size()},
                        {"stage1_clearance", m.diagnostics.stage1_clearance},
                        {"stage1_penalty_rounds", m.diagnostics.collision_rounds},
                        {"refinements", m.diagnostics.collision_refinements}};
    if (c.min_pair_margin != c.margin) doc["collision"]["min_pair_margin"] = c.min_pair_margin;  // its obstacle's own
  }
  if (m.balance_checked) {
    doc["stage1_balance"] = {{"com_margin", m.diagnostics.stage1_com_margin},
                             {"penalty_rounds", m.diagnostics.balance_rounds}};
  }
  if (!m.pins.empty()) {
    nlohmann::json pins = nlohmann::json::array();
    for (const PinOutcome& o : m.pins) {
      pins.push_back({{"point", o.point},
                      {"point_index", o.pin.target},
                      {"sample", o.pin.shown_sample()},
                      {"time", o.pin.time},
                      {"achieved", o.achieved},
                      {"earliest", o.earliest},
                      {"met", o.met()}});
    }
    doc["pins"] = pins;
  }
  doc["solve_ms"] = {{"geometric", m.diagnostics.geometric_ms},
                     {"timing", m.diagnostics.timing_ms},
                     {"total", m.diagnostics.total_ms}};
  doc["iterations"] = {{"geometric", m.diagnostics.geometric_iterations}, {"timing", m.diagnostics.timing_iterations}};
  doc["timing_refinements"] = m.diagnostics.timing_refinements;
  if (m.control_points > 0) doc["control_points"] = m.control_points;
  doc["torque_checked"] = m.torque_checked;
  return doc.dump(2) + "\n";
}

Status WriteReportJson(const std::string& path, const SolveMetrics& metrics) {
  return GuardApi("writing a report", [&]() -> Status {
    return WriteFileAtomic(path, FormatReportJson(metrics));
  });
}

}  // namespace sketchmimic
