// The editor's views beside the sidebar: the plots under the viewport and the
// viewport's overlay (colour legend, state line, messages).
#include <imgui.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

#include "app/app.hpp"
#include "platform/clock.hpp"
#include "panels/colors.hpp"
#include "panels/plots.hpp"
#include "platform/shortcuts.hpp"

namespace sketchmimic::ui {

namespace {

ImU32 ToU32(const Eigen::Vector4f& c) { return ImGui::ColorConvertFloat4ToU32(ImVec4(c.x(), c.y(), c.z(), c.w())); }

}  // namespace

// [SECTION] Plots

// Plots, the view presets (as the 1, 3, 7, 9 and 5 keys), the projection and the onion skin.
void App::PanelView() {
  if (!PanelHeader("View", false)) return;
  ImGui::Checkbox("plots", &show_plots_);
  const std::pair<const char*, Viewport::Preset> presets[] = {{"Front (1)", Viewport::Preset::kFront},
                                                              {"Side (3)", Viewport::Preset::kSide},
                                                              {"Top (7)", Viewport::Preset::kTop},
                                                              {"Plane (9)", Viewport::Preset::kPlane}};
  for (size_t i = 0; i < std::size(presets); ++i) {
    if (FlowButton(presets[i].first, i == 0)) ViewPreset(presets[i].second);
  }
  ImGui::Checkbox("orthographic (5)", &viewport_.camera.orthographic);
  ImGui::Checkbox("onion skin", &onion_skin_);
  if (onion_skin_) {
    ImGui::SameLine();
    ImGui::SetNextItemWidth(90);
    ImGui::SliderInt("poses", &onion_poses_, 2, 24);
  }
}

void App::ViewPreset(Viewport::Preset preset) {
  if (!viewport_.ViewFrom(preset, state_.doc().plane)) {
    SetMessage("the drawing plane faces the camera: choose XY, XZ or YZ (Mimicked points) to view along it", false);
  }
}

void App::PanelPlots() {
  const ResultView* view = state_.view();
  const RobotModel* model = state_.model();
  if (!show_plots_ || !view || !model) return;
  // Until the user picks one, the joint plots show the joint that moves most
  // in each new result (the G1's golf swing barely moves its first joint).
  if (!joint_plot_chosen_ && (view != auto_joint_view_ || view->revision != auto_joint_revision_) && !view->q.empty()) {
    auto_joint_view_ = view;
    auto_joint_revision_ = view->revision;
    float widest = -1.0f;
    for (int j = 0; j < static_cast<int>(view->q.size()); ++j) {
      if (view->q[j].empty()) continue;
      const auto [lo, hi] = std::minmax_element(view->q[j].begin(), view->q[j].end());
      if (*hi - *lo > widest + 1e-6f) {
        widest = *hi - *lo;
        joint_plot_ = j;
      }
    }
  }
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  const float h = static_cast<float>(plots_height_);
  ImGui::SetNextWindowPos(ImVec2(vp->Pos.x + viewport_.x(), vp->Pos.y + vp->Size.y - h));
  ImGui::SetNextWindowSize(ImVec2(static_cast<float>(viewport_.width()), h));
  ImGui::Begin("Plots", &show_plots_, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                                          ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoScrollbar |
                                          ImGuiWindowFlags_NoScrollWithMouse);  // the wheel zooms a plot
  const float plot_h = h - 62;
  const float col = (ImGui::GetContentRegionAvail().x - 24) / 4.0f;
  ImGui::BeginGroup();
  const bool clearance = !view->clearance_mm.empty();
  if (clearance && clearance_plot_) {
    PlotClearance(*view, col, plot_h);
  } else if (phase_plane_) {
    PlotPhasePlane(*view, *model, col, plot_h);
  } else if (!view->s.empty()) {
    // Tip speed along the normalized path, desired vs executed (paper Fig. 6).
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
                         IM_COL32(80, 170, 255, 255), 1.5f, false, "robot"}},
             ImVec2(col, plot_h), "s", (SpeedPointName() + " speed (m/s)").c_str(), -1e30f, &clipped_,
             "speed (m/s)");
  }
  ImGui::EndGroup();
  PlotJoint(*view, *model, col, plot_h);
  if (clearance) {
    if (ImGui::Checkbox("clearance", &clearance_plot_) && clearance_plot_) phase_plane_ = false;
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("distance of the closest checked pair over time; the margin dashed");
    ImGui::SameLine();
  }
  if (ImGui::Checkbox("phase plane", &phase_plane_) && phase_plane_) clearance_plot_ = false;
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("path speed ds/dt against the velocity-limit curve; hover it for the binding limit");
  if (!phase_plane_ && !(clearance && clearance_plot_)) {
    ImGui::SameLine();
    ImGui::Checkbox("sketch's tempo", &speed_at_sketch_tempo_);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("the robot's speeds scaled to the sketch's duration");
  }
  // The joint controls start under the joint plots, or after the first
  // plot's controls when those are wider.
  const float start = ImGui::GetCursorPosX();
  ImGui::SameLine();
  if (ImGui::GetCursorPosX() < start + col + 16) ImGui::SameLine(start + col + 16);
  // Wide enough for the plotted joint's name (the plots' titles leave it
  // out where it does not fit), the checkbox after it on the next line if
  // the row has no room for both.
  const ImGuiStyle& style = ImGui::GetStyle();
  const float name_width = ImGui::CalcTextSize(model->DofName(joint_plot_).c_str()).x + ImGui::GetFrameHeight() +
                           2.0f * style.FramePadding.x;
  JointCombo(*model, std::max(std::clamp(col - 60.0f, 120.0f, 220.0f), name_width));
  const float right = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
  const float checkbox = ImGui::GetFrameHeight() + style.ItemInnerSpacing.x +
                         ImGui::CalcTextSize("acceleration and jerk").x;
  if (ImGui::GetItemRectMax().x + style.ItemSpacing.x + checkbox <= right) ImGui::SameLine();
  ImGui::Checkbox("acceleration and jerk", &joint_derivatives_);
  if (ImGui::GetItemRectMax().x > right + 0.5f) clipped_.push_back("the plots' controls run past the window's edge");
  ImGui::End();
}

