#include "io/path_io.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "core/guard.hpp"
#include "io/json_util.hpp"
#include <set>

#include "core/file_util.hpp"

namespace sketchmimic {

namespace {
Expected<JointPath> ParsePathJsonUnguarded(const std::string& text, const std::string& source, const RobotModel& model,
                                           const Eigen::VectorXd& hold) {
  auto parsed = ParseJson(text, source);
  if (!parsed.ok()) return parsed.status();
  nlohmann::json doc = std::move(parsed).value();
  if (!doc.is_object()) return InvalidInput(source + ": expected a JSON object");
  for (const char* key : {"joints", "knots", "control_points"}) {
    if (!doc.contains(key)) return InvalidInput(source + ": missing key \"" + key + "\"");
  }
  if (doc.contains("degree") && !(doc["degree"].is_number_integer() && doc["degree"].get<int>() == 3)) {
    return InvalidInput(source + ": \"degree\" must be 3 (cubic B-splines), got " + doc["degree"].dump());
  }
  const auto& joints = doc["joints"];
  if (!joints.is_array() || joints.empty()) return InvalidInput(source + ": \"joints\" must be a non-empty array of names");
  std::vector<int> dof_of_column;
  std::set<std::string> seen;
  for (const auto& j : joints) {
    if (!j.is_string()) return InvalidInput(source + ": \"joints\" entries must be strings, got " + j.dump());
    const std::string name = j.get<std::string>();
    if (!seen.insert(name).second) return InvalidInput(source + ": joint '" + name + "' is listed twice");
    const auto dof = model.FindDof(name);
    if (!dof) return InvalidInput(source + ": joint '" + name + "' is not a movable joint of robot '" + model.name() + "'");
    dof_of_column.push_back(*dof);
  }
  const auto& knots_json = doc["knots"];
  if (!knots_json.is_array()) return InvalidInput(source + ": \"knots\" must be an array of numbers");
  std::vector<double> knots;
  for (const auto& k : knots_json) {
    if (!k.is_number()) return InvalidInput(source + ": knot " + k.dump() + " is not a number");
    knots.push_back(k.get<double>());
  }
  auto basis = BSplineBasis::Create(knots);
  if (!basis.ok()) return basis.status().WithContext(source);
  const auto& cps = doc["control_points"];
  if (!cps.is_array()) return InvalidInput(source + ": \"control_points\" must be an array of arrays");
  if (static_cast<int>(cps.size()) != basis->num_control_points()) {
    return InvalidInput(source + ": " + std::to_string(knots.size()) + " knots need " +
                        std::to_string(basis->num_control_points()) + " control points, got " +
                        std::to_string(cps.size()));
  }
  JointPath path;
  path.basis = *basis;
  path.control_points.resize(cps.size(), model.nq());
  for (size_t i = 0; i < cps.size(); ++i) {
    path.control_points.row(i) = hold.transpose();
    const auto& row = cps[i];
    if (!row.is_array() || row.size() != dof_of_column.size()) {
      return InvalidInput(source + ": control point " + std::to_string(i) + " must have " +
                          std::to_string(dof_of_column.size()) + " values");
    }
    for (size_t c = 0; c < row.size(); ++c) {
      if (!row[c].is_number() || !std::isfinite(row[c].get<double>())) {
        return InvalidInput(source + ": control point " + std::to_string(i) + " has a non-finite value " + row[c].dump());
      }
      path.control_points(i, dof_of_column[c]) = row[c].get<double>();
    }
  }
  for (int i = 0; i < path.control_points.rows(); ++i) {
    for (int j = 0; j < model.nq(); ++j) {
      const double v = path.control_points(i, j);
      const DofLimits& l = model.limits()[j];
      if (v < l.lower - 1e-9 || v > l.upper + 1e-9) {
        return InvalidInput(source + ": control point " + std::to_string(i) + " puts joint '" + model.DofName(j) +
                            "' at " + std::to_string(v) + ", outside its limits [" + std::to_string(l.lower) + ", " +
                            std::to_string(l.upper) + "]");
      }
    }
  }
  return path;
}
}  // namespace

Expected<JointPath> ParsePathJson(const std::string& text, const std::string& source, const RobotModel& model,
                                  const Eigen::VectorXd& hold) {
  return GuardJsonReader(source, [&] { return ParsePathJsonUnguarded(text, source, model, hold); });
}

Expected<JointPath> ReadPathJson(const std::string& file, const RobotModel& model, const Eigen::VectorXd& hold) {
  auto text = ReadFile(file, size_t(256) << 20);
  if (!text.ok()) return text.status();
  return ParsePathJson(*text, file, model, hold);
}

std::string FormatPathJson(const JointPath& path, const std::vector<std::string>& joint_names) {
  nlohmann::json doc;
  doc["joints"] = joint_names;
  doc["degree"] = 3;
  doc["knots"] = path.basis.knots();
  nlohmann::json cps = nlohmann::json::array();
  for (int i = 0; i < path.control_points.rows(); ++i) {
    std::vector<double> row(path.control_points.cols());
    for (int j = 0; j < path.control_points.cols(); ++j) row[j] = path.control_points(i, j);
    cps.push_back(row);
  }
  doc["control_points"] = cps;
  return doc.dump(1) + "\n";
}

Status WritePathJson(const std::string& file, const JointPath& path, const std::vector<std::string>& joint_names) {
  return GuardApi("writing a path", [&]() -> Status {
    return WriteFileAtomic(file, FormatPathJson(path, joint_names));
  });
}

}  // namespace sketchmimic
