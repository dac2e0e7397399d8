#include "io/trajectory_io.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>

#include "core/guard.hpp"
#include "io/csv.hpp"
#include "core/file_util.hpp"

namespace sketchmimic {

namespace {

constexpr double kMaxTrajectorySeconds = 86400.0;

// A floating base's pose: position, then unit quaternion (w first).
constexpr const char* kBaseColumns[7] = {"base_x", "base_y", "base_z", "base_qw", "base_qx", "base_qy", "base_qz"};

// The shortest text that reads back as the same double: the file holds
// exactly the samples that were certified.
std::string Num(double v) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), v);
  return std::string(buffer, result.ptr);
}

}  // namespace

Expected<TrajectoryFormat> ParseTrajectoryFormat(const std::string& name) {
  if (name == "csv") return TrajectoryFormat::kCsv;
  if (name == "json") return TrajectoryFormat::kJson;
  if (name == "ros" || name == "ros2") return TrajectoryFormat::kRos;
  if (name == "ros1") return TrajectoryFormat::kRos1;
  return InvalidInput("unknown trajectory format '" + name + "' (expected csv, json, ros or ros1)");
}

std::string FormatTrajectoryCsv(const SampledTrajectory& tr) {
  std::string out;
  for (const std::string& note : tr.header_notes) out += "# " + note + "\n";
  out += "t";
  for (const auto& j : tr.joint_names) out += "," + j;
  for (const auto& j : tr.joint_names) out += ",qd_" + j;
  for (const auto& j : tr.joint_names) out += ",qdd_" + j;
  if (tr.tau.size() > 0) {
    for (const auto& j : tr.joint_names) out += ",tau_" + j;
  }
  if (tr.qddd.size() > 0) {
    for (const auto& j : tr.joint_names) out += ",qddd_" + j;
  }
  const bool base = tr.base.rows() == tr.samples() && tr.samples() > 0;
  if (base) {
    for (const char* c : kBaseColumns) out += std::string(",") + c;
  }
  out += "\n";
  const int n = static_cast<int>(tr.joint_names.size());
  for (int k = 0; k < tr.samples(); ++k) {
    out += Num(tr.t[k]);
    for (const Eigen::MatrixXd* m : {&tr.q, &tr.qd, &tr.qdd, &tr.tau, &tr.qddd}) {
      if (m->size() == 0) continue;
      for (int j = 0; j < n; ++j) out += "," + Num((*m)(k, j));
    }
    if (base) {
      for (int c = 0; c < 7; ++c) out += "," + Num(tr.base(k, c));
    }
    out += "\n";
  }
  return out;
}

std::string FormatTrajectoryJson(const SampledTrajectory& tr) {
  nlohmann::json doc;
  doc["joint_names"] = tr.joint_names;
  if (!tr.header_notes.empty()) doc["notes"] = tr.header_notes;
  nlohmann::json points = nlohmann::json::array();
  const int n = static_cast<int>(tr.joint_names.size());
  for (int k = 0; k < tr.samples(); ++k) {
    nlohmann::json p;
    p["time_from_start"] = tr.t[k];
    const auto row = [n, k](const Eigen::MatrixXd& m) {
      std::vector<double> v(n);
      for (int j = 0; j < n; ++j) v[j] = m(k, j);
      return v;
    };
    p["positions"] = row(tr.q);
    p["velocities"] = row(tr.qd);
    p["accelerations"] = row(tr.qdd);
    if (tr.tau.size() > 0) p["effort"] = row(tr.tau);
    if (tr.qddd.size() > 0) p["jerks"] = row(tr.qddd);
    if (tr.base.rows() == tr.samples()) {
      p["base"] = {tr.base(k, 0), tr.base(k, 1), tr.base(k, 2), tr.base(k, 3), tr.base(k, 4), tr.base(k, 5), tr.base(k, 6)};
    }
    points.push_back(std::move(p));
  }
  doc["points"] = std::move(points);
  return doc.dump(1) + "\n";
}