// The plotted joint, chosen from a list filtered by what is typed (29 joints on the G1).
void App::JointCombo(const RobotModel& model, float width) {
  ImGui::SetNextItemWidth(width);
  if (ImGui::BeginCombo("joint", model.DofName(joint_plot_).c_str(), ImGuiComboFlags_HeightLarge)) {
    if (ImGui::IsWindowAppearing()) {
      joint_filter_[0] = '\0';
      ImGui::SetKeyboardFocusHere();
    }
    ImGui::SetNextItemWidth(-1);
    // Enter takes the first joint that matches.
    const bool enter = ImGui::InputTextWithHint("##filter", "type to filter, Enter takes the first", joint_filter_,
                                                sizeof(joint_filter_), ImGuiInputTextFlags_EnterReturnsTrue);
    std::string filter = joint_filter_;
    std::transform(filter.begin(), filter.end(), filter.begin(), [](unsigned char c) { return std::tolower(c); });
    bool taken = false;
    for (int j = 0; j < model.nq(); ++j) {
      std::string name = model.DofName(j);
      std::string lower = name;
      std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
      if (!filter.empty() && lower.find(filter) == std::string::npos) continue;
      if (ImGui::Selectable(name.c_str(), j == joint_plot_) || (enter && !taken)) {
        joint_plot_ = j;
        joint_plot_chosen_ = true;
        taken = true;
      }
    }
    if (enter) ImGui::CloseCurrentPopup();
    ImGui::EndCombo();
  }
  RememberWidget("joint");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("limits dashed; the vertical line is the playback time");
}

// The point whose speed the first plot shows (the active one, or the first drawn).
std::string App::SpeedPointName() const {
  const Document& doc = state_.doc();
  const RobotModel* model = state_.model();
  int k = doc.active_point;
  if (k < 0 || k >= static_cast<int>(doc.points.size()) || !doc.points[k].drawn()) {
    k = -1;
    for (int i = 0; i < static_cast<int>(doc.points.size()) && k < 0; ++i) k = doc.points[i].drawn() ? i : -1;
  }
  if (!model || k < 0) return "point";
  return model->links()[doc.points[k].point.link].name;
}

