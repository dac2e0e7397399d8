// The sidebar's panels that open files and load robots: Robot (the robot
// menu, undo and redo, the joint sliders), Mimicked points (the points,
// their strokes' timing, importing a sketch or motion capture) and Files
// (exports, scenes, screenshots). They ask the editor for loads and files
// through EditorActions.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "core/text.hpp"
#include "panels/colors.hpp"
#include "panels/panels.hpp"

namespace sketchmimic::ui {

namespace fs = std::filesystem;

std::string ShippedDir(const char* sub) { return std::string(SKETCHMIMIC_SOURCE_DIR) + "/" + sub; }

void PanelRobot(const PanelContext& ctx, EditorActions& app) {
  if (!ctx.widgets.PanelHeader("Robot", true)) return;
  const Document& doc = ctx.state.doc();
  const std::string current = ctx.state.model() ? fs::path(doc.robot_path).stem().string() : "(none)";
  std::string hidden;
  if (ImGui::BeginCombo(ctx.widgets.FitCombo("robot", current.c_str(), hidden), current.c_str())) {
    for (const auto& path : app.robot_paths()) {
      const std::string name = fs::path(path).stem().string();
      if (ImGui::Selectable(name.c_str(), doc.robot_path == path)) app.LoadRobotInBackground(path);
    }
    if (ImGui::Selectable("Open URDF...")) {
      app.browser().Open("Open URDF", "robot", ShippedDir("robots"), {".urdf"}, false, "", [&app](const std::string& p) {
        app.LoadRobotInBackground(p);  // loads in the background; its errors come as a message
        return Status::Ok();
      });
    }
    if (!app.example_paths().empty()) {
      ImGui::Separator();
      ImGui::TextDisabled("examples (the paper's experiments)");
      for (const auto& path : app.example_paths()) {
        std::string name = fs::path(path).filename().string();
        name = "  " + name.substr(0, name.size() - 11);
        if (ImGui::Selectable(name.c_str())) app.LoadSceneInBackground(path);
      }
    }
    ImGui::EndCombo();
  }
  const std::string loading = app.Loading();
  if (!loading.empty()) ImGui::TextDisabled("%s ...", loading.c_str());
  const RobotModel* model = ctx.state.model();
  if (!model) return;
  ImGui::Text("%d joints, %.1f kg%s", model->nq(), model->TotalMass(),
              model->has_inertials() ? "" : " (no inertials: torques not limited)");
  ImGui::BeginDisabled(!ctx.state.CanUndo());
  if (ImGui::Button("Undo")) ctx.state.Undo();
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(!ctx.state.CanRedo());
  if (ImGui::Button("Redo")) ctx.state.Redo();
  ImGui::EndDisabled();
  ImGui::SameLine();
  if (ImGui::Button("Fit view")) app.FitView();
  ImGui::SameLine();
  if (ImGui::Button("Keys (F1)")) ctx.view.show_shortcuts = !ctx.view.show_shortcuts;
  if (ImGui::TreeNode("Joint sliders")) {
    ImGui::TextDisabled(ctx.state.view() ? "(the result's motion is shown; pause to pose)" : "pose the robot by hand");
    for (int i = 0; i < model->nq() && i < ctx.hand_pose.size(); ++i) {
      const DofLimits& l = model->limits()[i];
      float value = static_cast<float>(ctx.hand_pose[i]);
      const float lo = static_cast<float>(std::isfinite(l.lower) ? l.lower : -M_PI);
      const float hi = static_cast<float>(std::isfinite(l.upper) ? l.upper : M_PI);
      if (ImGui::SliderFloat(model->DofName(i).c_str(), &value, lo, hi, "%.3f")) ctx.hand_pose[i] = value;
    }
    if (ImGui::Button("Neutral pose")) ctx.hand_pose = model->NeutralConfiguration();
    ImGui::TreePop();
  }
}

void PanelPoints(const PanelContext& ctx, EditorActions& app) {
  if (!ctx.widgets.PanelHeader("Mimicked points", true)) return;
  ImGui::TextWrapped("Press on the robot and drag: the point you press follows the stroke you draw, at your speed.");
  const RobotModel& model = *ctx.state.model();
  Document& doc = ctx.state.edit();
  int remove = -1;
  bool edited = false;
  for (int i = 0; i < static_cast<int>(doc.points.size()); ++i) {
    MimicTarget& p = doc.points[i];
    ImGui::PushID(i);
    ImGui::ColorButton("##c", ImVec4(PointColor(i).x(), PointColor(i).y(), PointColor(i).z(), 1),
                       ImGuiColorEditFlags_NoTooltip, ImVec2(12, 12));
    ImGui::SameLine();
    const std::string label = model.links()[p.point.link].name + (p.drawn() ? "" : " (no stroke yet)");
    // The name takes what the two buttons leave of the row.
    const float buttons = ImGui::CalcTextSize("clear delete").x + 4 * ImGui::GetStyle().FramePadding.x +
                          2 * ImGui::GetStyle().ItemSpacing.x;
    const float name_w = std::max(60.0f, ImGui::GetContentRegionAvail().x - buttons);
    if (ImGui::Selectable(label.c_str(), doc.active_point == i, 0, ImVec2(name_w, 0))) {
      doc.active_point = i;
      edited = true;
    }
    ImGui::SameLine();
    if (ImGui::SmallButton("clear")) {
      doc.SetStroke(i, Sketch{});
      edited = true;
    }
    ImGui::SameLine();
    if (ImGui::SmallButton("delete")) remove = i;
    if (p.drawn()) {
      ImGui::TextDisabled("  %zu samples, %.2f m in %.2f s", p.stroke.size(), p.stroke.Length(), p.stroke.duration());
      const std::string reach = ctx.reach.Note(ctx.state.robot().model, p, /*brief=*/true);
      if (!reach.empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0.9f, 0.25f, 0.85f, 1.0f));  // the stroke's out-of-reach colour
        ImGui::TextWrapped("  %s", reach.c_str());
        ImGui::PopStyleColor();
      }
    }
    ImGui::SetNextItemWidth(140);
    edited |= ctx.widgets.EditSlider("weight", p.weight, 0.0f, 10.0f, "%.2f").committed;
    ImGui::PopID();
  }
  if (remove >= 0) {
    doc.ErasePoint(remove);
    doc.active_point = doc.points.empty() ? -1 : std::min(doc.active_point, static_cast<int>(doc.points.size()) - 1);
    edited = true;
  }
  ImGui::Checkbox("next press adds a point", &ctx.memory.add_point);
  int plane = static_cast<int>(doc.plane);
  const char* planes[] = {"facing the camera", "XY (horizontal)", "XZ", "YZ"};
  std::string hidden;
  if (ImGui::Combo(ctx.widgets.FitCombo("drawing plane", planes[plane], hidden), &plane, planes, 4)) {
    doc.plane = static_cast<DrawingPlane>(plane);
    edited = true;
  }
  // Strokes of different lengths share one timeline as chosen, never cut silently.
  if (doc.DrawnPoints() >= 2) {
    int align = static_cast<int>(doc.settings.align);
    const char* aligns[] = {"own timing, hold ends", "stretch to the longest", "trim to the overlap"};
    if (ImGui::Combo(ctx.widgets.FitCombo("strokes' timing", aligns[align], hidden), &align, aligns, 3)) {
      doc.settings.align = static_cast<StrokeAlignment>(align);
      edited = true;
    }
    ctx.widgets.Remember("strokes' timing");
    const std::string note = doc.AlignmentNote(&model);
    if (!note.empty()) ImGui::TextWrapped("%s", note.c_str());
  }
  if (edited) ctx.state.CommitEdit();
  PanelStrokeEditing(ctx);
  if (ctx.widgets.FlowButton("Import sketch CSV...", true)) {
    app.browser().Open("Import sketch", "sketch", ShippedDir("assets/sketches"), {".csv"}, false, "",
                       [&app, &state = ctx.state, &messages = ctx.messages](const std::string& path) {
                         if (state.doc().active_point < 0) {
                           // No point yet: attach the sketch to the robot's last link.
                           (void)app.AddPoint(state.model()->links().back().name, Eigen::Vector3d::Zero());
                         }
                         const Status s = app.ImportSketch(path);
                         if (!s.ok()) messages.Set(s.message(), true);
                         return s;
                       });
  }
  if (ctx.widgets.FlowButton("Import BVH...", false)) {
    app.browser().Open("Import motion capture", "bvh", ShippedDir("assets/mocap"), {".bvh"}, false, "",
                       [&app](const std::string& path) { return app.OpenBvh(path); });
  }
}

