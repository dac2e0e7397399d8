// The editor's sidebar: one function per panel, editing the document in place
// and committing each completed edit.
#include <imgui.h>
#include <imgui_internal.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "app/app.hpp"
#include "panels/colors.hpp"
#include "core/text.hpp"
#include "robot/kinematics.hpp"

namespace sketchmimic::ui {

namespace fs = std::filesystem;

namespace {

std::string SourceDir(const char* sub) { return std::string(SKETCHMIMIC_SOURCE_DIR) + "/" + sub; }

}  // namespace

// [SECTION] Sidebar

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
  clipped_.clear();
  const float right = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
  const auto panel = [&](const char* name, void (App::*draw)()) {
    ImGuiWindow* window = ImGui::GetCurrentWindow();
    const float before = window->DC.CursorMaxPos.x;
    window->DC.CursorMaxPos.x = window->DC.CursorStartPos.x;
    (this->*draw)();
    if (window->DC.CursorMaxPos.x > right + 0.5f) {
      clipped_.push_back(StrFormat("the %s panel runs %.0f px past the sidebar's edge", name,
                                   window->DC.CursorMaxPos.x - right));
    }
    window->DC.CursorMaxPos.x = std::max(before, window->DC.CursorMaxPos.x);
  };
  panel("Robot", &App::PanelRobot);
  if (state_.model()) {
    panel("Mimicked points", &App::PanelPoints);
    panel("Optimizer", &App::PanelSolver);
    panel("Collisions", &App::PanelCollision);
    panel("Playback", &App::PanelPlayback);
    panel("Result", &App::PanelMetrics);
    panel("View", &App::PanelView);
    panel("Files", &App::PanelExport);
  }
  open_all_panels_ = false;
  ImGui::PopItemWidth();
  ImGui::End();
  PanelPlots();
  if (state_.model()) {
    mocap_.Draw(state_, [this] { return PointWorld(state_.doc().active_point); },
                [this](const std::string& m) { SetMessage(m, true); });
  }
}

void App::PanelRobot() {
  if (!PanelHeader("Robot", true)) return;
  const Document& doc = state_.doc();
  const std::string current = state_.model() ? fs::path(doc.robot_path).stem().string() : "(none)";
  std::string hidden;
  if (ImGui::BeginCombo(FitCombo("robot", current.c_str(), hidden), current.c_str())) {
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
  if (ImGui::Button("Keys (F1)")) show_shortcuts_ = !show_shortcuts_;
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
  if (!PanelHeader("Mimicked points", true)) return;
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
      const std::string reach = ReachNote(p, /*brief=*/true);
      if (!reach.empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0.9f, 0.25f, 0.85f, 1.0f));  // the stroke's out-of-reach colour
        ImGui::TextWrapped("  %s", reach.c_str());
        ImGui::PopStyleColor();
      }
    }
    ImGui::SetNextItemWidth(140);
    edited |= EditSlider("weight", p.weight, 0.0f, 10.0f, "%.2f").committed;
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
  if (ImGui::Combo(FitCombo("drawing plane", planes[plane], hidden), &plane, planes, 4)) {
    doc.plane = static_cast<DrawingPlane>(plane);
    edited = true;
  }
  // Strokes of different lengths share one timeline as chosen, never cut silently.
  if (doc.DrawnPoints() >= 2) {
    int align = static_cast<int>(doc.settings.align);
    const char* aligns[] = {"own timing, hold ends", "stretch to the longest", "trim to the overlap"};
    if (ImGui::Combo(FitCombo("strokes' timing", aligns[align], hidden), &align, aligns, 3)) {
      doc.settings.align = static_cast<StrokeAlignment>(align);
      edited = true;
    }
    RememberWidget("strokes' timing");
    const std::string note = doc.AlignmentNote(&model);
    if (!note.empty()) ImGui::TextWrapped("%s", note.c_str());
  }
  if (edited) state_.CommitEdit();
  PanelStrokeEditing();
  if (FlowButton("Import sketch CSV...", true)) {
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
  if (FlowButton("Import BVH...", false)) {
    browser_.Open("Import motion capture", "bvh", SourceDir("assets/mocap"), {".bvh"}, false, "",
                  [this](const std::string& path) {
                    return OpenBvh(path);
                  });
  }
}