// One joint against time: position, velocity and torque, or acceleration,
// jerk and torque; limits dashed.
void App::PlotJoint(const ResultView& view, const RobotModel& model, float width, float height) {
  const ImVec2 size(width, height);
  joint_plot_ = std::clamp(joint_plot_, 0, std::max(0, model.nq() - 1));
  const int j = joint_plot_;
  const DofLimits& l = model.limits()[j];
  const float now = static_cast<float>(playback_.Shown(view.result.trajectory.duration()));
  const auto limit = [&](double value) {
    const float v = static_cast<float>(value);
    return PlotSeries{"", {view.t.front(), view.t.back()}, {v, v}, IM_COL32(255, 90, 90, 200), 1.0f, true};
  };
  const auto with_limits = [&](std::vector<float> y, ImU32 color, double bound) {
    std::vector<PlotSeries> out = {PlotSeries{"", view.t, std::move(y), color}};
    if (std::isfinite(bound)) {
      out.push_back(limit(bound));
      out.push_back(limit(-bound));
    }
    return out;
  };
  const std::string joint = model.DofName(j);
  std::vector<PlotSeries> q = {PlotSeries{"", view.t, view.q[j], IM_COL32(120, 220, 120, 255)}};
  if (std::isfinite(l.lower)) q.push_back(limit(l.lower));
  if (std::isfinite(l.upper)) q.push_back(limit(l.upper));
  const bool jerk = !view.qddd.empty();
  // Titles are the joint's name and the quantity; where that does not fit,
  // the quantity (or its short form) alone: the joint combo below names it.
  struct Plot {
    const char* id;
    std::vector<PlotSeries> series;
    std::string quantity;
    bool show;
    std::string shorter = "";
  };
  std::vector<Plot> plots;
  if (joint_derivatives_) {
    plots.push_back({"qdd", with_limits(view.qdd[j], IM_COL32(120, 220, 200, 255), l.acceleration), "acceleration",
                     true});
    if (jerk) {
      plots.push_back({"qddd", with_limits(view.qddd[j], IM_COL32(240, 110, 240, 255), l.jerk), "jerk", true});
    } else {
      plots.push_back({"qddd", {}, "jerk (unbounded: constant-acceleration timing)", true, "jerk (unbounded)"});
    }
  } else {
    plots.push_back({"q", q, "position", true});
    plots.push_back({"qd", with_limits(view.qd[j], IM_COL32(240, 200, 90, 255), l.velocity), "velocity", true});
  }
  plots.push_back({"tau", with_limits(view.tau[j], IM_COL32(220, 120, 240, 255), l.effort), "torque",
                   model.has_inertials()});
  for (const Plot& p : plots) {
    if (!p.show) continue;
    ImGui::SameLine();
    ImGui::BeginGroup();
    DrawPlot(p.id, p.series, size, "t (s)", (joint + " " + p.quantity).c_str(), now, &clipped_,
             (p.shorter.empty() ? p.quantity : p.shorter).c_str());
    ImGui::EndGroup();
  }
}

// The closest checked pair's distance against time, the margin dashed; the
// title names the pair at the playback time.
void App::PlotClearance(const ResultView& view, float width, float height) {
  const float now = static_cast<float>(playback_.Shown(view.result.trajectory.duration()));
  size_t k = 0;
  while (k + 1 < view.t.size() && view.t[k + 1] <= now) ++k;
  const int name = k < view.clearance_pair.size() ? view.clearance_pair[k] : -1;
  char title[160];
  std::snprintf(title, sizeof(title), "closest (mm): %s", name >= 0 ? view.clearance_names[name].c_str() : "none");
  std::vector<float> shown = view.clearance_mm;
  for (float& v : shown) v = std::isfinite(v) ? v : 0.0f;
  const float m = view.margin_mm;
  DrawPlot("clearance",
           {PlotSeries{"margin", {view.t.front(), view.t.back()}, {m, m}, IM_COL32(255, 90, 90, 220), 1.0f, true},
            PlotSeries{"", view.t, std::move(shown), IM_COL32(120, 200, 255, 255)}},
           ImVec2(width, height), "t (s)", title, now, &clipped_);
}

