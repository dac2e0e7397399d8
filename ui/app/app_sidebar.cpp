// The sidebar: its frame (a draggable edge, panels kept inside it) and the
// panels that open files and load robots (Robot, Mimicked points, Files);
// the other panels are free functions (panels/panels.hpp).
#include <imgui.h>
#include <imgui_internal.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>

#include "app/app.hpp"
#include "core/text.hpp"
#include "panels/colors.hpp"
#include "panels/panels.hpp"
#include "robot/kinematics.hpp"

namespace sketchmimic::ui {

namespace fs = std::filesystem;

namespace {

std::string SourceDir(const char* sub) { return std::string(SKETCHMIMIC_SOURCE_DIR) + "/" + sub; }

}  // namespace

void App::PanelSidebar() {
  // The sidebar's right edge can be dragged (its width is kept while the
  // window is resized); labels get a share of it, at least 130 px.
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(vp->Pos);
  ImGui::SetNextWindowSize(ImVec2(static_cast<float>(sidebar_width_), vp->Size.y));
  ImGui::SetNextWindowSizeConstraints(ImVec2(240.0f, vp->Size.y), ImVec2(std::max(240.0f, 0.5f * vp->Size.x), vp->Size.y));
  // The scrollbar is always there: the panels' width (and so their wrapping)
  // does not change when a result makes them taller than the window.
  ImGui::Begin("sketchmimic", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_AlwaysVerticalScrollbar);
  const int width = static_cast<int>(ImGui::GetWindowWidth());
  if (width != sidebar_width_) {
    sidebar_width_ = width;
    sidebar_chosen_ = true;
  }
  ImGui::PushItemWidth(-std::max(130.0f, 0.38f * sidebar_width_));
  // A panel whose widgets reach past the sidebar's edge is cut off there.
  widgets_.BeginSidebar();
  const float right = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
  const PanelContext ctx = Context();
  const auto panel = [&](const char* name, const std::function<void()>& draw) {
    ImGuiWindow* window = ImGui::GetCurrentWindow();
    const float before = window->DC.CursorMaxPos.x;
    window->DC.CursorMaxPos.x = window->DC.CursorStartPos.x;
    draw();
    if (window->DC.CursorMaxPos.x > right + 0.5f) {
      widgets_.clipped().push_back(StrFormat("the %s panel runs %.0f px past the sidebar's edge", name,
                                   window->DC.CursorMaxPos.x - right));
    }
    window->DC.CursorMaxPos.x = std::max(before, window->DC.CursorMaxPos.x);
  };
  panel("Robot", [&] { PanelRobot(); });
  if (state_.model()) {
    panel("Mimicked points", [&] { PanelPoints(); });
    panel("Optimizer", [&] { PanelSolver(ctx); });
    panel("Collisions", [&] { PanelCollision(ctx); });
    panel("Playback", [&] { PanelPlayback(ctx); });
    panel("Result", [&] { PanelMetrics(ctx); });
    panel("View", [&] { PanelView(ctx); });
    panel("Files", [&] { PanelExport(); });
  }
  widgets_.EndSidebar();
  ImGui::PopItemWidth();
  ImGui::End();
  PanelPlots(ctx, static_cast<float>(plots_height_));
  if (state_.model()) {
    mocap_.Draw(state_, [this] { return PointWorld(state_.doc().active_point); },
                [this](const std::string& m) { SetMessage(m, true); });
  }
}

void App::PanelRobot() {
  if (!widgets_.PanelHeader("Robot", true)) return;
  const Document& doc = state_.doc();
  const std::string current = state_.model() ? fs::path(doc.robot_path).stem().string() : "(none)";
  std::string hidden;
  if (ImGui::BeginCombo(widgets_.FitCombo("robot", current.c_str(), hidden), current.c_str())) {
    for (const auto& path : robot_paths_) {
      const std::string name = fs::path(path).stem().string();
      if (ImGui::Selectable(name.c_str(), doc.robot_path == path)) StartLoad(library_.LoadRobot(path, ""));
    }
    if (ImGui::Selectable("Open URDF...")) {
      browser_.Open("Open URDF", "robot", SourceDir("robots"), {".urdf"}, false, "", [this](const std::string& p) {
        StartLoad(library_.LoadRobot(p, ""));  // loads in the background; its errors come as a message
        return Status::Ok();
      });
    }
    if (!example_paths_.empty()) {
      ImGui::Separator();
      ImGui::TextDisabled("examples (the paper's experiments)");
      for (const auto& path : example_paths_) {
        std::string name = fs::path(path).filename().string();
        name = "  " + name.substr(0, name.size() - 11);
        if (ImGui::Selectable(name.c_str())) StartLoad(library_.LoadScene(path));
      }
    }
    ImGui::EndCombo();
  }
  const std::string loading = library_.Busy();
  if (!loading.empty()) ImGui::TextDisabled("%s ...", loading.c_str());
  const RobotModel* model = state_.model();
  if (!model) return;
  ImGui::Text("%d joints, %.1f kg%s", model->nq(), model->TotalMass(),
              model->has_inertials() ? "" : " (no inertials: torques not limited)");
  ImGui::BeginDisabled(!state_.CanUndo());
  if (ImGui::Button("Undo")) state_.Undo();
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(!state_.CanRedo());
  if (ImGui::Button("Redo")) state_.Redo();
  ImGui::EndDisabled();
  ImGui::SameLine();
  if (ImGui::Button("Fit view")) FitView();
  ImGui::SameLine();
  if (ImGui::Button("Keys (F1)")) view_.show_shortcuts = !view_.show_shortcuts;
  if (ImGui::TreeNode("Joint sliders")) {
    ImGui::TextDisabled(state_.view() ? "(the result's motion is shown; pause to pose)" : "pose the robot by hand");
    for (int i = 0; i < model->nq() && i < q_.size(); ++i) {
      const DofLimits& l = model->limits()[i];
      float value = static_cast<float>(q_[i]);
      const float lo = static_cast<float>(std::isfinite(l.lower) ? l.lower : -M_PI);
      const float hi = static_cast<float>(std::isfinite(l.upper) ? l.upper : M_PI);
      if (ImGui::SliderFloat(model->DofName(i).c_str(), &value, lo, hi, "%.3f")) q_[i] = value;
    }
    if (ImGui::Button("Neutral pose")) q_ = model->NeutralConfiguration();
    ImGui::TreePop();
  }
}

void App::PanelPoints() {
  if (!widgets_.PanelHeader("Mimicked points", true)) return;
  ImGui::TextWrapped("Press on the robot and drag: the point you press follows the stroke you draw, at your speed.");
  const RobotModel& model = *state_.model();
  Document& doc = state_.edit();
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
      p.stroke = Sketch{};
      edited = true;
    }
    ImGui::SameLine();
    if (ImGui::SmallButton("delete")) remove = i;
    if (p.drawn()) {
      ImGui::TextDisabled("  %zu samples, %.2f m in %.2f s", p.stroke.size(), p.stroke.Length(), p.stroke.duration());
      const std::string reach = reach_.Note(state_.robot().model, p, /*brief=*/true);
      if (!reach.empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0.9f, 0.25f, 0.85f, 1.0f));  // the stroke's out-of-reach colour
        ImGui::TextWrapped("  %s", reach.c_str());
        ImGui::PopStyleColor();
      }
    }
    ImGui::SetNextItemWidth(140);
    edited |= widgets_.EditSlider("weight", p.weight, 0.0f, 10.0f, "%.2f").committed;
    ImGui::PopID();
  }
  if (remove >= 0) {
    doc.points.erase(doc.points.begin() + remove);
    doc.active_point = doc.points.empty() ? -1 : std::min(doc.active_point, static_cast<int>(doc.points.size()) - 1);
    edited = true;
  }
  ImGui::Checkbox("next press adds a point", &add_point_mode_);
  int plane = static_cast<int>(doc.plane);
  const char* planes[] = {"facing the camera", "XY (horizontal)", "XZ", "YZ"};
  std::string hidden;
  if (ImGui::Combo(widgets_.FitCombo("drawing plane", planes[plane], hidden), &plane, planes, 4)) {
    doc.plane = static_cast<DrawingPlane>(plane);
    edited = true;
  }
  // Strokes of different lengths share one timeline as chosen, never cut silently.
  if (doc.DrawnPoints() >= 2) {
    int align = static_cast<int>(doc.settings.align);
    const char* aligns[] = {"own timing, hold ends", "stretch to the longest", "trim to the overlap"};
    if (ImGui::Combo(widgets_.FitCombo("strokes' timing", aligns[align], hidden), &align, aligns, 3)) {
      doc.settings.align = static_cast<StrokeAlignment>(align);
      edited = true;
    }
    widgets_.Remember("strokes' timing");
    const std::string note = doc.AlignmentNote(&model);
    if (!note.empty()) ImGui::TextWrapped("%s", note.c_str());
  }
  if (edited) state_.CommitEdit();
  PanelStrokeEditing(Context());
  if (widgets_.FlowButton("Import sketch CSV...", true)) {
    browser_.Open("Import sketch", "sketch", SourceDir("assets/sketches"), {".csv"}, false, "",
                  [this](const std::string& path) {
                    if (state_.doc().active_point < 0) {
                      // No point yet: attach the sketch to the robot's last link.
                      (void)AddPoint(state_.model()->links().back().name, Eigen::Vector3d::Zero());
                    }
                    const Status s = ImportSketch(path);
                    if (!s.ok()) SetMessage(s.message(), true);
                    return s;
                  });
  }
  if (widgets_.FlowButton("Import BVH...", false)) {
    browser_.Open("Import motion capture", "bvh", SourceDir("assets/mocap"), {".bvh"}, false, "",
                  [this](const std::string& path) {
                    return OpenBvh(path);
                  });
  }
}

