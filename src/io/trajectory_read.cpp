// Reading back the JSON and ROS YAML trajectories (io/trajectory_io.hpp);
// CSV is read in trajectory_io.cpp. yaml-cpp is seen only here.
#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <set>
#include <vector>

#include "core/file_util.hpp"
#include "core/guard.hpp"
#include "core/text.hpp"
#include "io/json_util.hpp"
#include "io/trajectory_io.hpp"

namespace sketchmimic {

namespace {

constexpr double kMaxTrajectorySeconds = 86400.0;

// A trajectory as its points list it: joint names in file order, one row per point.
struct PointTable {
  std::vector<std::string> names;
  std::vector<double> t;
  std::vector<std::vector<double>> q, qd, qdd, tau, qddd;  // tau, qddd rows may be empty
  std::vector<std::vector<double>> base;  // a floating base's pose (x y z qw qx qy qz) per point, or none
};

Status CheckRow(const std::vector<double>& row, size_t joints, const std::string& where, bool optional) {
  if (optional && row.empty()) return Status::Ok();
  if (row.size() != joints) {
    return InvalidInput(where + ": expected " + std::to_string(joints) + " values (one per joint), got " +
                        std::to_string(row.size()));
  }
  for (const double v : row) {
    if (!std::isfinite(v)) return InvalidInput(where + ": values must be finite");
  }
  return Status::Ok();
}

// Velocities or accelerations are given for every point or for none (an empty
// list counts as none, as ROS leaves them).
Expected<bool> ColumnGiven(const std::vector<std::vector<double>>& rows, const std::string& source, const char* key) {
  const bool first = !rows.empty() && !rows[0].empty();
  for (size_t k = 0; k < rows.size(); ++k) {
    if (rows[k].empty() == first) {
      return InvalidInput(source + ": points[" + std::to_string(k) + "]." + key + ": " + (first ? "empty" : "given") +
                          " where points[0]." + key + " is " + (first ? "given" : "empty") +
                          " (give it for every point or for none)");
    }
  }
  return first;
}

// The table as the robot's samples: joints matched by name, the rest held.
Expected<SampledTrajectory> FromTable(const PointTable& p, const std::string& source, const RobotModel& model,
                                      const Eigen::VectorXd& hold) {
  if (p.names.empty()) return InvalidInput(source + ": joint_names is empty");
  std::vector<int> dof(p.names.size());
  std::vector<int> listed_at(model.nq(), -1);
  for (size_t c = 0; c < p.names.size(); ++c) {
    const auto d = model.FindDof(p.names[c]);
    if (!d) {
      return InvalidInput(source + ": joint_names: '" + Ellipsize(p.names[c], 80) + "' names no movable joint of robot '" +
                          model.name() + "'");
    }
    if (listed_at[*d] >= 0) {
      return InvalidInput(source + ": joint_names: '" + p.names[c] + "' is listed twice (entries " +
                          std::to_string(listed_at[*d] + 1) + " and " + std::to_string(c + 1) + ")");
    }
    listed_at[*d] = static_cast<int>(c);
    dof[c] = *d;
  }
  const int m = static_cast<int>(p.t.size()), n = model.nq();
  if (m < 1) return InvalidInput(source + ": no points");
  const size_t joints = p.names.size();
  auto given_qd = ColumnGiven(p.qd, source, "velocities");
  if (!given_qd.ok()) return given_qd.status();
  auto given_qdd = ColumnGiven(p.qdd, source, "accelerations");
  if (!given_qdd.ok()) return given_qdd.status();
  if (*given_qdd && !*given_qd) {
    return InvalidInput(source + ": accelerations without velocities (give velocities too, or positions only)");
  }
  bool has_jerk = true;
  for (int k = 0; k < m; ++k) {
    const std::string where = source + ": points[" + std::to_string(k) + "]";
    SM_RETURN_IF_ERROR(CheckRow(p.q[k], joints, where + ".positions", false));
    SM_RETURN_IF_ERROR(CheckRow(p.qd[k], joints, where + ".velocities", true));
    SM_RETURN_IF_ERROR(CheckRow(p.qdd[k], joints, where + ".accelerations", true));
    SM_RETURN_IF_ERROR(CheckRow(p.tau[k], joints, where + ".effort", true));
    SM_RETURN_IF_ERROR(CheckRow(p.qddd[k], joints, where + ".jerks", true));
    has_jerk = has_jerk && !p.qddd[k].empty();
    if (!std::isfinite(p.t[k]) || std::abs(p.t[k]) > kMaxTrajectorySeconds) {
      return InvalidInput(where + ": time_from_start " + FormatNumber(p.t[k]) + " s is out of range (|t| <= 86400 s)");
    }
    if (k > 0 && !(p.t[k] > p.t[k - 1])) {
      return InvalidInput(where + ": time_from_start must increase (" + FormatNumber(p.t[k]) + " s after " +
                          FormatNumber(p.t[k - 1]) + " s)");
    }
  }
  SampledTrajectory tr;
  tr.joint_names = model.DofNames();
  tr.t = p.t;
  tr.has_velocities = *given_qd;
  tr.has_accelerations = *given_qdd;
  tr.q.resize(m, n);
  if (*given_qd) tr.qd.setZero(m, n);
  if (*given_qdd) tr.qdd.setZero(m, n);
  if (has_jerk) tr.qddd.setZero(m, n);
  for (int k = 0; k < m; ++k) {
    tr.q.row(k) = hold.transpose();
    for (size_t c = 0; c < joints; ++c) {
      tr.q(k, dof[c]) = p.q[k][c];
      if (*given_qd) tr.qd(k, dof[c]) = p.qd[k][c];
      if (*given_qdd) tr.qdd(k, dof[c]) = p.qdd[k][c];
      if (has_jerk) tr.qddd(k, dof[c]) = p.qddd[k][c];
    }
  }
  // A floating base's pose (simulate --stance --out): 7 values on every point or on none.
  if (!p.base.empty()) {
    auto given = ColumnGiven(p.base, source, "base");
    if (!given.ok()) return given.status();
    if (*given) {
      tr.base.resize(m, 7);
      for (int k = 0; k < m; ++k) {
        if (p.base[k].size() != 7) {
          return InvalidInput(source + ": points[" + std::to_string(k) + "].base: expected 7 values (x y z qw qx qy qz), got " +
                              std::to_string(p.base[k].size()));
        }
        for (int c = 0; c < 7; ++c) tr.base(k, c) = p.base[k][c];
      }
    }
  }
  // Torques are recomputed by inverse dynamics when checked: a file's own are never trusted.
  return tr;
}

// ---------------------------------------------------------------- JSON

Expected<std::vector<double>> JsonRow(const nlohmann::json& point, const char* key, const std::string& where,
                                      bool optional) {
  if (!point.contains(key)) {
    if (optional) return std::vector<double>{};
    return InvalidInput(where + ": missing \"" + key + "\"");
  }
  const nlohmann::json& v = point[key];
  if (!v.is_array()) return InvalidInput(where + "." + key + ": must be a list of numbers");
  std::vector<double> row;
  for (const auto& x : v) {
    if (!x.is_number()) return InvalidInput(where + "." + key + ": must be a list of numbers");
    row.push_back(x.get<double>());
  }
  return row;
}

// ---------------------------------------------------------------- YAML

std::string YamlWhere(const std::string& source, const YAML::Node& node, const std::string& field) {
  const YAML::Mark mark = node.Mark();
  return source + (mark.line >= 0 ? ":" + std::to_string(mark.line + 1) : std::string()) + ": " + field;
}

Expected<std::vector<double>> YamlRow(const YAML::Node& point, const char* key, const std::string& source,
                                      const std::string& field, bool optional) {
  const YAML::Node v = point[key];
  if (!v) {
    if (optional) return std::vector<double>{};
    return InvalidInput(YamlWhere(source, point, field) + ": missing \"" + key + "\"");
  }
  if (!v.IsSequence()) return InvalidInput(YamlWhere(source, v, field + "." + key) + ": must be a list of numbers");
  std::vector<double> row;
  for (const auto& x : v) {
    try {
      row.push_back(x.as<double>());
    } catch (const YAML::Exception&) {
      return InvalidInput(YamlWhere(source, x, field + "." + key) + ": must be a list of numbers");
    }
  }
  return row;
}

// builtin_interfaces/Duration: {sec, nanosec} (ROS 2) or {secs, nsecs} (ROS 1).
Expected<double> YamlDuration(const YAML::Node& point, const std::string& source, const std::string& field) {
  const YAML::Node d = point["time_from_start"];
  if (!d || !d.IsMap()) {
    return InvalidInput(YamlWhere(source, point, field) + ": missing time_from_start {sec, nanosec}");
  }
  const bool ros2 = d["sec"] || d["nanosec"];
  const YAML::Node s = d[ros2 ? "sec" : "secs"], ns = d[ros2 ? "nanosec" : "nsecs"];
  if (!s || !ns) {
    return InvalidInput(YamlWhere(source, d, field + ".time_from_start") +
                        ": needs sec and nanosec (ROS 2) or secs and nsecs (ROS 1)");
  }
  try {
    const long long sec = s.as<long long>(), nanosec = ns.as<long long>();
    if (nanosec < 0 || nanosec >= 1000000000LL) {
      return InvalidInput(YamlWhere(source, ns, field + ".time_from_start") + ": nanoseconds must be in [0, 1e9)");
    }
    return static_cast<double>(sec) + 1e-9 * static_cast<double>(nanosec);
  } catch (const YAML::Exception&) {
    return InvalidInput(YamlWhere(source, d, field + ".time_from_start") + ": must be whole numbers");
  }
}

// yaml-cpp keeps both entries of a key given twice and answers with the
// first: a file whose second joint_names is the one its author meant would
// be read silently wrong. Every mapping is walked (without recursion).
Status CheckDuplicateKeys(const YAML::Node& root, const std::string& source) {
  std::vector<YAML::Node> pending = {root};
  while (!pending.empty()) {
    const YAML::Node node = pending.back();
    pending.pop_back();
    if (node.IsMap()) {
      std::set<std::string> keys;
      for (const auto& entry : node) {
        if (entry.first.IsScalar() && !keys.insert(entry.first.Scalar()).second) {
          return InvalidInput(YamlWhere(source, entry.first, "") + "duplicate key '" + Ellipsize(entry.first.Scalar()) +
                              "'");
        }
        pending.push_back(entry.second);
      }
    } else if (node.IsSequence()) {
      for (const auto& item : node) pending.push_back(item);
    }
  }
  return Status::Ok();
}

Expected<PointTable> YamlTable(const std::string& text, const std::string& source) {
  YAML::Node doc;
  try {
    doc = YAML::Load(text);
  } catch (const YAML::DeepRecursion& e) {
    return InvalidInput(source + ":" + std::to_string(e.mark.line + 1) +
                        ": not YAML (nested deeper than the reader's limit of " + std::to_string(e.depth()) +
                        " levels)");
  } catch (const YAML::Exception& e) {
    return InvalidInput(source + ":" + std::to_string(e.mark.line + 1) + ": not YAML (" + e.msg + ")");
  }
  if (!doc.IsMap()) return InvalidInput(source + ": expected a trajectory_msgs/JointTrajectory mapping");
  SM_RETURN_IF_ERROR(CheckDuplicateKeys(doc, source));
  PointTable table;
  const YAML::Node names = doc["joint_names"];
  if (!names || !names.IsSequence()) return InvalidInput(source + ": missing joint_names (a list of joint names)");
  for (const auto& n : names) {
    if (!n.IsScalar()) return InvalidInput(YamlWhere(source, n, "joint_names") + ": names must be strings");
    table.names.push_back(n.as<std::string>());
  }
  const YAML::Node points = doc["points"];
  if (!points || !points.IsSequence()) return InvalidInput(source + ": missing points (a list)");
  int k = 0;
  for (const auto& p : points) {
    const std::string field = "points[" + std::to_string(k++) + "]";
    if (!p.IsMap()) return InvalidInput(YamlWhere(source, p, field) + ": must be a mapping");
    auto t = YamlDuration(p, source, field);
    if (!t.ok()) return t.status();
    table.t.push_back(*t);
    for (const auto& [key, target, optional] :
         {std::tuple{"positions", &table.q, false}, std::tuple{"velocities", &table.qd, true},
          std::tuple{"accelerations", &table.qdd, true}, std::tuple{"effort", &table.tau, true}}) {
      auto row = YamlRow(p, key, source, field, optional);
      if (!row.ok()) return row.status();
      target->push_back(std::move(row).value());
    }
    table.qddd.emplace_back();
  }
  return table;
}

std::string Lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

}  // namespace

Expected<SampledTrajectory> ParseTrajectoryJson(const std::string& text, const std::string& source,
                                               const RobotModel& model, const Eigen::VectorXd& hold) {
  return GuardJsonReader(source, [&]() -> Expected<SampledTrajectory> {
    auto parsed = ParseJson(text, source);
    if (!parsed.ok()) return parsed.status();
    const nlohmann::json& doc = *parsed;
    if (!doc.is_object()) return InvalidInput(source + ": expected a JSON object");
    if (!doc.contains("joint_names") || !doc["joint_names"].is_array()) {
      return InvalidInput(source + ": missing \"joint_names\" (a list of joint names)");
    }
    PointTable table;
    for (const auto& n : doc["joint_names"]) {
      if (!n.is_string()) return InvalidInput(source + ": joint_names: names must be strings");
      table.names.push_back(n.get<std::string>());
    }
    if (!doc.contains("points") || !doc["points"].is_array()) return InvalidInput(source + ": missing \"points\" (a list)");
    int k = 0;
    for (const auto& p : doc["points"]) {
      const std::string where = source + ": points[" + std::to_string(k++) + "]";
      if (!p.is_object()) return InvalidInput(where + ": must be an object");
      if (!p.contains("time_from_start")) return InvalidInput(where + ": missing \"time_from_start\" (seconds)");
      if (!p["time_from_start"].is_number()) {
        return InvalidInput(where + ": \"time_from_start\" must be a number of seconds, got " +
                            p["time_from_start"].dump());
      }
      table.t.push_back(p["time_from_start"].get<double>());
      for (const auto& [key, target, optional] :
           {std::tuple{"positions", &table.q, false}, std::tuple{"velocities", &table.qd, true},
            std::tuple{"accelerations", &table.qdd, true}, std::tuple{"effort", &table.tau, true},
            std::tuple{"jerks", &table.qddd, true}}) {
        auto row = JsonRow(p, key, where, optional);
        if (!row.ok()) return row.status();
        target->push_back(std::move(row).value());
      }
      auto base = JsonRow(p, "base", where, true);
      if (!base.ok()) return base.status();
      table.base.push_back(std::move(base).value());
    }
    return FromTable(table, source, model, hold);
  });
}

Expected<SampledTrajectory> ParseTrajectoryRosYaml(const std::string& text, const std::string& source,
                                                  const RobotModel& model, const Eigen::VectorXd& hold) {
  return GuardApi("reading a trajectory", [&]() -> Expected<SampledTrajectory> {
    try {
      auto table = YamlTable(text, source);
      if (!table.ok()) return table.status();
      return FromTable(*table, source, model, hold);
    } catch (const YAML::Exception& e) {
      return InvalidInput(source + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
    }
  });
}

Expected<SampledTrajectory> ReadTrajectoryFile(const std::string& path, const RobotModel& model,
                                               const Eigen::VectorXd& hold) {
  auto text = ReadFile(path);
  if (!text.ok()) return text.status();
  const std::string name = Lower(path);
  if (EndsWith(name, ".json")) return ParseTrajectoryJson(*text, path, model, hold);
  if (EndsWith(name, ".yaml") || EndsWith(name, ".yml")) return ParseTrajectoryRosYaml(*text, path, model, hold);
  if (EndsWith(name, ".csv")) return ParseTrajectoryCsv(*text, path, model, hold);
  // No telling extension: by the first characters that are not comments or blanks.
  const size_t first = text->find_first_not_of(" \t\r\n");
  if (first != std::string::npos && (*text)[first] == '{') return ParseTrajectoryJson(*text, path, model, hold);
  if (text->find("joint_names:") != std::string::npos) return ParseTrajectoryRosYaml(*text, path, model, hold);
  return ParseTrajectoryCsv(*text, path, model, hold);
}

}  // namespace sketchmimic
