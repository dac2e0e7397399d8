// The editor's views beside the sidebar: the View panel, the plots under the
// viewport, the message log (F4) and the shortcut list (F1).
#include <imgui.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

#include "panels/panels.hpp"
#include "panels/colors.hpp"
#include "panels/plots.hpp"
#include "platform/shortcuts.hpp"

namespace sketchmimic::ui {

namespace {

// The plotted joint, chosen from a list filtered by what is typed (29 joints on the G1).
void JointCombo(const PanelContext& ctx, const RobotModel& model, float width) {
  ImGui::SetNextItemWidth(width);
  if (ImGui::BeginCombo("joint", model.DofName(ctx.view.joint_plot).c_str(), ImGuiComboFlags_HeightLarge)) {
    if (ImGui::IsWindowAppearing()) {
      ctx.memory.joint_filter[0] = '\0';
      ImGui::SetKeyboardFocusHere();
    }
    ImGui::SetNextItemWidth(-1);
    // Enter takes the first joint that matches.
    const bool enter = ImGui::InputTextWithHint("##filter", "type to filter, Enter takes the first", ctx.memory.joint_filter,
                                                sizeof(ctx.memory.joint_filter), ImGuiInputTextFlags_EnterReturnsTrue);
    std::string filter = ctx.memory.joint_filter;
    std::transform(filter.begin(), filter.end(), filter.begin(), [](unsigned char c) { return std::tolower(c); });
    bool taken = false;
    for (int j = 0; j < model.nq(); ++j) {
      std::string name = model.DofName(j);
      std::string lower = name;
      std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
      if (!filter.empty() && lower.find(filter) == std::string::npos) continue;
      if (ImGui::Selectable(name.c_str(), j == ctx.view.joint_plot) || (enter && !taken)) {
        ctx.view.joint_plot = j;
        ctx.view.joint_plot_chosen = true;
        taken = true;
      }
    }
    if (enter) ImGui::CloseCurrentPopup();
    ImGui::EndCombo();
  }
  ctx.widgets.Remember("joint");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("limits dashed; the vertical line is the playback time");
}

// The point whose speed the first plot shows (the active one, or the first drawn).
std::string SpeedPointName(const PanelContext& ctx) {
  const Document& doc = ctx.state.doc();
  const RobotModel* model = ctx.state.model();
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
void PlotJoint(const PanelContext& ctx, const ResultView& view, const RobotModel& model, float width, float height) {
  const ImVec2 size(width, height);
  ctx.view.joint_plot = std::clamp(ctx.view.joint_plot, 0, std::max(0, model.nq() - 1));
  const int j = ctx.view.joint_plot;
  const DofLimits& l = model.limits()[j];
  const float now = static_cast<float>(ctx.playback.Shown(view.result.trajectory.duration()));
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
  if (ctx.view.joint_derivatives) {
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
  // The replay in MuJoCo: planned minus simulated (mrad or mm), the
  // threshold dashed once the error comes near it (else it would flatten the curve).
  const ReplayView* replay = ctx.state.replay();
  if (replay && j < static_cast<int>(replay->error.size())) {
    std::vector<float> milli = replay->error[j];
    float worst = 0.0f;
    for (float& v : milli) {
      v *= 1e3f;
      worst = std::max(worst, std::abs(v));
    }
    std::vector<PlotSeries> series = {PlotSeries{"", replay->t, std::move(milli), IM_COL32(120, 200, 255, 255)}};
    const float bound = static_cast<float>(1e3 * replay->report.thresholds.max_error);
    if (worst > 0.5f * bound) {
      for (float v : {bound, -bound}) {
        series.push_back(PlotSeries{"", {replay->t.front(), replay->t.back()}, {v, v}, IM_COL32(255, 90, 90, 200), 1.0f,
                                    true});
      }
    }
    plots.push_back({"tracking", std::move(series), "tracking error (m" + std::string(model.bodies()[j + 1].type ==
                                                                                           JointType::kPrismatic
                                                                                       ? "m)"
                                                                                       : "rad)"),
                     true, "tracking (MuJoCo)"});
  }
  for (const Plot& p : plots) {
    if (!p.show) continue;
    ImGui::SameLine();
    ImGui::BeginGroup();
    DrawPlot(p.id, p.series, size, "t (s)", (joint + " " + p.quantity).c_str(), now, &ctx.widgets.clipped(),
             (p.shorter.empty() ? p.quantity : p.shorter).c_str());
    ImGui::EndGroup();
  }
}

// The closest checked pair's distance against time, the margin dashed; the
// title names the pair at the playback time.
void PlotClearance(const PanelContext& ctx, const ResultView& view, float width, float height) {
  const float now = static_cast<float>(ctx.playback.Shown(view.result.trajectory.duration()));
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
           ImVec2(width, height), "t (s)", title, now, &ctx.widgets.clipped());
}

// A standing robot's balance against time: how far inside the polygon the
// ZMP keeps (shrunk by the stance's margin: 0 is its edge, dashed red; the
// support polygon's own edge is dashed below), and the resting centre of
// mass's distance beside it. The title reads the ZMP's at the playback time.
void PlotBalance(const PanelContext& ctx, const ResultView& view, float width, float height) {
  const float now = static_cast<float>(ctx.playback.Shown(view.result.trajectory.duration()));
  size_t k = 0;
  while (k + 1 < view.t.size() && view.t[k + 1] <= now) ++k;
  const float margin = static_cast<float>(1e3 * view.stance->settings.margin);
  // Where the plan would lift the feet the ZMP is undefined: drawn under the support polygon's edge.
  float low = -margin;
  for (const float v : view.zmp_margin_mm) low = std::isfinite(v) ? std::min(low, v) : low;
  std::vector<float> zmp = view.zmp_margin_mm;
  for (float& v : zmp) v = std::isfinite(v) ? v : low - 10.0f;
  char title[160];
  const float here = k < view.zmp_margin_mm.size() ? view.zmp_margin_mm[k] : 0.0f;
  if (std::isfinite(here)) {
    std::snprintf(title, sizeof(title), "ZMP margin %.0f mm", here);
  } else {
    std::snprintf(title, sizeof(title), "ZMP: the feet lift");
  }
  const float t0 = view.t.front(), t1 = view.t.back();
  DrawPlot("balance",
           {PlotSeries{"limit", {t0, t1}, {0.0f, 0.0f}, IM_COL32(255, 90, 90, 220), 1.0f, true},
            PlotSeries{"soles' edge", {t0, t1}, {-margin, -margin}, IM_COL32(160, 160, 160, 200), 1.0f, true, "soles"},
            PlotSeries{"COM", view.t, view.com_margin_mm, IM_COL32(255, 140, 205, 255)},
            PlotSeries{"ZMP", view.t, std::move(zmp), IM_COL32(40, 215, 215, 255)}},
           ImVec2(width, height), "t (s)", title, now, &ctx.widgets.clipped(), "ZMP (mm)");
}

// The phase plane: path speed sd(s) under the velocity-limit curve, with the
// binding limit under the mouse.
void PlotPhasePlane(const PanelContext& ctx, const ResultView& view, const RobotModel& model, float width, float height) {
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
           size, "s", "phase plane: ds/dt", -1e30f, &ctx.widgets.clipped());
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

}  // namespace

// [SECTION] Plots

// Plots, the view presets (as the 1, 3, 7, 9 and 5 keys), the projection and the onion skin.
void PanelView(const PanelContext& ctx) {
  if (!ctx.widgets.PanelHeader("View", false)) return;
  ImGui::Checkbox("plots", &ctx.view.show_plots);
  const std::pair<const char*, Viewport::Preset> presets[] = {{"Front (1)", Viewport::Preset::kFront},
                                                              {"Side (3)", Viewport::Preset::kSide},
                                                              {"Top (7)", Viewport::Preset::kTop},
                                                              {"Plane (9)", Viewport::Preset::kPlane}};
  for (size_t i = 0; i < std::size(presets); ++i) {
    if (ctx.widgets.FlowButton(presets[i].first, i == 0)) ViewPreset(ctx, presets[i].second);
  }
  ImGui::Checkbox("orthographic (5)", &ctx.viewport.camera.orthographic);
  ImGui::Checkbox("onion skin", &ctx.view.onion_skin);
  if (ctx.view.onion_skin) {
    ImGui::SameLine();
    ImGui::SetNextItemWidth(90);
    ImGui::SliderInt("poses", &ctx.view.onion_poses, 2, 24);
  }
  if (ctx.state.doc().collision.stance.enabled()) {
    ImGui::Checkbox("balance", &ctx.view.show_balance);
    if (ImGui::IsItemHovered()) {
      ImGui::SetTooltip("the support polygon on the floor (dashed: shrunk by the margin), the centre of mass and the ZMP");
    }
  }
}

void ViewPreset(const PanelContext& ctx, Viewport::Preset preset) {
  if (!ctx.viewport.ViewFrom(preset, ctx.state.doc().plane)) {
    ctx.messages.Set("the drawing plane faces the camera: choose XY, XZ or YZ (Mimicked points) to view along it", false);
  }
}

void PanelPlots(const PanelContext& ctx, float height) {
  const ResultView* view = ctx.state.view();
  const RobotModel* model = ctx.state.model();
  if (!ctx.view.show_plots || !view || !model || view->q.empty()) return;  // no joint samples: nothing to plot
  // Until the user picks one, the joint plots show the joint that moves most
  // in each new result (the G1's golf swing barely moves its first joint).
  if (!ctx.view.joint_plot_chosen && (view != ctx.memory.auto_joint_view || view->revision != ctx.memory.auto_joint_revision) && !view->q.empty()) {
    ctx.memory.auto_joint_view = view;
    ctx.memory.auto_joint_revision = view->revision;
    float widest = -1.0f;
    for (int j = 0; j < static_cast<int>(view->q.size()); ++j) {
      if (view->q[j].empty()) continue;
      const auto [lo, hi] = std::minmax_element(view->q[j].begin(), view->q[j].end());
      if (*hi - *lo > widest + 1e-6f) {
        widest = *hi - *lo;
        ctx.view.joint_plot = j;
      }
    }
  }
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  const float h = height;
  ImGui::SetNextWindowPos(ImVec2(vp->Pos.x + ctx.viewport.x(), vp->Pos.y + vp->Size.y - h));
  ImGui::SetNextWindowSize(ImVec2(static_cast<float>(ctx.viewport.width()), h));
  ImGui::Begin("Plots", &ctx.view.show_plots, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                                          ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoScrollbar |
                                          ImGuiWindowFlags_NoScrollWithMouse);  // the wheel zooms a plot
  const float plot_h = h - 62;
  const bool replayed = ctx.state.replay() != nullptr;  // a fifth column: the tracking error
  const float col = (ImGui::GetContentRegionAvail().x - (replayed ? 30 : 24)) / (replayed ? 5.0f : 4.0f);
  ImGui::BeginGroup();
  const bool clearance = !view->clearance_mm.empty();
  const bool balance = view->stance && !view->zmp_margin_mm.empty();
  if (balance && ctx.view.balance_plot) {
    PlotBalance(ctx, *view, col, plot_h);
  } else if (clearance && ctx.view.clearance_plot) {
    PlotClearance(ctx, *view, col, plot_h);
  } else if (ctx.view.phase_plane) {
    PlotPhasePlane(ctx, *view, *model, col, plot_h);
  } else if (!view->s.empty()) {
    // Tip speed along the normalized path, desired vs executed (paper Fig. 6).
    // At the sketch's tempo (executed speeds times t_f / T_f) the relative
    // timing the optimizer mimics is compared directly.
    std::vector<float> executed = view->speed_executed;
    const SolveMetrics& m = view->result.metrics;
    if (ctx.view.speed_at_sketch_tempo && m.sketch_duration > 0) {
      for (float& v : executed) v *= static_cast<float>(m.duration / m.sketch_duration);
    }
    DrawPlot("speed",
             {PlotSeries{"sketch", view->s, view->speed_desired, IM_COL32(230, 230, 230, 255)},
              PlotSeries{ctx.view.speed_at_sketch_tempo ? "robot, sketch tempo" : "robot", view->s, executed,
                         IM_COL32(80, 170, 255, 255), 1.5f, false, "robot"}},
             ImVec2(col, plot_h), "s", (SpeedPointName(ctx) + " speed (m/s)").c_str(), -1e30f, &ctx.widgets.clipped(),
             "speed (m/s)");
  }
  ImGui::EndGroup();
  PlotJoint(ctx, *view, *model, col, plot_h);
  // One first plot at a time: the speed unless one of these is ticked.
  bool first = true;
  const auto choice = [&](const char* label, bool& chosen, const char* tip) {
    if (!first) ImGui::SameLine();
    first = false;
    if (ImGui::Checkbox(label, &chosen) && chosen) {
      for (bool* other : {&ctx.view.balance_plot, &ctx.view.clearance_plot, &ctx.view.phase_plane}) {
        if (other != &chosen) *other = false;
      }
    }
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tip);
  };
  if (balance) choice("balance", ctx.view.balance_plot, "how far inside the support polygon, shrunk by the margin, the ZMP keeps");
  if (clearance) choice("clearance", ctx.view.clearance_plot, "distance of the closest checked pair over time; the margin dashed");
  choice("phase plane", ctx.view.phase_plane, "path speed ds/dt against the velocity-limit curve; hover it for the binding limit");
  if (!ctx.view.phase_plane && !(clearance && ctx.view.clearance_plot) && !(balance && ctx.view.balance_plot)) {
    ImGui::SameLine();
    ImGui::Checkbox("sketch's tempo", &ctx.view.speed_at_sketch_tempo);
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
  const float name_width = ImGui::CalcTextSize(model->DofName(ctx.view.joint_plot).c_str()).x + ImGui::GetFrameHeight() +
                           2.0f * style.FramePadding.x;
  JointCombo(ctx, *model, std::max(std::clamp(col - 60.0f, 120.0f, 220.0f), name_width));
  const float right = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
  const float checkbox = ImGui::GetFrameHeight() + style.ItemInnerSpacing.x +
                         ImGui::CalcTextSize("acceleration and jerk").x;
  if (ImGui::GetItemRectMax().x + style.ItemSpacing.x + checkbox <= right) ImGui::SameLine();
  ImGui::Checkbox("acceleration and jerk", &ctx.view.joint_derivatives);
  if (ImGui::GetItemRectMax().x > right + 0.5f) ctx.widgets.clipped().push_back("the plots' controls run past the window's edge");
  ImGui::End();
}

// [SECTION] Message log (F4)

void PanelMessageLog(const PanelContext& ctx) {
  if (!ctx.view.show_message_log) return;
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(ImVec2(vp->Pos.x + ctx.viewport.x() + 40, vp->Pos.y + 60), ImGuiCond_Appearing);
  ImGui::SetNextWindowSize(ImVec2(std::min(640.0f, vp->Size.x * 0.6f), std::min(360.0f, vp->Size.y * 0.5f)),
                           ImGuiCond_Appearing);
  if (ImGui::Begin("Messages (F4)", &ctx.view.show_message_log, ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoCollapse)) {
    if (ctx.messages.log().empty()) ImGui::TextDisabled("no messages yet");
    for (const MessageBoard::Logged& m : ctx.messages.log()) {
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

void PanelShortcuts(const PanelContext& ctx) {
  if (!ctx.view.show_shortcuts) return;
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(ImVec2(vp->Pos.x + ctx.viewport.x() + 20, vp->Pos.y + 40), ImGuiCond_Appearing);
  if (ImGui::Begin("Shortcuts (F1)", &ctx.view.show_shortcuts,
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