void App::BrowseScene(bool save) {
  if (save) {
    browser_.Open("Save scene", "scene", SourceDir("assets/scenes"), {".scene.json"}, true, "sketch.scene.json",
                  [this](const std::string& p) {
                    const Status s = SaveScene(p);
                    SetMessage(s.ok() ? "saved " + p : s.message(), !s.ok());
                    return s;
                  });
    return;
  }
  browser_.Open("Open scene", "scene", SourceDir("assets/scenes"), {".scene.json"}, false, "",
                [this](const std::string& p) {
                  StartLoad(library_.LoadScene(p));  // loads in the background; its errors come as a message
                  return Status::Ok();
                });
}

void App::PanelExport() {
  if (!widgets_.PanelHeader("Files", false)) return;
  const std::string dir;  // no shipped files to export beside
  const auto report = [this](const Status& s, const std::string& what) {
    ReportExport(s, what);  // a refusal is about the result shown: a new one (or an edit) ends it
    return s;
  };
  ImGui::BeginDisabled(!has_current_result());
  ImGui::InputFloat("sample rate (Hz)", &view_.export_rate_hz, 50.0f, 250.0f, "%.0f");
  view_.export_rate_hz = std::clamp(view_.export_rate_hz, 1.0f, 100000.0f);
  bool first = true;
  for (const char* format : {"csv", "json", "ros", "ros1"}) {
    if (widgets_.FlowButton((std::string("Trajectory ") + format).c_str(), first)) {
      const std::string f = format;
      const double rate = view_.export_rate_hz;
      const std::string ext = f == "ros" || f == "ros1" ? ".yaml" : "." + f;
      browser_.Open("Export trajectory (" + f + ")", "trajectory " + f, dir, {ext}, true,
                    std::string("trajectory") + (f == "ros1" ? "_ros1" : "") + ext,
                    [this, f, rate, report](const std::string& p) { return report(ExportTrajectory(p, f, rate), "wrote " + p); });
    }
    first = false;
  }
  if (widgets_.FlowButton("Path JSON", false)) {
    browser_.Open("Export path", "path", dir, {".json"}, true, "path.json",
                  [this, report](const std::string& p) { return report(ExportPath(p), "wrote " + p); });
  }
  ImGui::EndDisabled();
  if (widgets_.FlowButton("Save scene...", true)) {
    BrowseScene(/*save=*/true);
  }
  if (widgets_.FlowButton("Open scene...", false)) {
    BrowseScene(/*save=*/false);
  }
  if (widgets_.FlowButton("Screenshot...", false)) {
    browser_.Open("Screenshot", "screenshot", dir, {".png"}, true, "sketchmimic.png", [this](const std::string& p) {
      RequestScreenshot(p);
      return Status::Ok();
    });
  }
}

}  // namespace sketchmimic::ui
