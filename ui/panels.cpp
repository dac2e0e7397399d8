// The editor's panels: one function per panel, editing the document in place.
#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>

#include "app.hpp"
#include "colors.hpp"
#include "plots.hpp"
#include "robot/kinematics.hpp"
#include "timing/feasibility.hpp"

namespace sketchmimic::ui {

namespace fs = std::filesystem;

namespace {

ImU32 ToU32(const Eigen::Vector4f& c) { return ImGui::ColorConvertFloat4ToU32(ImVec4(c.x(), c.y(), c.z(), c.w())); }

std::string SourceDir(const char* sub) { return std::string(SKETCHMIMIC_SOURCE_DIR) + "/" + sub; }

}  // namespace

// [SECTION] Sidebar

void App::PanelSidebar() {
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(vp->Pos);
  ImGui::SetNextWindowSize(ImVec2(static_cast<float>(sidebar_width_), vp->Size.y));
  ImGui::Begin("sketchmimic", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
  ImGui::PushItemWidth(-120);
  PanelRobot();
  PanelPoints();
  PanelSolver();
  PanelPlayback();
  PanelMetrics();
  if (ImGui::CollapsingHeader("View")) {
    ImGui::Checkbox("plots", &show_plots_);
  }
  PanelExport();
  ImGui::PopItemWidth();
  ImGui::End();
  PanelPlots();
  if (mocap_) PopupMocapImport();
}

void App::PanelRobot() {
  if (!ImGui::CollapsingHeader("Robot", ImGuiTreeNodeFlags_DefaultOpen)) return;
  const std::string current = model_ ? fs::path(doc_.robot_path).stem().string() : "(none)";
  if (ImGui::BeginCombo("robot", current.c_str())) {
    for (const auto& path : robot_paths_) {
      const std::string name = fs::path(path).stem().string();
      if (ImGui::Selectable(name.c_str(), doc_.robot_path == path)) OpenRobot(path);
    }
    if (ImGui::Selectable("Open URDF...")) {
      browser_.Open("Open URDF", SourceDir("robots"), {".urdf"}, false, "", [this](const std::string& p) { OpenRobot(p); });
    }
    if (!example_paths_.empty()) {
      ImGui::Separator();
      ImGui::TextDisabled("examples (the paper's experiments)");
      for (const auto& path : example_paths_) {
        std::string name = fs::path(path).filename().string();
        name = "  " + name.substr(0, name.size() - 11);
        if (ImGui::Selectable(name.c_str())) OpenScene(path);
      }
    }
    ImGui::EndCombo();
  }
  if (!model_) return;
  ImGui::Text("%d joints, %.1f kg%s", model_->nq(), model_->TotalMass(),
              model_->has_inertials ? "" : " (no inertials: torques not limited)");
  ImGui::BeginDisabled(!undo_.CanUndo());
  if (ImGui::Button("Undo")) Undo();
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(!undo_.CanRedo());
  if (ImGui::Button("Redo")) Redo();
  ImGui::EndDisabled();
  ImGui::SameLine();
  if (ImGui::Button("Fit view")) FitView();
  if (ImGui::TreeNode("Joint sliders")) {
    ImGui::TextDisabled(view_ ? "(the result's motion is shown; pause to pose)" : "pose the robot by hand");
    for (int i = 0; i < model_->nq(); ++i) {
      const DofLimits& l = model_->limits[i];
      float value = static_cast<float>(q_[i]);
      const float lo = static_cast<float>(std::isfinite(l.lower) ? l.lower : -M_PI);
      const float hi = static_cast<float>(std::isfinite(l.upper) ? l.upper : M_PI);
      if (ImGui::SliderFloat(model_->DofName(i).c_str(), &value, lo, hi, "%.3f")) q_[i] = value;
    }
    if (ImGui::Button("Neutral pose")) q_ = model_->NeutralConfiguration();
    ImGui::TreePop();
  }
}

void App::PanelPoints() {
  if (!ImGui::CollapsingHeader("Mimicked points", ImGuiTreeNodeFlags_DefaultOpen)) return;
  ImGui::TextWrapped("Press on the robot and drag: the point you press follows the stroke you draw, at your speed.");
  int remove = -1;
  bool edited = false;
  for (int i = 0; i < static_cast<int>(doc_.points.size()); ++i) {
    MimicPoint& p = doc_.points[i];
    ImGui::PushID(i);
    ImGui::ColorButton("##c", ImVec4(PointColor(i).x(), PointColor(i).y(), PointColor(i).z(), 1),
                       ImGuiColorEditFlags_NoTooltip, ImVec2(12, 12));
    ImGui::SameLine();
    const std::string label = model_->links[p.link].name + (p.stroke.size() >= 2 ? "" : " (no stroke yet)");
    if (ImGui::Selectable(label.c_str(), doc_.active_point == i, 0, ImVec2(150, 0))) {
      doc_.active_point = i;
      edited = true;
    }
    ImGui::SameLine();
    if (ImGui::SmallButton("clear")) {
      p.stroke = Sketch{};
      edited = true;
    }
    ImGui::SameLine();
    if (ImGui::SmallButton("delete")) remove = i;
    if (p.stroke.size() >= 2) {
      ImGui::TextDisabled("  %zu samples, %.2f m in %.2f s", p.stroke.size(), p.stroke.Length(), p.stroke.duration());
    }
    float weight = static_cast<float>(p.weight);
    ImGui::SetNextItemWidth(140);
    if (ImGui::SliderFloat("weight", &weight, 0.0f, 10.0f, "%.2f")) p.weight = weight;
    if (ImGui::IsItemDeactivatedAfterEdit()) edited = true;
    ImGui::PopID();
  }
  if (remove >= 0) {
    doc_.points.erase(doc_.points.begin() + remove);
    doc_.active_point = doc_.points.empty() ? -1 : std::min(doc_.active_point, static_cast<int>(doc_.points.size()) - 1);
    edited = true;
  }
  if (ImGui::Checkbox("next press adds a point", &add_point_mode_)) {
  }
  int plane = static_cast<int>(doc_.plane);
  const char* planes[] = {"facing the camera", "XY (horizontal)", "XZ", "YZ"};
  if (ImGui::Combo("drawing plane", &plane, planes, 4)) {
    doc_.plane = static_cast<DrawingPlane>(plane);
    edited = true;
  }
  if (ImGui::Button("Import sketch CSV...")) {
    browser_.Open("Import sketch", SourceDir("assets/sketches"), {".csv"}, false, "", [this](const std::string& path) {
      if (doc_.active_point < 0) {
        // No point yet: attach the sketch to the robot's last link.
        (void)AddPoint(model_->links.back().name, Eigen::Vector3d::Zero());
      }
      const Status s = ImportSketch(path);
      if (!s.ok()) SetMessage(s.message(), true);
    });
  }
  ImGui::SameLine();
  if (ImGui::Button("Import BVH...")) {
    browser_.Open("Import motion capture", SourceDir("assets/mocap"), {".bvh"}, false, "",
                  [this](const std::string& path) { OpenBvh(path); });
  }
  if (edited) CommitEdit();
}

void App::PopupRestore() {
  if (!restore_offer_) return;
  if (restore_popup_) {
    ImGui::OpenPopup("Restore the last session?");
    restore_popup_ = false;
  }
  if (!ImGui::BeginPopupModal("Restore the last session?", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  std::error_code ec;
  const auto when = fs::last_write_time(*restore_offer_, ec);
  ImGui::TextUnformatted("sketchmimic did not close normally last time.");
  if (!ec) {
    const auto age = std::chrono::duration_cast<std::chrono::minutes>(fs::file_time_type::clock::now() - when).count();
    ImGui::Text("Its scene was autosaved %lld minute%s ago.", static_cast<long long>(age), age == 1 ? "" : "s");
  }
  ImGui::TextDisabled("%s", restore_offer_->c_str());
  if (ImGui::Button("Restore")) {
    ImGui::CloseCurrentPopup();
    RestoreAutosave();
  }
  ImGui::SameLine();
  if (ImGui::Button("Discard")) {
    ImGui::CloseCurrentPopup();
    DiscardAutosave();
  }
  ImGui::EndPopup();
}

bool App::OpenBvh(const std::string& path) {
  auto motion = ReadBvh(path);
  if (!motion.ok()) {
    SetMessage(motion.status().message(), true);
    return false;
  }
  if (path != mocap_path_) mocap_placed_ = false;
  mocap_ = std::make_unique<BvhMotion>(std::move(motion).value());
  mocap_path_ = path;
  mocap_joint_ = std::clamp(mocap_joint_, 0, static_cast<int>(mocap_->joints.size()) - 1);
  mocap_popup_ = true;
  return true;
}

void App::PopupMocapImport() {
  if (mocap_popup_) {
    ImGui::OpenPopup("Map motion capture");
    mocap_popup_ = false;
  }
  if (!ImGui::BeginPopupModal("Map motion capture", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  ImGui::Text("%s: %d frames at %.0f Hz", fs::path(mocap_path_).filename().string().c_str(), mocap_->num_frames(),
              1.0 / mocap_->frame_time);
  const std::string target = doc_.active_point >= 0 ? model_->links[doc_.points[doc_.active_point].link].name
                                                    : std::string("(pick a point on the robot first)");
  ImGui::Text("onto the active point: %s", target.c_str());
  if (ImGui::BeginCombo("BVH joint", mocap_->joints[mocap_joint_].name.c_str())) {
    for (int j = 0; j < static_cast<int>(mocap_->joints.size()); ++j) {
      if (ImGui::Selectable(mocap_->joints[j].name.c_str(), j == mocap_joint_)) mocap_joint_ = j;
    }
    ImGui::EndCombo();
  }
  ImGui::SliderInt("first frame", &mocap_first_frame_, 0, mocap_->num_frames() - 2);
  float scale = static_cast<float>(mocap_placement_.scale);
  if (ImGui::InputFloat("metres per unit", &scale, 0.001f, 0.01f, "%.4f") && scale > 0) mocap_placement_.scale = scale;
  ImGui::TextDisabled(mocap_placed_ ? "placed like the previous import from this file"
                                    : "Y-up to Z-up; the joint's first position is put at the point");
  ImGui::BeginDisabled(doc_.active_point < 0);
  if (ImGui::Button("Import")) {
    if (!mocap_placed_) {
      // Place the motion so this joint starts where the robot point is now.
      RobotData data(*model_);
      (void)ForwardKinematics(*model_, data, DisplayedConfiguration());
      Eigen::Vector3d at;
      PointWorld(doc_.active_point, data, at);
      const Eigen::Vector3d start = mocap_->Positions(mocap_first_frame_)[mocap_joint_];
      mocap_placement_.translation = at - mocap_placement_.scale * (mocap_placement_.rotation * start);
      mocap_placed_ = true;
    }
    auto sketch = BvhJointSketch(*mocap_, mocap_->joints[mocap_joint_].name, mocap_placement_, mocap_first_frame_);
    if (sketch.ok()) {
      doc_.points[doc_.active_point].stroke = *sketch;
      CommitEdit();
    } else {
      SetMessage(sketch.status().message(), true);
    }
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndDisabled();
  ImGui::SameLine();
  if (ImGui::Button("Close")) ImGui::CloseCurrentPopup();
  ImGui::EndPopup();
}

void App::PanelSolver() {
  if (!ImGui::CollapsingHeader("Optimizer", ImGuiTreeNodeFlags_DefaultOpen)) return;
  bool changed = false;
  float alpha = static_cast<float>(doc_.alpha), beta = static_cast<float>(doc_.beta), gamma = static_cast<float>(doc_.gamma);
  ImGui::SliderFloat("alpha (smooth)", &alpha, 1e-12f, 1e-3f, "%.1e", ImGuiSliderFlags_Logarithmic);
  changed |= ImGui::IsItemDeactivatedAfterEdit();
  ImGui::SliderFloat("beta (timing)", &beta, 0.0f, 1000.0f, "%.3g", ImGuiSliderFlags_Logarithmic);
  changed |= ImGui::IsItemDeactivatedAfterEdit();
  ImGui::SliderFloat("gamma (time)", &gamma, 0.0f, 10.0f, "%.3g", ImGuiSliderFlags_Logarithmic);
  changed |= ImGui::IsItemDeactivatedAfterEdit();
  int cps = doc_.control_points;
  ImGui::SliderInt("control points", &cps, 4, 128);
  changed |= ImGui::IsItemDeactivatedAfterEdit();
  doc_.alpha = alpha;
  doc_.beta = beta;
  doc_.gamma = gamma;
  doc_.control_points = cps;
  if (doc_.beta == 0.0 && doc_.gamma == 0.0) doc_.gamma = 0.01;
  if (changed) CommitEdit();
  const SolveProgress& pr = worker_.progress();
  if (solving()) {
    const char* stages[] = {"initial path", "stage 1: path", "stage 2: timing", "checking"};
    const int stage = std::clamp(pr.stage.load(), 0, 3);
    ImGui::ProgressBar(static_cast<float>(stage + 1) / 4.0f, ImVec2(-70, 0), stages[stage]);
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) CancelSolve();
    ImGui::TextDisabled("iteration %d, objective %.4g, infeasibility %.2g", pr.iteration.load(), pr.objective.load(),
                        pr.infeasibility.load());
  } else {
    if (ImGui::Button("Solve again")) {
      ++revision_;
      result_stale_ = view_ != nullptr;
      RequestSolve();
    }
    if (!solve_error_.empty()) {
      ImGui::SameLine();
      ImGui::TextColored(ImVec4(1, 0.5f, 0.4f, 1), "last solve failed");
    }
  }
}

void App::PanelPlayback() {
  if (!ImGui::CollapsingHeader("Playback", ImGuiTreeNodeFlags_DefaultOpen) || !view_) return;
  const double duration = view_->result.trajectory.duration();
  if (ImGui::Button(playing_ ? "Pause" : "Play")) playing_ = !playing_;
  ImGui::SameLine();
  ImGui::Checkbox("loop", &loop_);
  ImGui::SameLine();
  const float speeds[] = {0.25f, 0.5f, 1.0f, 2.0f, 4.0f};
  const char* labels[] = {"x0.25", "x0.5", "x1", "x2", "x4"};
  int current = 2;
  for (int i = 0; i < 5; ++i) current = play_speed_ == speeds[i] ? i : current;
  ImGui::SetNextItemWidth(70);
  if (ImGui::Combo("##speed", &current, labels, 5)) play_speed_ = speeds[current];
  float t = static_cast<float>(std::min(play_time_, duration));
  if (ImGui::SliderFloat("time (s)", &t, 0.0f, static_cast<float>(duration), "%.2f")) {
    play_time_ = t;
    playing_ = false;
  }
}

void App::PanelMetrics() {
  if (!ImGui::CollapsingHeader("Result", ImGuiTreeNodeFlags_DefaultOpen)) return;
  if (!view_) {
    ImGui::TextDisabled(doc_.DrawnPoints() ? "solving..." : "no stroke yet");
    return;
  }
  const SolveMetrics& m = view_->result.metrics;
  if (result_stale_) ImGui::TextColored(ImVec4(1, 0.8f, 0.3f, 1), "out of date: re-solving for your last edit");
  if (ImGui::BeginTable("metrics", 2, ImGuiTableFlags_SizingStretchProp)) {
    const auto row = [](const char* name, const char* fmt, double v, const char* unit) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(name);
      ImGui::TableNextColumn();
      ImGui::Text(fmt, v, unit);
    };
    row("geometric RMS", "%.4g %s", std::sqrt(m.geometric_mse), "m");
    row("temporal MSE", "%.4g %s", m.temporal_mse, "s^2");
    row("duration", "%.3f %s", m.duration, "s");
    row("sketch duration", "%.3f %s", m.sketch_duration, "s");
    row("max velocity", "%.3f %s", m.ratios.velocity, "of limit");
    row("max acceleration", "%.3f %s", m.ratios.acceleration, "of limit");
    if (m.torque_checked) row("max torque", "%.3f %s", m.ratios.torque, "of limit");
    if (m.total_ms > 0.0) {
      row("solve time", "%.1f %s", m.total_ms, "ms");
    } else {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted("solve time");
      ImGui::TableNextColumn();
      ImGui::TextDisabled("(restored from the scene)");
    }
    ImGui::EndTable();
  }
  ImGui::TextColored(m.feasible ? ImVec4(0.5f, 0.9f, 0.5f, 1) : ImVec4(1, 0.4f, 0.4f, 1),
                     m.feasible ? "feasible at 1 kHz" : "NOT feasible at 1 kHz");
  for (const std::string& w : m.warnings) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.8f, 0.3f, 1));
    ImGui::TextWrapped("%s", w.c_str());
    ImGui::PopStyleColor();
  }
}

void App::PanelPlots() {
  if (!show_plots_ || !view_) return;
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  const float h = static_cast<float>(plots_height_);
  ImGui::SetNextWindowPos(ImVec2(vp->Pos.x + viewport_x_, vp->Pos.y + vp->Size.y - h));
  ImGui::SetNextWindowSize(ImVec2(static_cast<float>(viewport_width_), h));
  ImGui::Begin("Plots", &show_plots_, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                                          ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoScrollbar);
  const float plot_h = h - 62;
  const float col = (ImGui::GetContentRegionAvail().x - 24) / 4.0f;
  // Tip speed along the normalized path, desired vs executed (paper Fig. 6).
  ImGui::BeginGroup();
  if (!view_->s.empty()) {
    // At the sketch's tempo (executed speeds times t_f / T_f) the relative
    // timing the optimizer mimics is compared directly.
    std::vector<float> executed = view_->speed_executed;
    const SolveMetrics& m = view_->result.metrics;
    if (speed_at_sketch_tempo_ && m.sketch_duration > 0) {
      for (float& v : executed) v *= static_cast<float>(m.duration / m.sketch_duration);
    }
    DrawPlot("speed",
             {PlotSeries{"sketch", view_->s, view_->speed_desired, IM_COL32(230, 230, 230, 255)},
              PlotSeries{speed_at_sketch_tempo_ ? "robot, sketch tempo" : "robot", view_->s, executed,
                         IM_COL32(80, 170, 255, 255)}},
             ImVec2(col, plot_h), "s", "tip speed (m/s)");
  }
  ImGui::EndGroup();
  // One joint at a time: position, velocity and torque against time, limits dashed.
  joint_plot_ = std::clamp(joint_plot_, 0, std::max(0, model_->nq() - 1));
  const DofLimits& l = model_->limits[joint_plot_];
  const float now = static_cast<float>(play_time_);
  const auto limit = [&](double value) {
    const float v = static_cast<float>(value);
    return PlotSeries{"", {view_->t.front(), view_->t.back()}, {v, v}, IM_COL32(255, 90, 90, 200), 1.0f, true};
  };
  const std::string joint = model_->DofName(joint_plot_);
  std::vector<PlotSeries> q = {PlotSeries{"", view_->t, view_->q[joint_plot_], IM_COL32(120, 220, 120, 255)}};
  if (std::isfinite(l.lower)) q.push_back(limit(l.lower));
  if (std::isfinite(l.upper)) q.push_back(limit(l.upper));
  const std::vector<PlotSeries> qd = {PlotSeries{"", view_->t, view_->qd[joint_plot_], IM_COL32(240, 200, 90, 255)},
                                      limit(l.velocity), limit(-l.velocity)};
  const struct {
    const char* id;
    std::vector<PlotSeries> series;
    std::string title;
    bool show;
  } plots[] = {{"q", q, joint + " position", true},
               {"qd", qd, joint + " velocity", true},
               {"tau",
                {PlotSeries{"", view_->t, view_->tau[joint_plot_], IM_COL32(220, 120, 240, 255)}, limit(l.effort),
                 limit(-l.effort)},
                joint + " torque",
                model_->has_inertials}};
  for (const auto& p : plots) {
    if (!p.show) continue;
    ImGui::SameLine();
    ImGui::BeginGroup();
    DrawPlot(p.id, p.series, ImVec2(col, plot_h), "t (s)", p.title.c_str(), now);
    ImGui::EndGroup();
  }
  ImGui::Checkbox("speed at the sketch's tempo", &speed_at_sketch_tempo_);
  ImGui::SameLine(col + 16);
  ImGui::SetNextItemWidth(200);
  ImGui::SliderInt("joint", &joint_plot_, 0, model_->nq() - 1, model_->DofName(joint_plot_).c_str());
  ImGui::SameLine();
  ImGui::TextDisabled("limits dashed; the vertical line is the playback time");
  ImGui::End();
}

void App::PanelExport() {
  if (!ImGui::CollapsingHeader("Files")) return;
  const std::string dir = fs::current_path().string();
  const auto report = [this](const Status& s, const std::string& what) {
    SetMessage(s.ok() ? what : s.message(), !s.ok());
  };
  ImGui::BeginDisabled(!view_ || result_stale_);
  for (const char* format : {"csv", "json", "ros"}) {
    if (ImGui::Button((std::string("Trajectory ") + format).c_str())) {
      const std::string f = format;
      browser_.Open("Export trajectory", dir, {}, true, std::string("trajectory.") + (f == "ros" ? "yaml" : f),
                    [this, f, report](const std::string& p) { report(ExportTrajectory(p, f), "wrote " + p); });
    }
    ImGui::SameLine();
  }
  if (ImGui::Button("Path JSON")) {
    browser_.Open("Export path", dir, {".json"}, true, "path.json",
                  [this, report](const std::string& p) { report(ExportPath(p), "wrote " + p); });
  }
  ImGui::EndDisabled();
  if (ImGui::Button("Save scene...")) {
    browser_.Open("Save scene", dir, {".scene.json"}, true, "sketch.scene.json",
                  [this, report](const std::string& p) { report(SaveScene(p), "saved " + p); });
  }
  ImGui::SameLine();
  if (ImGui::Button("Open scene...")) {
    browser_.Open("Open scene", SourceDir("assets/scenes"), {".scene.json"}, false, "",
                  [this](const std::string& p) { OpenScene(p); });
  }
  ImGui::SameLine();
  if (ImGui::Button("Screenshot...")) {
    browser_.Open("Screenshot", dir, {".png"}, true, "sketchmimic.png", [this](const std::string& p) { RequestScreenshot(p); });
  }
}

// [SECTION] Viewport overlay: hints, messages, colour legend

void App::OverlayViewport() {
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  ImDrawList* dl = ImGui::GetForegroundDrawList();
  const float x0 = vp->Pos.x + viewport_x_, w = static_cast<float>(viewport_width_);
  const float h = static_cast<float>(viewport_height_);
  // Colour legend (shared by the strokes and the executed paths).
  const double vmax = MaxDisplayedSpeed();
  const float lx = x0 + w - 214, ly = vp->Pos.y + h - 46;
  for (int i = 0; i < 200; ++i) {
    dl->AddRectFilled(ImVec2(lx + i, ly), ImVec2(lx + i + 1, ly + 10), ToU32(SpeedColor(i / 199.0)));
  }
  char buf[96];
  dl->AddText(ImVec2(lx, ly + 12), IM_COL32(220, 220, 220, 255), "0");
  std::snprintf(buf, sizeof(buf), "%.2f m/s", vmax);
  const float tw = ImGui::CalcTextSize(buf).x;
  dl->AddText(ImVec2(lx + 200 - tw, ly + 12), IM_COL32(220, 220, 220, 255), buf);
  dl->AddText(ImVec2(lx + 60, ly - 16), IM_COL32(200, 200, 200, 255), "tip speed");
  // Hint or state line at the top of the viewport.
  std::string top;
  if (gesture_ == Gesture::kDrawing) {
    top = "drawing... release to solve";
  } else if (doc_.DrawnPoints() == 0) {
    top = "Press on the robot and drag to sketch its motion";
  } else if (solving()) {
    top = "solving...";
  } else if (view_) {
    std::snprintf(buf, sizeof(buf), "t = %.2f / %.2f s   (sketch: %.2f s)", play_time_,
                  view_->result.trajectory.duration(), view_->result.metrics.sketch_duration);
    top = buf;
  }
  dl->AddText(ImVec2(x0 + 12, vp->Pos.y + 10), IM_COL32(235, 235, 235, 255), top.c_str());
  if (hover_link_ >= 0 && gesture_ == Gesture::kNone) {
    dl->AddText(ImVec2(x0 + 12, vp->Pos.y + 28), IM_COL32(250, 230, 120, 255), model_->links[hover_link_].name.c_str());
  }
  // Errors and warnings, readable in the viewport; the work stays.
  std::string text = message_;
  bool error = message_is_error_;
  if (!solve_error_.empty()) {
    text = "solve: " + solve_error_ + (view_ ? "\n(showing the last good result)" : "");
    error = true;
  }
  if (text.empty()) return;
  ImGui::SetNextWindowPos(ImVec2(x0 + w * 0.5f, vp->Pos.y + h - 60), ImGuiCond_Always, ImVec2(0.5f, 1.0f));
  ImGui::SetNextWindowBgAlpha(0.85f);
  ImGui::Begin("##messages", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings |
                   ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav);
  ImGui::PushTextWrapPos(x0 + w * 0.8f);
  ImGui::PushStyleColor(ImGuiCol_Text, error ? ImVec4(1.0f, 0.45f, 0.4f, 1) : ImVec4(1.0f, 0.85f, 0.4f, 1));
  ImGui::TextUnformatted(text.c_str());
  ImGui::PopStyleColor();
  ImGui::PopTextWrapPos();
  if (ImGui::SmallButton("dismiss")) {
    message_.clear();
    solve_error_.clear();
  }
  ImGui::End();
}

}  // namespace sketchmimic::ui