void App::RememberWidget(const char* label) {
  const ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
  widget_rects_[label] = Eigen::Vector4d(lo.x, lo.y, hi.x, hi.y);
}

bool App::WidgetRect(const std::string& prefix, Eigen::Vector4d* rect) const {
  auto it = widget_rects_.lower_bound(prefix);
  if (it == widget_rects_.end() || it->first.rfind(prefix, 0) != 0) return false;
  *rect = it->second;
  return true;
}

void App::PanelSolver() {
  CommitPendingClick();
  if (!PanelHeader("Optimizer", true)) return;
  Document& doc = state_.edit();
  bool changed = false;
  // The widgets hold floats: a value is written back only when the user moves
  // it, so the document never drifts from its history by float rounding.
  // While one is dragged the result follows it (live previews, coalesced to
  // the newest value); releasing it records one undoable edit. A click
  // commits after the double-click time; a double-click (or Ctrl+click)
  // types a value, committed once on Enter.
  bool moved = false;
  const auto slider = [&](const char* label, double& value, float lo, float hi, const char* format) {
    const SliderEdit e = EditSlider(label, value, lo, hi, format, ImGuiSliderFlags_Logarithmic);
    moved |= e.moved;
    changed |= e.committed;
  };
  slider("alpha (smooth)", doc.settings.alpha, 1e-12f, 1e-3f, "%.1e");
  slider("beta (timing)", doc.settings.beta, 0.0f, 1000.0f, "%.3g");
  slider("gamma (time)", doc.settings.gamma, 0.0f, 10.0f, "%.3g");
  changed |= SolverModeControls(doc);
  // As many control points as the stroke's turning needs, unless set.
  bool automatic = doc.settings.control_points == 0;
  const ResultView* shown = state_.view();
  if (ImGui::Checkbox("automatic control points", &automatic)) {
    doc.settings.control_points = automatic ? 0 : std::max(4, shown ? shown->result.metrics.control_points : 16);
    changed = true;
  }
  if (automatic) {
    if (shown && shown->result.metrics.control_points > 0) {
      ImGui::SameLine();
      ImGui::TextDisabled("(%d)", shown->result.metrics.control_points);
    }
  } else {
    ImGui::SliderInt("control points", &doc.settings.control_points, 4, 128);
    changed |= ImGui::IsItemDeactivatedAfterEdit();
  }
  // A safety margin: plan with this share of every velocity, acceleration,
  // jerk and torque limit (the metrics stay ratios to the full limits).
  changed |= EditSlider("limit scale", doc.settings.limit_scale, 0.1f, 1.0f, "%.2f").committed;
  doc.settings.limit_scale = std::clamp(doc.settings.limit_scale, 0.1, 1.0);
  if (state_.model() && state_.model()->has_jerk_limits()) {
    changed |= ImGui::Checkbox("jerk limits", &doc.settings.jerk_limits);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("hold the robot's jerk limits: a smooth acceleration, zero at both ends");
  } else {
    ImGui::TextDisabled("this robot's limits give no jerk limits");
  }
  if (doc.settings.beta == 0.0 && doc.settings.gamma == 0.0) doc.settings.gamma = 0.01;
  if (changed) {
    state_.CommitEdit();
  } else if (moved) {
    state_.PreviewEdit();
  }
  SolverProgress();
}