// The phase plane: path speed sd(s) under the velocity-limit curve, with the
// binding limit under the mouse.
void App::PlotPhasePlane(const ResultView& view, const RobotModel& model, float width, float height) {
  const ImVec2 size(width, height);
  if (view.binding.empty()) return;
  std::vector<float> s, sd, limit;
  float top = 0.0f;
  for (const BindingPoint& p : view.binding) top = std::max(top, static_cast<float>(p.sd));
  for (const BindingPoint& p : view.binding) {
    s.push_back(static_cast<float>(p.s));
    sd.push_back(static_cast<float>(p.sd));
    // The curve can be far above the motion (or infinite where the path stops): clip it for the plot.
    limit.push_back(static_cast<float>(std::min(p.sd_max, 2.0 * std::max(1e-6f, top))));
  }
  DrawPlot("phase",
           {PlotSeries{"velocity limit", s, limit, IM_COL32(255, 90, 90, 220), 1.5f, true},
            PlotSeries{"path speed", s, sd, IM_COL32(80, 170, 255, 255)}},
           size, "s", "phase plane: ds/dt", -1e30f, &clipped_);
  if (!ImGui::IsItemHovered()) return;
  // The same geometry as DrawPlot: a 44 px margin on the left, 4 on the right.
  const ImVec2 min = ImGui::GetItemRectMin(), max = ImGui::GetItemRectMax();
  const float u = (ImGui::GetIO().MousePos.x - (min.x + 44.0f)) / std::max(1.0f, max.x - 4.0f - (min.x + 44.0f));
  const double at = std::clamp(static_cast<double>(u), 0.0, 1.0) * (s.back() - s.front()) + s.front();
  const auto it = std::lower_bound(view.binding.begin(), view.binding.end(), at,
                                   [](const BindingPoint& p, double value) { return p.s < value; });
  const BindingPoint& p = it == view.binding.end() ? view.binding.back() : *it;
  const std::string who = p.joint >= 0 && p.joint < model.nq() ? " of " + model.DofName(p.joint) : "";
  ImGui::SetTooltip("s = %.3f, t = %.2f s: %s%s binds (%.3f of its limit)\nds/dt %.4g, velocity-limit curve %.4g",
                    p.s, p.t, LimitKindName(p.kind), who.c_str(), p.ratio, p.sd, p.sd_max);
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
  // Named for the point(s) it colours; without a stroke there is no speed to show.
  const Document& doc = state_.doc();
  const bool any_stroke = std::any_of(doc.points.begin(), doc.points.end(),
                                      [](const MimicTarget& p) { return p.stroke.size() >= 2; });
  if (any_stroke && vmax > 0.0) {
    for (int i = 0; i < 200; ++i) {
      dl->AddRectFilled(ImVec2(lx + i, ly), ImVec2(lx + i + 1, ly + 10), ToU32(SpeedColor(i / 199.0)));
    }
    char buf[96];
    dl->AddText(ImVec2(lx, ly + 12), IM_COL32(220, 220, 220, 255), "0");
    std::snprintf(buf, sizeof(buf), "%.2f m/s", vmax);
    const float tw = ImGui::CalcTextSize(buf).x;
    dl->AddText(ImVec2(lx + 200 - tw, ly + 12), IM_COL32(220, 220, 220, 255), buf);
    std::string label = "speed of the points";
    if (doc.points.size() == 1 && state_.model()) {
      const int link = doc.points[0].point.link;
      if (link >= 0 && link < static_cast<int>(state_.model()->links().size())) {
        label = state_.model()->links()[link].name + " speed";
      }
    }
    if (color_by_binding_) label += " (sketch)";
    const float lw = ImGui::CalcTextSize(label.c_str()).x;
    dl->AddText(ImVec2(lx + std::max(0.0f, 100 - 0.5f * lw), ly - 16), IM_COL32(200, 200, 200, 255), label.c_str());
  }
  if (color_by_binding_ && view) {
    // The executed path's colours: the limit that binds there.
    float by = ly - 40;
    for (const LimitKind kind : {LimitKind::kTorque, LimitKind::kJerk, LimitKind::kAcceleration, LimitKind::kVelocity,
                                 LimitKind::kNone}) {
      dl->AddRectFilled(ImVec2(lx, by), ImVec2(lx + 18, by + 10), ToU32(BindingColor(kind)));
      dl->AddText(ImVec2(lx + 24, by - 3), IM_COL32(220, 220, 220, 255),
                  kind == LimitKind::kNone ? "no limit binds" : LimitKindName(kind));
      by -= 16;
    }
    dl->AddText(ImVec2(lx, by - 2), IM_COL32(200, 200, 200, 255), "executed path: binding limit");
  }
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
    top = playback_.Readout(view->result.trajectory.duration(), view->result.metrics.sketch_duration);
  }
  dl->AddText(ImVec2(x0 + 12, vp->Pos.y + 10), IM_COL32(235, 235, 235, 255), top.c_str());
  // F3: how long a frame takes (real time) and how long the last edit waited
  // for its result.
  const double real = SteadySeconds();
  if (last_frame_real_ >= 0.0) frame_ms_ = 0.9 * frame_ms_ + 0.1 * 1e3 * (real - last_frame_real_);
  last_frame_real_ = real;
  if (show_timings_) {
    char timing[200];
    const SolveMetrics* m = view ? &view->result.metrics : nullptr;
    std::snprintf(timing, sizeof(timing),
                  "frame %.1f ms (%.0f fps)\nsolve %.0f ms (path %.0f, timing %.0f)\nedit to preview %.0f ms, to result %.0f ms%s",
                  frame_ms_, frame_ms_ > 0.0 ? 1e3 / frame_ms_ : 0.0, m ? m->total_ms : 0.0, m ? m->geometric_ms : 0.0,
                  m ? m->timing_ms : 0.0, state_.preview_latency_ms(), state_.latency_ms(),
                  m && m->geometric_grown ? "\npath grown from its fits while drawn" : "");
    const float tw = ImGui::CalcTextSize(timing).x;
    dl->AddText(ImVec2(x0 + w - tw - 12, vp->Pos.y + 10), IM_COL32(235, 235, 160, 255), timing);
  }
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
  ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + 0.7f * w);  // window-local: at most 70 % of the viewport wide
  ImGui::PushStyleColor(ImGuiCol_Text, error ? ImVec4(1.0f, 0.45f, 0.4f, 1) : ImVec4(1.0f, 0.85f, 0.4f, 1));
  ImGui::TextUnformatted(text.c_str());
  ImGui::PopStyleColor();
  ImGui::PopTextWrapPos();
  if (ImGui::SmallButton("dismiss")) message_.clear();
  ImGui::SameLine();
  if (ImGui::SmallButton("log (F4)")) show_message_log_ = true;
  ImGui::End();
}