void BrowseTrajectoryExport(EditorActions& app, const std::string& f, double rate_hz) {
  const std::string ext = f == "ros" || f == "ros1" ? ".yaml" : "." + f;
  // Sampled and written off the UI thread (a long motion at a high rate
  // takes seconds); the browser stays open and busy until it is done.
  app.browser().OpenAsync(
      "Export trajectory (" + f + ")", "trajectory " + f, "", {ext}, true,
      std::string("trajectory") + (f == "ros1" ? "_ros1" : "") + ext,
      [&app, f, rate_hz](const std::string& p) { return app.StartExportTrajectory(p, f, rate_hz); },
      [&app](const std::string& p, const Status& s) {
        app.ReportExport(s, "wrote " + p);  // a refusal is about the result shown: a new one (or an edit) ends it
      });
}

void PanelExport(const PanelContext& ctx, EditorActions& app) {
  if (!ctx.widgets.PanelHeader("Files", false)) return;
  const std::string dir;  // no shipped files to export beside
  const auto report = [&app](const Status& s, const std::string& what) {
    app.ReportExport(s, what);  // a refusal is about the result shown: a new one (or an edit) ends it
    return s;
  };
  ImGui::BeginDisabled(!ctx.state.has_current_result());
  ImGui::InputFloat("sample rate (Hz)", &ctx.view.export_rate_hz, 50.0f, 250.0f, "%.0f");
  ctx.view.export_rate_hz = std::clamp(ctx.view.export_rate_hz, 1.0f, 100000.0f);
  // The loop range only (trajectories and videos): a section starts and ends
  // moving, which the file's header states.
  if (const ResultView* view = ctx.state.view(); view && ctx.playback.HasRange(view->result.trajectory.duration())) {
    const double d = view->result.trajectory.duration();
    ImGui::Checkbox(StrFormat("loop range only (%.2f-%.2f s)###range only", ctx.playback.RangeIn(d), ctx.playback.RangeOut(d)).c_str(),
                    &ctx.view.export_range_only);
    ctx.widgets.Remember("loop range only");
    if (ImGui::IsItemHovered()) {
      ImGui::SetTooltip("trajectories and videos cover the loop range only; a trajectory that starts moving says so");
    }
  }
  bool first = true;
  for (const char* format : {"csv", "json", "ros", "ros1"}) {
    if (ctx.widgets.FlowButton((std::string("Trajectory ") + format).c_str(), first)) {
      BrowseTrajectoryExport(app, format, ctx.view.export_rate_hz);
    }
    first = false;
  }
  if (ctx.widgets.FlowButton("Path JSON", false)) {
    app.browser().Open("Export path", "path", dir, {".json"}, true, "path.json",
                  [&app, report](const std::string& p) { return report(app.ExportPath(p), "wrote " + p); });
  }
  ImGui::EndDisabled();
  if (ctx.widgets.FlowButton("Save scene...", true)) {
    app.BrowseScene(/*save=*/true);
  }
  if (ctx.widgets.FlowButton("Open scene...", false)) {
    app.BrowseScene(/*save=*/false);
  }
  ImGui::BeginDisabled(!ctx.state.view());
  if (ctx.widgets.FlowButton("Video...", false)) {
    app.browser().Open("Video", "video", dir, {".mp4", ".gif"}, true, "sketchmimic.mp4", [&app, &ctx](const std::string& p) {
      return app.StartVideo(p, ctx.view.show_plots);
    });
  }
  ctx.widgets.Remember("video");
  ImGui::EndDisabled();
  if (ctx.widgets.FlowButton("Screenshot...", false)) {
    app.browser().Open("Screenshot", "screenshot", dir, {".png"}, true, "sketchmimic.png", [&app](const std::string& p) {
      app.RequestScreenshot(p);
      return Status::Ok();
    });
  }
}

}  // namespace sketchmimic::ui
