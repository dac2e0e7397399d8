#include "io/sim_report_io.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "core/file_util.hpp"

namespace sketchmimic {

namespace {

// JSON has no infinity: a diverged simulation's errors are null.
nlohmann::json Number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

}  // namespace

std::string FormatSimulateReportJson(const SimulateReport& r) {
  nlohmann::json j;
  j["simulator"] = "MuJoCo 2.2.2";
  j["controller"] = r.controller;
  j["kp"] = r.kp;
  j["kd"] = r.kd;
  j["timestep"] = r.timestep;
  j["duration"] = r.duration;
  j["hold"] = r.hold;
  j["steps"] = r.steps;
  j["thresholds"] = {{"max_error", r.thresholds.max_error},
                     {"max_drift", r.thresholds.max_drift},
                     {"max_settle", r.thresholds.max_settle},
                     {"max_depth", r.thresholds.max_depth},
                     {"max_overspeed", r.thresholds.max_overspeed}};
  j["tracked"] = r.tracked;
  j["first_failure"] = r.first_failure;
  j["failures"] = r.failures;
  j["unstable"] = r.unstable;
  if (r.unstable) j["unstable_time"] = r.unstable_time;
  j["joints"] = nlohmann::json::array();
  for (const JointTracking& t : r.joints) {
    j["joints"].push_back({{"joint", t.joint},
                           {"max_error", Number(t.max_error)},
                           {"max_error_time", t.max_error_time},
                           {"rms_error", Number(t.rms_error)},
                           {"saturated_share", t.saturated_share},
                           {"max_speed_ratio", t.max_speed_ratio},
                           {"overspeed_share", t.overspeed_share},
                           {"settle_error", Number(t.settle_error)}});
  }
  j["points"] = nlohmann::json::array();
  for (const PointDrift& p : r.points) {
    nlohmann::json e = {{"point", p.name},
                        {"max_drift", Number(p.max_drift)},
                        {"max_drift_time", p.max_drift_time},
                        {"rms_drift", Number(p.rms_drift)}};
    if (p.has_stroke) {
      e["stroke_distance_planned"] = Number(p.stroke_planned);
      e["stroke_distance_simulated"] = Number(p.stroke_simulated);
    }
    j["points"].push_back(e);
  }
  j["checked_pairs"] = r.checked_pairs;
  j["static_pairs_left_out"] = r.static_pairs;
  j["contacts"] = nlohmann::json::array();
  for (const SimContact& c : r.contacts) {
    j["contacts"].push_back({{"pair", c.pair},
                             {"first_time", c.first_time},
                             {"last_time", c.last_time},
                             {"max_depth", c.max_depth},
                             {"max_depth_time", c.max_depth_time},
                             {"steps", c.steps}});
  }
  return j.dump(2) + "\n";
}

Status WriteSimulateReportJson(const std::string& path, const SimulateReport& report) {
  return WriteFileAtomic(path, FormatSimulateReportJson(report));
}

}  // namespace sketchmimic