// [SECTION] Message log (F4)

void App::PanelMessageLog() {
  if (!show_message_log_) return;
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(ImVec2(vp->Pos.x + viewport_.x() + 40, vp->Pos.y + 60), ImGuiCond_Appearing);
  ImGui::SetNextWindowSize(ImVec2(std::min(640.0f, vp->Size.x * 0.6f), std::min(360.0f, vp->Size.y * 0.5f)),
                           ImGuiCond_Appearing);
  if (ImGui::Begin("Messages (F4)", &show_message_log_, ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoCollapse)) {
    if (message_log_.empty()) ImGui::TextDisabled("no messages yet");
    for (const LoggedMessage& m : message_log_) {
      ImGui::TextDisabled("%7.1f s", m.time);
      ImGui::SameLine();
      ImGui::PushStyleColor(ImGuiCol_Text, m.error ? ImVec4(1.0f, 0.45f, 0.4f, 1) : ImVec4(0.9f, 0.9f, 0.9f, 1));
      ImGui::TextWrapped("%s", m.text.c_str());
      ImGui::PopStyleColor();
    }
    if (ImGui::GetScrollY() >= ImGui::GetScrollMaxY()) ImGui::SetScrollHereY(1.0f);  // follow the newest
  }
  ImGui::End();
}

// [SECTION] Shortcut list (F1)

void App::PanelShortcuts() {
  if (!show_shortcuts_) return;
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(ImVec2(vp->Pos.x + viewport_.x() + 20, vp->Pos.y + 40), ImGuiCond_Appearing);
  if (ImGui::Begin("Shortcuts (F1)", &show_shortcuts_,
                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_AlwaysAutoResize)) {
    if (ImGui::BeginTable("shortcuts", 2, ImGuiTableFlags_SizingFixedFit | ImGuiTableFlags_RowBg)) {
      for (const Shortcut& s : kShortcuts) {
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextColored(ImVec4(1.0f, 0.85f, 0.4f, 1.0f), "%s", s.keys);
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(s.action);
      }
      ImGui::EndTable();
    }
  }
  ImGui::End();
}

}  // namespace sketchmimic::ui
