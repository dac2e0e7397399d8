// The editor's views beside the sidebar: the plots under the viewport and the
// viewport's overlay (colour legend, state line, messages).
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app.hpp"
#include "colors.hpp"
#include "plots.hpp"

namespace sketchmimic::ui {

namespace {

ImU32 ToU32(const Eigen::Vector4f& c) { return ImGui::ColorConvertFloat4ToU32(ImVec4(c.x(), c.y(), c.z(), c.w())); }

}  // namespace

// [SECTION] Plots

void App::PanelPlots() {
  const ResultView* view = state_.view();
  const RobotModel* model = state_.model();
  if (!show_plots_ || !view || !model) return;
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  const float h = static_cast<float>(plots_height_);
  ImGui::SetNextWindowPos(ImVec2(vp->Pos.x + viewport_.x(), vp->Pos.y + vp->Size.y - h));
  ImGui::SetNextWindowSize(ImVec2(static_cast<float>(viewport_.width()), h));
  ImGui::Begin("Plots", &show_plots_, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                                          ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoScrollbar);
  const float plot_h = h - 62;
  const float col = (ImGui::GetContentRegionAvail().x - 24) / 4.0f;
  // Tip speed along the normalized path, desired vs executed (paper Fig. 6).
  ImGui::BeginGroup();
  if (!view->s.empty()) {
    // At the sketch's tempo (executed speeds times t_f / T_f) the relative
    // timing the optimizer mimics is compared directly.
    std::vector<float> executed = view->speed_executed;
    const SolveMetrics& m = view->result.metrics;
    if (speed_at_sketch_tempo_ && m.sketch_duration > 0) {
      for (float& v : executed) v *= static_cast<float>(m.duration / m.sketch_duration);
    }
    DrawPlot("speed",
             {PlotSeries{"sketch", view->s, view->speed_desired, IM_COL32(230, 230, 230, 255)},
              PlotSeries{speed_at_sketch_tempo_ ? "robot, sketch tempo" : "robot", view->s, executed,
                         IM_COL32(80, 170, 255, 255)}},
             ImVec2(col, plot_h), "s", "tip speed (m/s)");
  }
  ImGui::EndGroup();
  // One joint at a time: position, velocity and torque against time, limits dashed.
  joint_plot_ = std::clamp(joint_plot_, 0, std::max(0, model->nq() - 1));
  const DofLimits& l = model->limits()[joint_plot_];
  const float now = static_cast<float>(playback_.Shown(view->result.trajectory.duration()));
  const auto limit = [&](double value) {
    const float v = static_cast<float>(value);
    return PlotSeries{"", {view->t.front(), view->t.back()}, {v, v}, IM_COL32(255, 90, 90, 200), 1.0f, true};
  };
  const std::string joint = model->DofName(joint_plot_);
  std::vector<PlotSeries> q = {PlotSeries{"", view->t, view->q[joint_plot_], IM_COL32(120, 220, 120, 255)}};
  if (std::isfinite(l.lower)) q.push_back(limit(l.lower));
  if (std::isfinite(l.upper)) q.push_back(limit(l.upper));
  const std::vector<PlotSeries> qd = {PlotSeries{"", view->t, view->qd[joint_plot_], IM_COL32(240, 200, 90, 255)},
                                      limit(l.velocity), limit(-l.velocity)};
  const struct {
    const char* id;
    std::vector<PlotSeries> series;
    std::string title;
    bool show;
  } plots[] = {{"q", q, joint + " position", true},
               {"qd", qd, joint + " velocity", true},
               {"tau",
                {PlotSeries{"", view->t, view->tau[joint_plot_], IM_COL32(220, 120, 240, 255)}, limit(l.effort),
                 limit(-l.effort)},
                joint + " torque",
                model->has_inertials()}};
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
  ImGui::SliderInt("joint", &joint_plot_, 0, model->nq() - 1, model->DofName(joint_plot_).c_str());
  ImGui::SameLine();
  ImGui::TextDisabled("limits dashed; the vertical line is the playback time");
  ImGui::End();
}

// [SECTION] Viewport overlay: hints, messages, colour legend

void App::OverlayViewport() {
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  ImDrawList* dl = ImGui::GetForegroundDrawList();
  const float x0 = vp->Pos.x + viewport_.x(), w = static_cast<float>(viewport_.width());
  const float h = static_cast<float>(viewport_.height());
  const ResultView* view = state_.view();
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
  // The state line at the top of the viewport: the same words as the Result
  // panel (a failed or cancelled solve is said in the message box below).
  const SolveState solve = state_.solve_state();
  const bool stopped = solve == SolveState::kFailed || solve == SolveState::kCancelled;
  std::string top = stopped ? std::string() : state_.StatusLine();
  const std::string loading = library_.Busy();
  if (viewport_.drawing()) {
    top = "drawing... release to solve";
  } else if (!loading.empty()) {
    top = loading + " ...";
  } else if (state_.solve_state() == SolveState::kCurrent && view) {
    const double duration = view->result.trajectory.duration();
    std::snprintf(buf, sizeof(buf), "t = %.2f / %.2f s   (sketch: %.2f s)", playback_.Shown(duration), duration,
                  view->result.metrics.sketch_duration);
    top = buf;
  }
  dl->AddText(ImVec2(x0 + 12, vp->Pos.y + 10), IM_COL32(235, 235, 235, 255), top.c_str());
  const int hover = viewport_.hover_link();
  if (hover >= 0 && !viewport_.drawing() && state_.model()) {
    dl->AddText(ImVec2(x0 + 12, vp->Pos.y + 28), IM_COL32(250, 230, 120, 255), state_.model()->links()[hover].name.c_str());
  }
  // Errors and warnings, readable in the viewport; the work stays.
  std::string text = message_;
  bool error = message_is_error_;
  if (stopped) {
    text = state_.StatusLine() + (text.empty() ? "" : "\n" + text);
    error = error || solve == SolveState::kFailed;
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
  if (ImGui::SmallButton("dismiss")) message_.clear();
  ImGui::End();
}

}  // namespace sketchmimic::ui
