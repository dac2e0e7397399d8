// The sidebar's Optimizer, Playback and Result panels: each edits the
// document in place and commits each completed edit.
#include "panels/panels.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>

#include "core/text.hpp"

namespace sketchmimic::ui {

namespace {

// The running solve's stage and iterations (the time-aware path stage's outer
// steps), with Cancel; else Solve again.
void SolverProgress(const PanelContext& ctx) {
  const SolveProgress& pr = ctx.state.progress();
  if (ctx.state.solve_state() == SolveState::kSolving) {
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
    if (ImGui::Button("Cancel")) ctx.state.CancelSolve();
    ImGui::TextDisabled("iteration %d, objective %.4g, infeasibility %.2g", pr.iteration.load(), pr.objective.load(),
                        pr.infeasibility.load());
  } else if (ImGui::Button("Solve again")) {
    ctx.state.RequestSolve();
  }
}

// The tempo and the quality (decoupled, or the time-aware path stage); true
// when either changed.
bool SolverModeControls(const PanelContext& ctx, Document& doc) {
  bool changed = false;
  // Keep my tempo: the sketch's own pace instead of its relative timing.
  int tempo = doc.settings.tempo == Tempo::kSketch ? 1 : 0;
  const char* tempos[] = {"relative", "sketch's pace"};
  std::string hidden;
  if (ImGui::Combo(ctx.widgets.FitCombo("tempo", tempos[tempo], hidden), &tempo, tempos, 2)) {
    doc.settings.tempo = tempo == 1 ? Tempo::kSketch : Tempo::kRelative;
    changed = true;
  }
  ctx.widgets.Remember("tempo");
  if (ImGui::IsItemHovered()) {
    ImGui::SetTooltip("relative (the paper's): the sketch's timing relative to its length, as fast as beta and gamma\n"
                      "trade it\nsketch's pace: as drawn, slower only where a limit forces it (beta, gamma do not apply)");
  }
  if (doc.settings.tempo == Tempo::kSketch) ImGui::TextDisabled("slower than drawn only where a limit forces it");
  // Quality: the paper's decoupled method, or a path stage that sees what the timing costs.
  int quality = doc.settings.time_aware ? 1 : 0;
  const char* qualities[] = {"fast", "time-aware"};
  ImGui::BeginDisabled(doc.settings.tempo == Tempo::kSketch);
  if (ImGui::Combo(ctx.widgets.FitCombo("quality", qualities[quality], hidden), &quality, qualities, 2)) {
    doc.settings.time_aware = quality == 1;
    changed = true;
  }
  ImGui::EndDisabled();
  ctx.widgets.Remember("quality");
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) {
    ImGui::SetTooltip("fast: stage 1 keeps the shape, stage 2 times it (the paper's decoupled method)\n"
                      "time-aware: stage 1 then gives up shape where that saves more time than it costs\n"
                      "(lower J = f_g + beta f_t + gamma t_f; a few times the compute; relative tempo only)");
  }
  return changed;
}

}  // namespace

// [SECTION] Sidebar

