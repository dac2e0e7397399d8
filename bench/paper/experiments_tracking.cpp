// "Feasible means trackable": every example scene's stored result replayed
// in MuJoCo (`sketchmimic simulate`'s defaults), and the same motion at twice
// its speed. `--only-tracking` rewrites this section alone in an existing
// results.md (between its markers), from the scenes as they are.
#include <algorithm>
#include <filesystem>

#include "core/file_util.hpp"
#include "core/text.hpp"
#include "io/scene_replay.hpp"
#include "paper/paper.hpp"
#include "sim/reference.hpp"
#include "sim/simulate.hpp"

namespace sketchmimic::paper {

namespace fs = std::filesystem;

namespace {

constexpr const char* kBegin = "<!-- tracking: written by sketchmimic-paper -->\n";
constexpr const char* kEnd = "<!-- /tracking -->\n";

// "0.41 (joint_4)", "31.2 % (joint2)": the worst joint of a report.
std::string WorstError(const SimulateReport& r) {
  const auto it = std::max_element(r.joints.begin(), r.joints.end(),
                                   [](const JointTracking& a, const JointTracking& b) { return a.max_error < b.max_error; });
  return it == r.joints.end() ? "-" : StrFormat("%.2f (%s)", 1e3 * it->max_error, it->joint.c_str());
}
std::string WorstSaturation(const SimulateReport& r) {
  const auto it = std::max_element(r.joints.begin(), r.joints.end(), [](const JointTracking& a, const JointTracking& b) {
    return a.saturated_share < b.saturated_share;
  });
  if (it == r.joints.end() || it->saturated_share == 0.0) return "0";
  return StrFormat("%.1f %% (%s)", 100.0 * it->saturated_share, it->joint.c_str());
}
std::string Drift(const SimulateReport& r) {
  double worst = 0.0;
  for (const PointDrift& p : r.points) worst = std::max(worst, p.max_drift);
  return StrFormat("%.2f", 1e3 * worst);
}
std::string Contacts(const SimulateReport& r) {
  if (r.contacts.empty()) return StrFormat("none (%d pairs)", r.checked_pairs);
  return StrFormat("%d pairs, deepest %.1f mm", static_cast<int>(r.contacts.size()),
                   1e3 * std::max_element(r.contacts.begin(), r.contacts.end(), [](const SimContact& a, const SimContact& b) {
                           return a.max_depth < b.max_depth;
                         })->max_depth);
}

}  // namespace

Expected<std::string> TrackingMarkdown(const std::string& scenes_dir) {
  std::vector<std::string> scenes;
  for (const auto& e : fs::directory_iterator(scenes_dir)) {
    const std::string f = e.path().filename().string();
    if (f.size() > 11 && f.compare(f.size() - 11, 11, ".scene.json") == 0) scenes.push_back(e.path().string());
  }
  std::sort(scenes.begin(), scenes.end());
  Table t{{"example", "t_f (s)", "max joint error (mrad)", "RMS error, worst joint (mrad)", "saturated",
           "point drift (mm)", "contacts", "after the 0.5 s hold (mrad)", "verdict",
           "at 0.5× the duration: max error (mrad), saturated", "verdict at 0.5×"},
          {}};
  for (const std::string& path : scenes) {
    auto replay = LoadSceneReplay(path);
    if (!replay.ok()) continue;  // a scene shipped without a result has nothing certified
    const CollisionWorld none;
    const CollisionWorld& world = replay->world ? *replay->world : none;
    const std::vector<SimulatedPoint> points = replay->SimulatedPoints();
    auto sim = SimulateTrajectory(*replay->model, world, replay->planned, points, SimulateOptions{});
    if (!sim.ok()) return Status(sim.status().code(), path + ": " + sim.status().message());
    auto fast = SimulateTrajectory(*replay->model, world, SpeedUp(replay->planned, 2.0), points, SimulateOptions{});
    if (!fast.ok()) return Status(fast.status().code(), path + " at 2x: " + fast.status().message());
    double rms = 0.0, settle = 0.0;
    for (const JointTracking& j : sim->joints) {
      rms = std::max(rms, j.rms_error);
      settle = std::max(settle, j.settle_error);
    }
    std::string name = fs::path(path).filename().string();
    name = name.substr(0, name.size() - 11);
    t.rows.push_back({name, StrFormat("%.3f", sim->duration), WorstError(*sim), StrFormat("%.2f", 1e3 * rms),
                      WorstSaturation(*sim), Drift(*sim), Contacts(*sim), StrFormat("%.3f", 1e3 * settle),
                      sim->tracked ? "tracked" : "**NOT tracked**: " + sim->first_failure,
                      WorstError(*fast) + ", " + WorstSaturation(*fast),
                      fast->tracked ? "**tracked**" : "rejected: " + fast->first_failure});
  }
  return std::string(kBegin) +
         "## Feasible means trackable: the examples in MuJoCo\n\n"
         "Each example scene's stored result, replayed by `sketchmimic simulate --scene` (docs/cli.md): MuJoCo "
         "2.2.2 at 1 kHz, a model built from ours (same bodies, inertias and hulls, contacts in exactly the checked "
         "pairs), our inverse dynamics as feedforward plus PD at 40 rad/s, critically damped, times each joint's "
         "effective inertia, the motors clipped at their effort limits; then the last pose held 0.5 s. Thresholds: "
         "0.02 rad per joint, 10 mm per mimicked point, 5 mrad after the hold, no contact deeper than 1 mm. The "
         "last two columns replay the same motion at twice its speed (4× the accelerations), which no certified "
         "motion near its limits can follow. A standing scene (`g1_golf_standing`: the G1 on its feet, its "
         "balance held by stage 2) is replayed on a free base with its soles on the floor, at 0.5 ms steps and "
         "with a 1 s hold; how it stands, and how the same swing without the balance rows falls, is in "
         "[standing.md](standing.md).\n\n" +
         t.Markdown() + "\n" + kEnd;
}

Status Paper::TrackingSection() {
  auto md = TrackingMarkdown(a_.scenes_dir.empty() ? Root("assets/scenes") : a_.scenes_dir);
  if (!md.ok()) return md.status();
  Emit(*md);
  return Status::Ok();
}

int Paper::RunTrackingOnly() {
  const std::string results = (fs::path(a_.out_dir.empty() ? Root("docs") : a_.out_dir) / "results.md").string();
  auto text = ReadFile(results);
  if (!text.ok()) return ReportError(text.status());
  auto md = TrackingMarkdown(a_.scenes_dir.empty() ? Root("assets/scenes") : a_.scenes_dir);
  if (!md.ok()) return ReportError(md.status());
  std::string page = *text;
  const size_t begin = page.find(kBegin), end = page.find(kEnd);
  if (begin != std::string::npos && end != std::string::npos && end > begin) {
    page.replace(begin, end + std::string(kEnd).size() - begin, *md);
  } else {
    // Before the closing line ("---\nN trajectories checked ...").
    const size_t footer = page.rfind("\n---\n");
    page.insert(footer == std::string::npos ? page.size() : footer + 1, *md + "\n");
  }
  const Status s = WriteFileAtomic(results, page);
  if (!s.ok()) return ReportError(s);
  std::cout << *md;
  return kExitOk;
}

}  // namespace sketchmimic::paper
