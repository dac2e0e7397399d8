#include "io/limits_io.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/file_util.hpp"
#include "core/text.hpp"
#include "io/json_util.hpp"

namespace sketchmimic {

namespace fs = std::filesystem;

std::string SidecarLimitsPath(const std::string& urdf_path) {
  fs::path p(urdf_path);
  p.replace_extension(".limits.json");
  return p.string();
}

namespace {

Expected<RobotModel> ApplyLimitsJsonUnguarded(const RobotModel& model, const std::string& json_text,
                                              const std::string& source_name) {
  auto parsed = ParseJson(json_text, source_name);
  if (!parsed.ok()) return parsed.status();
  nlohmann::json doc = std::move(parsed).value();
  if (!doc.is_object()) return InvalidInput(source_name + ": expected a JSON object at the top level");
  RobotDescription updated = model.description();
  for (auto it = doc.begin(); it != doc.end(); ++it) {
    const std::string& key = it.key();
    if (key == "gravity") {
      const auto& g = it.value();
      if (!g.is_array() || g.size() != 3 || !std::all_of(g.begin(), g.end(), [](const auto& x) { return x.is_number(); })) {
        return InvalidInput(source_name + ": \"gravity\" must be an array of 3 numbers");
      }
      const Eigen::Vector3d gravity(g[0].get<double>(), g[1].get<double>(), g[2].get<double>());
      if (!gravity.allFinite()) return InvalidInput(source_name + ": \"gravity\" must be finite");
      updated.gravity = gravity;
    } else if (key == "acceleration" || key == "velocity" || key == "effort" || key == "jerk" || key == "armature") {
      if (!it.value().is_object()) {
        return InvalidInput(source_name + ": \"" + key + "\" must be an object mapping joint names to numbers");
      }
      for (auto j = it.value().begin(); j != it.value().end(); ++j) {
        const auto joint = model.FindJoint(j.key());
        if (!joint) return InvalidInput(source_name + ": " + key + ": unknown joint '" + j.key() + "'");
        const int dof = model.joints()[*joint].dof;
        if (dof < 0) return InvalidInput(source_name + ": " + key + ": joint '" + j.key() + "' is fixed");
        if (!j.value().is_number()) {
          return InvalidInput(source_name + ": " + key + " limit of joint '" + j.key() + "' must be a number, got " +
                              j.value().dump());
        }
        const double value = j.value().get<double>();
        if (key == "armature") {
          if (!std::isfinite(value) || value < 0.0) {
            return InvalidInput(source_name + ": armature " + FormatNumber(value) + " of joint '" + j.key() +
                                "' must be a finite number >= 0 (kg m^2)");
          }
          updated.limits[dof].armature = value;
          continue;
        }
        if (!std::isfinite(value) || value <= 0.0) {
          return InvalidInput(source_name + ": " + key + " limit " + FormatNumber(value) + " of joint '" + j.key() +
                              "' must be a finite number > 0");
        }
        DofLimits& l = updated.limits[dof];
        (key == "acceleration" ? l.acceleration : key == "velocity" ? l.velocity : key == "jerk" ? l.jerk : l.effort) = value;
      }
    } else if (IsFreeTextKey(key)) {
      // Free-form documentation keys.
    } else {
      return InvalidInput(source_name + ": unknown key \"" + key +
                          "\" (expected gravity, acceleration, velocity, effort, jerk, armature)");
    }
  }
  for (int i = 0; i < model.nq(); ++i) {
    if (!std::isfinite(updated.limits[i].acceleration)) {
      return InvalidInput(source_name + ": acceleration limit of joint '" + model.DofName(i) + "' is missing");
    }
  }
  updated.limits_path = source_name;
  return RobotModel(std::move(updated));
}

}  // namespace

Expected<RobotModel> ApplyLimitsJson(const RobotModel& model, const std::string& json_text,
                                     const std::string& source_name) {
  return GuardJsonReader(source_name, [&] { return ApplyLimitsJsonUnguarded(model, json_text, source_name); });
}

Expected<RobotModel> ApplyLimitsFile(const RobotModel& model, const std::string& path) {
  auto text = ReadFile(path, size_t(16) << 20);
  if (!text.ok()) return text.status();
  return ApplyLimitsJson(model, *text, path);
}

}  // namespace sketchmimic