void PanelSolver(const PanelContext& ctx) {
  ctx.widgets.CommitPendingClick(ctx.state);
  if (!ctx.widgets.PanelHeader("Optimizer", true)) return;
  Document& doc = ctx.state.edit();
  bool changed = false;
  // The widgets hold floats: a value is written back only when the user moves
  // it, so the document never drifts from its history by float rounding.
  // While one is dragged the result follows it (live previews, coalesced to
  // the newest value); releasing it records one undoable edit. A click
  // commits after the double-click time; a double-click (or Ctrl+click)
  // types a value, committed once on Enter.
  bool moved = false;
  const auto slider = [&](const char* label, double& value, float lo, float hi, const char* format) {
    const Widgets::SliderEdit e = ctx.widgets.EditSlider(label, value, lo, hi, format, ImGuiSliderFlags_Logarithmic);
    moved |= e.moved;
    changed |= e.committed;
  };
  slider("alpha (smooth)", doc.settings.alpha, 1e-12f, 1e-3f, "%.1e");
  slider("beta (timing)", doc.settings.beta, 0.0f, 1000.0f, "%.3g");
  slider("gamma (time)", doc.settings.gamma, 0.0f, 10.0f, "%.3g");
  changed |= SolverModeControls(ctx, doc);
  // As many control points as the stroke's turning needs, unless set.
  bool automatic = doc.settings.control_points == 0;
  const ResultView* shown = ctx.state.view();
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
  changed |= ctx.widgets.EditSlider("limit scale", doc.settings.limit_scale, 0.1f, 1.0f, "%.2f").committed;
  doc.settings.limit_scale = std::clamp(doc.settings.limit_scale, 0.1, 1.0);
  if (ctx.state.model() && ctx.state.model()->has_jerk_limits()) {
    changed |= ImGui::Checkbox("jerk limits", &doc.settings.jerk_limits);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("hold the robot's jerk limits: a smooth acceleration, zero at both ends");
  } else {
    ImGui::TextDisabled("this robot's limits give no jerk limits");
  }
  if (doc.settings.beta == 0.0 && doc.settings.gamma == 0.0) doc.settings.gamma = 0.01;
  if (changed) {
    ctx.state.CommitEdit();
  } else if (moved) {
    ctx.state.PreviewEdit();
  }
  SolverProgress(ctx);
}

namespace {

// The timeline's markers: each one's name (typed), a seek to it, removal;
// each change one undo step.
void PlaybackMarkers(const PanelContext& ctx, double duration) {
  Document& doc = ctx.state.edit();
  if (doc.markers.empty()) {
    ImGui::TextDisabled("M adds a marker at the playhead");
    return;
  }
  int remove = -1;
  bool commit = false;
  for (int i = 0; i < static_cast<int>(doc.markers.size()); ++i) {
    TimelineMarker& m = doc.markers[i];
    ImGui::PushID(i);
    if (ImGui::SmallButton(StrFormat("%.2f s", m.time).c_str())) ctx.playback.Seek(m.time, duration, false);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("go to the marker");
    ImGui::SameLine();
    char name[kMaxMarkerName + 1] = {};
    std::snprintf(name, sizeof(name), "%s", m.name.c_str());
    ImGui::SetNextItemWidth(std::max(60.0f, ImGui::GetContentRegionAvail().x - 30.0f));
    if (ImGui::InputText("##name", name, sizeof(name))) m.name = name;
    commit |= ImGui::IsItemDeactivatedAfterEdit();
    ImGui::SameLine();
    if (ImGui::SmallButton("x")) remove = i;
    ImGui::PopID();
  }
  if (remove >= 0) {
    doc.markers.erase(doc.markers.begin() + remove);
    commit = true;
  }
  if (commit) ctx.state.CommitEdit();
}

}  // namespace

void AddMarkerAtPlayhead(const PanelContext& ctx) {
  const ResultView* view = ctx.state.view();
  if (!view) return;
  Document& doc = ctx.state.edit();
  const double t = ctx.playback.Shown(view->result.trajectory.duration());
  // One marker per frame: a quick double tap of M adds one, not two on top of each other.
  for (const TimelineMarker& other : doc.markers) {
    if (std::abs(other.time - t) < 0.5 / std::max(1, doc.frame_rate)) {
      ctx.messages.Set(StrFormat("\"%s\" is at %.2f s already", other.name.c_str(), other.time), false);
      return;
    }
  }
  TimelineMarker m{t, "marker " + std::to_string(doc.markers.size() + 1)};
  doc.markers.insert(std::upper_bound(doc.markers.begin(), doc.markers.end(), m,
                                      [](const TimelineMarker& a, const TimelineMarker& b) { return a.time < b.time; }),
                     m);
  ctx.state.CommitEdit();
  ctx.messages.Set(StrFormat("added \"%s\" at %.2f s (name it in the Playback panel; Ctrl+Z takes it back)",
                             m.name.c_str(), t),
                   false);
}