// The running solve's stage and iterations (the time-aware path stage's outer
// steps), with Cancel; else Solve again.
void App::SolverProgress() {
  const SolveProgress& pr = state_.progress();
  if (state_.solve_state() == SolveState::kSolving) {
    const char* stages[] = {"initial path", "stage 1: path", "stage 2: timing", "checking at 1 kHz",
                            "time-aware path"};
    const int stage = std::clamp(pr.stage.load(), 0, 4);
    const int outer = pr.outer_steps.load(), outer_max = TimeAwareOptions().max_outer_iterations;
    const std::string label = stage == static_cast<int>(SolveStage::kTimeAware)
                                  ? StrFormat("%s %d/%d", stages[stage], outer, outer_max)
                                  : std::string(stages[stage]);
    const float fraction = stage == static_cast<int>(SolveStage::kTimeAware)
                               ? static_cast<float>(outer) / static_cast<float>(std::max(1, outer_max))
                               : static_cast<float>(std::min(stage, 3) + 1) / 4.0f;
    ImGui::ProgressBar(fraction, ImVec2(-70, 0), label.c_str());
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) state_.CancelSolve();
    ImGui::TextDisabled("iteration %d, objective %.4g, infeasibility %.2g", pr.iteration.load(), pr.objective.load(),
                        pr.infeasibility.load());
  } else if (ImGui::Button("Solve again")) {
    state_.RequestSolve();
  }
}

// The tempo and the quality (decoupled, or the time-aware path stage); true
// when either changed.
bool App::SolverModeControls(Document& doc) {
  bool changed = false;
  // Keep my tempo: the sketch's own pace instead of its relative timing.
  int tempo = doc.settings.tempo == Tempo::kSketch ? 1 : 0;
  const char* tempos[] = {"relative", "sketch's pace"};
  std::string hidden;
  if (ImGui::Combo(FitCombo("tempo", tempos[tempo], hidden), &tempo, tempos, 2)) {
    doc.settings.tempo = tempo == 1 ? Tempo::kSketch : Tempo::kRelative;
    changed = true;
  }
  RememberWidget("tempo");
  if (ImGui::IsItemHovered()) {
    ImGui::SetTooltip("relative (the paper's): the sketch's timing relative to its length, as fast as beta and gamma\n"
                      "trade it\nsketch's pace: as drawn, slower only where a limit forces it (beta, gamma do not apply)");
  }
  if (doc.settings.tempo == Tempo::kSketch) ImGui::TextDisabled("slower than drawn only where a limit forces it");
  // Quality: the paper's decoupled method, or a path stage that sees what the timing costs.
  int quality = doc.settings.time_aware ? 1 : 0;
  const char* qualities[] = {"fast", "time-aware"};
  ImGui::BeginDisabled(doc.settings.tempo == Tempo::kSketch);
  if (ImGui::Combo(FitCombo("quality", qualities[quality], hidden), &quality, qualities, 2)) {
    doc.settings.time_aware = quality == 1;
    changed = true;
  }
  ImGui::EndDisabled();
  RememberWidget("quality");
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) {
    ImGui::SetTooltip("fast: stage 1 keeps the shape, stage 2 times it (the paper's decoupled method)\n"
                      "time-aware: stage 1 then gives up shape where that saves more time than it costs\n"
                      "(lower J = f_g + beta f_t + gamma t_f; a few times the compute; relative tempo only)");
  }
  return changed;
}