std::string FormatTrajectoryRosYaml(const SampledTrajectory& tr, bool ros1) {
  // builtin_interfaces/Duration and Time: sec/nanosec in ROS 2, secs/nsecs in ROS 1.
  const std::string sec = ros1 ? "secs" : "sec", nsec = ros1 ? "nsecs" : "nanosec";
  std::string out = ros1 ? "# trajectory_msgs/JointTrajectory (ROS 1)\n" : "# trajectory_msgs/msg/JointTrajectory (ROS 2)\n";
  for (const std::string& note : tr.header_notes) out += "# " + note + "\n";
  if (tr.base.rows() > 0) out += "# the floating base's pose is not part of a JointTrajectory: write CSV or JSON for it\n";
  out += "header:\n  stamp: {" + sec + ": 0, " + nsec + ": 0}\n  frame_id: ''\njoint_names: [";
  for (size_t j = 0; j < tr.joint_names.size(); ++j) out += (j ? ", " : "") + std::string("'") + tr.joint_names[j] + "'";
  out += "]\npoints:\n";
  const int n = static_cast<int>(tr.joint_names.size());
  const auto list = [n](const Eigen::MatrixXd& m, int k) {
    std::string s = "[";
    for (int j = 0; j < n; ++j) s += (j ? ", " : "") + Num(m(k, j));
    return s + "]";
  };
  for (int k = 0; k < tr.samples(); ++k) {
    const double t = tr.t[k];
    long secs = static_cast<long>(std::floor(t));
    long nsecs = std::lround((t - secs) * 1e9);
    if (nsecs >= 1000000000L) {
      ++secs;
      nsecs -= 1000000000L;
    }
    out += "  - positions: " + list(tr.q, k) + "\n";
    out += "    velocities: " + list(tr.qd, k) + "\n";
    out += "    accelerations: " + list(tr.qdd, k) + "\n";
    out += "    effort: " + (tr.tau.size() > 0 ? list(tr.tau, k) : std::string("[]")) + "\n";
    out += "    time_from_start: {" + sec + ": " + std::to_string(secs) + ", " + nsec + ": " + std::to_string(nsecs) + "}\n";
  }
  return out;
}

Status WriteTrajectory(const std::string& path, const SampledTrajectory& trajectory, TrajectoryFormat format) {
  return GuardApi("writing a trajectory", [&]() -> Status {
    switch (format) {
      case TrajectoryFormat::kCsv: return WriteFileAtomic(path, FormatTrajectoryCsv(trajectory));
      case TrajectoryFormat::kJson: return WriteFileAtomic(path, FormatTrajectoryJson(trajectory));
      case TrajectoryFormat::kRos: return WriteFileAtomic(path, FormatTrajectoryRosYaml(trajectory));
      case TrajectoryFormat::kRos1: return WriteFileAtomic(path, FormatTrajectoryRosYaml(trajectory, true));
    }
    return Internal("unknown format");
  });
}