void PanelPlayback(const PanelContext& ctx) {
  const ResultView* view = ctx.state.view();
  if (!ctx.widgets.PanelHeader("Playback", true) || !view) return;
  const double duration = view->result.trajectory.duration();
  if (ImGui::Button(ctx.playback.playing ? "Pause" : "Play")) ctx.playback.playing = !ctx.playback.playing;
  ImGui::SameLine();
  ImGui::Checkbox("loop", &ctx.playback.loop);
  ImGui::SameLine();
  const float speeds[] = {0.25f, 0.5f, 1.0f, 2.0f, 4.0f};
  const char* labels[] = {"x0.25", "x0.5", "x1", "x2", "x4"};
  int current = 2;
  for (int i = 0; i < 5; ++i) current = ctx.playback.speed == speeds[i] ? i : current;
  ImGui::SetNextItemWidth(70);
  if (ImGui::Combo("##speed", &current, labels, 5)) ctx.playback.speed = speeds[current];
  float t = static_cast<float>(ctx.playback.Shown(duration));
  const float frame_width = ImGui::CalcItemWidth();
  if (ImGui::SliderFloat("time (s)", &t, 0.0f, static_cast<float>(duration), "%.2f")) ctx.playback.Seek(t, duration, false);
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
  PlaybackMarkers(ctx, duration);
}

void PanelMetrics(const PanelContext& ctx) {
  if (!ctx.widgets.PanelHeader("Result", true)) return;
  const std::string status = ctx.state.StatusLine();
  if (!status.empty()) {  // wrapped: "Press on the robot and drag..." is wider than a narrow sidebar
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1, 0.8f, 0.3f, 1));
    ImGui::TextWrapped("%s", status.c_str());
    ImGui::PopStyleColor();
  }
  const ResultView* view = ctx.state.view();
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
    const RobotModel* model = ctx.state.model();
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
    if (m.balance_checked) ratio_row("balance (ZMP)", LimitKind::kBalance);
    if (m.jerk_limited) {
      ratio_row("jerk / limit", LimitKind::kJerk);
      if (m.jerk_free_duration > 0.0) row("without jerk limits", ">= %.3f %s", m.jerk_free_duration, "s");
    }
    double binding_total = 0.0;
    for (double share : m.binding.share) binding_total += share;
    if (binding_total > 0.0) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted("binding");
      ImGui::TableNextColumn();
      ImGui::TextWrapped("%s", model ? DescribeBinding(*model, m.binding).c_str() : "");
    }
    if (m.diagnostics.total_ms > 0.0) {
      row("solve time", "%.1f %s", m.diagnostics.total_ms, "ms");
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
  // The replay in MuJoCo: a ghost, the tracking error plot, saturation on the timeline.
  bool simulate = ctx.state.simulate();
  if (ImGui::Checkbox("simulate in MuJoCo", &simulate)) ctx.state.SetSimulate(simulate);
  ctx.widgets.Remember("simulate in MuJoCo");
  if (ImGui::IsItemHovered()) {
    ImGui::SetTooltip("replay each certified result in MuJoCo with a tracking controller at 1 kHz (sketchmimic simulate):\n"
                      "the simulated robot as a ghost, its tracking error plotted, saturated motors marked on the timeline");
  }
  if (const ReplayView* replay = ctx.state.replay()) {
    ImGui::PushStyleColor(ImGuiCol_Text, replay->report.tracked ? ImVec4(0.5f, 0.9f, 0.5f, 1) : ImVec4(1, 0.4f, 0.4f, 1));
    ImGui::TextWrapped("%s", replay->summary.c_str());
    ImGui::PopStyleColor();
  } else if (ctx.state.replaying()) {
    ImGui::TextDisabled("replaying in MuJoCo...");
  } else if (!ctx.state.replay_message().empty()) {
    ImGui::TextDisabled("%s", ctx.state.replay_message().c_str());
  }
  // Beside the speed colouring: where the robot is slow, and which limit makes it so.
  ImGui::Checkbox("colour by binding limit", &ctx.view.color_by_binding);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("colour the path by the limit that binds there, instead of its speed");
  for (const std::string& w : m.warnings) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.8f, 0.3f, 1));
    ImGui::TextWrapped("%s", w.c_str());
    ImGui::PopStyleColor();
  }
}

}  // namespace sketchmimic::ui