void App::PanelPlayback() {
  const ResultView* view = state_.view();
  if (!PanelHeader("Playback", true) || !view) return;
  const double duration = view->result.trajectory.duration();
  if (ImGui::Button(playback_.playing ? "Pause" : "Play")) playback_.playing = !playback_.playing;
  ImGui::SameLine();
  ImGui::Checkbox("loop", &playback_.loop);
  ImGui::SameLine();
  const float speeds[] = {0.25f, 0.5f, 1.0f, 2.0f, 4.0f};
  const char* labels[] = {"x0.25", "x0.5", "x1", "x2", "x4"};
  int current = 2;
  for (int i = 0; i < 5; ++i) current = playback_.speed == speeds[i] ? i : current;
  ImGui::SetNextItemWidth(70);
  if (ImGui::Combo("##speed", &current, labels, 5)) playback_.speed = speeds[current];
  float t = static_cast<float>(playback_.Shown(duration));
  const float frame_width = ImGui::CalcItemWidth();
  if (ImGui::SliderFloat("time (s)", &t, 0.0f, static_cast<float>(duration), "%.2f")) playback_.Seek(t, duration, false);
  // Where some checked pair comes within the margin: red under the time slider.
  if (!view->clearance_mm.empty() && duration > 0.0) {
    const ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
    ImDrawList* draw = ImGui::GetWindowDrawList();
    const float dx = frame_width / static_cast<float>(duration);
    bool any = false;
    for (size_t k = 0; k + 1 < view->t.size(); ++k) {
      if (!(view->clearance_mm[k] < view->margin_mm - 0.1f)) continue;
      any = true;
      draw->AddRectFilled(ImVec2(lo.x + view->t[k] * dx, hi.y - 3), ImVec2(lo.x + view->t[k + 1] * dx + 1, hi.y),
                          IM_COL32(255, 70, 70, 255));
    }
    if (any && ImGui::IsItemHovered()) ImGui::SetTooltip("red: some checked pair closer than the margin");
  }
}