Expected<SampledTrajectory> ParseTrajectoryCsv(const std::string& text, const std::string& source,
                                               const RobotModel& model, const Eigen::VectorXd& hold) {
  return GuardApi("reading a trajectory", [&]() -> Expected<SampledTrajectory> {
    auto table = ParseCsv(text, source);
    if (!table.ok()) return table.status();
    const std::string where = source + ":" + std::to_string(table->header_line);
    const auto& header = table->header;
    if (header.empty() || header[0] != "t") return InvalidInput(where + ": the first column must be 't'");
    const int n = model.nq();
    // Column of each dof for each quantity (-1 if absent).
    std::vector<int> col_q(n, -1), col_qd(n, -1), col_qdd(n, -1), col_tau(n, -1), col_qddd(n, -1);
    int col_base[7] = {-1, -1, -1, -1, -1, -1, -1};  // a floating base's pose (simulate --stance --out)
    for (int c = 1; c < static_cast<int>(header.size()); ++c) {
      std::string name = header[c];
      const auto base = std::find_if(std::begin(kBaseColumns), std::end(kBaseColumns),
                                     [&](const char* b) { return name == b; });
      if (base != std::end(kBaseColumns) && !model.FindDof(name)) {
        col_base[base - std::begin(kBaseColumns)] = c;
        continue;
      }
      std::vector<int>* target = &col_q;
      for (const auto& [prefix, vec] : {std::pair<const char*, std::vector<int>*>{"qdd_", &col_qdd},
                                        {"qddd_", &col_qddd}, {"qd_", &col_qd}, {"tau_", &col_tau}}) {
        if (name.rfind(prefix, 0) == 0 && !model.FindDof(name)) {
          name = name.substr(std::string(prefix).size());
          target = vec;
          break;
        }
      }
      const auto dof = model.FindDof(name);
      if (!dof) {
        return InvalidInput(where + ": column '" + header[c] + "' names no movable joint of robot '" + model.name() + "'");
      }
      (*target)[*dof] = c;
    }
    // Positions for some joints; velocities and accelerations for every one of
    // them or for none (then the check derives them from the positions).
    bool any = false, some_qd = false, some_qdd = false;
    for (int j = 0; j < n; ++j) {
      any = any || col_q[j] >= 0;
      some_qd = some_qd || col_qd[j] >= 0;
      some_qdd = some_qdd || col_qdd[j] >= 0;
    }
    if (!any) return InvalidInput(where + ": no joint position columns");
    for (int j = 0; j < n; ++j) {
      const bool listed = col_q[j] >= 0;
      for (const auto& [cols, prefix, every] :
           {std::tuple{&col_qd, "qd_", some_qd}, std::tuple{&col_qdd, "qdd_", some_qdd},
            std::tuple{&col_qddd, "qddd_", false}, std::tuple{&col_tau, "tau_", false}}) {
        if (!listed && (*cols)[j] >= 0) {
          return InvalidInput(where + ": column '" + std::string(prefix) + model.DofName(j) +
                              "' has no position column '" + model.DofName(j) + "'");
        }
        if (every && listed && (*cols)[j] < 0) {
          return InvalidInput(where + ": joint '" + model.DofName(j) + "' needs a " + prefix + " column too (give " +
                              prefix + " columns for every joint or for none)");
        }
      }
    }
    const bool has_base = std::any_of(std::begin(col_base), std::end(col_base), [](int c) { return c >= 0; });
    for (int c = 0; c < 7 && has_base; ++c) {
      if (col_base[c] < 0) {
        return InvalidInput(where + ": column '" + kBaseColumns[c] + "' is missing (a base's pose needs all of " +
                            "base_x, base_y, base_z, base_qw, base_qx, base_qy, base_qz)");
      }
    }
    if (some_qdd && !some_qd) {
      return InvalidInput(where + ": accelerations without velocities (give qd_ columns too, or positions only)");
    }
    SampledTrajectory tr;
    tr.joint_names = model.DofNames();
    const int m = static_cast<int>(table->rows.size());
    if (m < 1) return InvalidInput(source + ": no samples");
    tr.has_velocities = some_qd;
    tr.has_accelerations = some_qdd;
    tr.q.resize(m, n);
    if (some_qd) tr.qd.setZero(m, n);
    if (some_qdd) tr.qdd.setZero(m, n);
    const bool has_jerk = std::any_of(col_qddd.begin(), col_qddd.end(), [](int c) { return c >= 0; });
    if (has_jerk) tr.qddd.setZero(m, n);
    if (has_base) tr.base.setZero(m, 7);
    for (int k = 0; k < m; ++k) {
      const CsvRow& row = table->rows[k];
      const double t = row.values[0];
      // A day at most: `check` samples torques at 1 kHz over the whole span.
      if (std::abs(t) > kMaxTrajectorySeconds) {
        return InvalidInput(source + ":" + std::to_string(row.line) + ": time " + Num(t) +
                            " s is out of range (|t| <= 86400 s)");
      }
      if (k > 0 && !(t > tr.t.back())) {
        return InvalidInput(source + ":" + std::to_string(row.line) + ": time must increase (t = " + Num(t) +
                            " after " + Num(tr.t.back()) + ")");
      }
      tr.t.push_back(t);
      for (int j = 0; j < n; ++j) {
        tr.q(k, j) = col_q[j] >= 0 ? row.values[col_q[j]] : hold[j];
        if (col_qd[j] >= 0) tr.qd(k, j) = row.values[col_qd[j]];
        if (col_qdd[j] >= 0) tr.qdd(k, j) = row.values[col_qdd[j]];
        if (col_qddd[j] >= 0) tr.qddd(k, j) = row.values[col_qddd[j]];
      }
      for (int c = 0; c < 7 && has_base; ++c) tr.base(k, c) = row.values[col_base[c]];
    }
    return tr;
  });
}

Expected<SampledTrajectory> ReadTrajectoryCsv(const std::string& path, const RobotModel& model,
                                              const Eigen::VectorXd& hold) {
  auto text = ReadFile(path);
  if (!text.ok()) return text.status();
  return ParseTrajectoryCsv(*text, path, model, hold);
}

}  // namespace sketchmimic