void App::PanelMetrics() {
  if (!PanelHeader("Result", true)) return;
  const std::string status = state_.StatusLine();
  if (!status.empty()) ImGui::TextColored(ImVec4(1, 0.8f, 0.3f, 1), "%s", status.c_str());
  const ResultView* view = state_.view();
  if (!view) return;
  const SolveMetrics& m = view->result.metrics;
  // Names in a column as wide as the longest; values wrap in the rest (a
  // humanoid's joint names are longer than a narrow sidebar).
  if (ImGui::BeginTable("metrics", 2)) {
    ImGui::TableSetupColumn("name", ImGuiTableColumnFlags_WidthFixed, ImGui::CalcTextSize("without jerk limits").x);
    ImGui::TableSetupColumn("value", ImGuiTableColumnFlags_WidthStretch);
    const auto row = [](const char* name, const char* fmt, double v, const char* unit) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(name);
      ImGui::TableNextColumn();
      ImGui::TextWrapped(fmt, v, unit);
    };
    row("geometric RMS", "%.4g %s", std::sqrt(m.geometric_mse), "m");
    row("temporal MSE", "%.4g %s", m.temporal_mse, "s^2");
    row("duration", "%.3f %s", m.duration, "s");
    row("sketch duration", "%.3f %s", m.sketch_duration, "s");
    row("objective J", "%.4g%s", m.objective, "");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("J = f_g + beta f_t + gamma t_f with this solve's weights");
    if (m.decoupled_objective > 0.0) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted("time-aware path");
      ImGui::TableNextColumn();
      ImGui::TextWrapped("J %.4g -> %.4g, %d steps", m.decoupled_objective, m.objective, m.outer_iterations);
    }
    // Each worst ratio with the joint it belongs to.
    const RobotModel* model = state_.model();
    const auto ratio_row = [&](const char* name, LimitKind kind) {
      const double ratio = m.ratios[kind].ratio;
      const int joint = m.ratios[kind].joint;
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(name);
      ImGui::TableNextColumn();
      const std::string who = model && joint >= 0 && joint < model->nq() ? "  " + model->DofName(joint) : "";
      ImGui::TextWrapped("%.3f%s", ratio, who.c_str());
      if (ImGui::IsItemHovered()) {
        ImGui::SetTooltip("the largest |value| / limit at 1 kHz%s, and its joint",
                          m.limit_scale < 1.0 ? " (to the full limits: planned within the limit scale)" : "");
      }
    };
    ratio_row("velocity / limit", LimitKind::kVelocity);
    ratio_row("accel. / limit", LimitKind::kAcceleration);
    if (m.torque_checked) ratio_row("torque / limit", LimitKind::kTorque);
    if (m.jerk_limited) {
      ratio_row("jerk / limit", LimitKind::kJerk);
      if (m.jerk_free_duration > 0.0) row("without jerk limits", ">= %.3f %s", m.jerk_free_duration, "s");
    }
    if (m.binding.share[0] + m.binding.share[1] + m.binding.share[2] + m.binding.share[3] + m.binding.share[4] > 0.0) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted("binding");
      ImGui::TableNextColumn();
      ImGui::TextWrapped("%s", model ? DescribeBinding(*model, m.binding).c_str() : "");
    }
    if (m.total_ms > 0.0) {
      row("solve time", "%.1f %s", m.total_ms, "ms");
    } else {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted("solve time");
      ImGui::TableNextColumn();
      ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
      ImGui::TextWrapped("(restored from the scene)");
      ImGui::PopStyleColor();
    }
    ImGui::EndTable();
  }
  // One verdict: limits and collisions together (never "feasible" beside a collision).
  const ImVec4 verdict_colour = m.preview                          ? ImVec4(1.0f, 0.8f, 0.3f, 1)
                                : m.status() == ResultStatus::kOk ? ImVec4(0.5f, 0.9f, 0.5f, 1)
                                                                  : ImVec4(1, 0.4f, 0.4f, 1);
  ImGui::PushStyleColor(ImGuiCol_Text, verdict_colour);
  ImGui::TextWrapped("%s", Verdict(m).c_str());
  ImGui::PopStyleColor();
  // Beside the speed colouring: where the robot is slow, and which limit makes it so.
  ImGui::Checkbox("colour by binding limit", &color_by_binding_);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("colour the path by the limit that binds there, instead of its speed");
  for (const std::string& w : m.warnings) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.8f, 0.3f, 1));
    ImGui::TextWrapped("%s", w.c_str());
    ImGui::PopStyleColor();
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
  if (!PanelHeader("Files", false)) return;
  const std::string dir;  // no shipped files to export beside
  const auto report = [this](const Status& s, const std::string& what) {
    ReportExport(s, what);  // a refusal is about the result shown: a new one (or an edit) ends it
    return s;
  };
  ImGui::BeginDisabled(!has_current_result());
  ImGui::InputFloat("sample rate (Hz)", &export_rate_hz_, 50.0f, 250.0f, "%.0f");
  export_rate_hz_ = std::clamp(export_rate_hz_, 1.0f, 100000.0f);
  bool first = true;
  for (const char* format : {"csv", "json", "ros", "ros1"}) {
    if (FlowButton((std::string("Trajectory ") + format).c_str(), first)) {
      const std::string f = format;
      const double rate = export_rate_hz_;
      const std::string ext = f == "ros" || f == "ros1" ? ".yaml" : "." + f;
      browser_.Open("Export trajectory (" + f + ")", "trajectory " + f, dir, {ext}, true,
                    std::string("trajectory") + (f == "ros1" ? "_ros1" : "") + ext,
                    [this, f, rate, report](const std::string& p) { return report(ExportTrajectory(p, f, rate), "wrote " + p); });
    }
    first = false;
  }
  if (FlowButton("Path JSON", false)) {
    browser_.Open("Export path", "path", dir, {".json"}, true, "path.json",
                  [this, report](const std::string& p) { return report(ExportPath(p), "wrote " + p); });
  }
  ImGui::EndDisabled();
  if (FlowButton("Save scene...", true)) {
    BrowseScene(/*save=*/true);
  }
  if (FlowButton("Open scene...", false)) {
    BrowseScene(/*save=*/false);
  }
  if (FlowButton("Screenshot...", false)) {
    browser_.Open("Screenshot", "screenshot", dir, {".png"}, true, "sketchmimic.png", [this](const std::string& p) {
      RequestScreenshot(p);
      return Status::Ok();
    });
  }
}

}  // namespace sketchmimic::ui
