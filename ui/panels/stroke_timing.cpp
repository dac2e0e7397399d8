// Stroke editing in the sidebar (issue 14): the edit toggle and falloff, and
// a graph editor of the active stroke's arc length against time whose
// handles (at even shares of its length) are dragged sideways to re-time it.
#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <string>

#include "panels/panels.hpp"
#include "sketch/stroke_edit.hpp"

namespace sketchmimic::ui {

namespace {

void StrokeTimingEditor(const PanelContext& ctx, Document& doc) {
  constexpr int kHandles = 8;
  Sketch& stroke = doc.points[doc.active_point].stroke;
  const bool dragging = ctx.memory.retime.handle > 0;
  if (!dragging) {
    ctx.memory.retime.original = stroke;
    ctx.memory.retime.from = TimingHandles(stroke, kHandles);
    ctx.memory.retime.to = ctx.memory.retime.from;
  }
  const std::vector<double> arc = ArcLengths(ctx.memory.retime.original);
  const double length = arc.empty() ? 0.0 : arc.back();
  const double t0 = ctx.memory.retime.from.front(), t_end = std::max(ctx.memory.retime.from.back(), ctx.memory.retime.to.back());
  const double span = std::max(1e-3, 1.25 * (t_end - t0));
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
  ImGui::TextWrapped("arc length against time: drag a handle sideways");
  ImGui::PopStyleColor();
  const float width = std::max(120.0f, ImGui::GetContentRegionAvail().x), height = 110.0f;
  const ImVec2 lo = ImGui::GetCursorScreenPos();
  ImGui::InvisibleButton("##stroke_timing", ImVec2(width, height));
  ctx.widgets.Remember("stroke_timing");
  const ImVec2 hi(lo.x + width, lo.y + height);
  const auto px = [&](double t) { return lo.x + 6 + static_cast<float>((t - t0) / span) * (width - 12); };
  const auto py = [&](double l) { return hi.y - 6 - static_cast<float>(length > 0 ? l / length : 0.0) * (height - 12); };
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddRectFilled(lo, hi, IM_COL32(28, 30, 34, 255));
  dl->AddRect(lo, hi, IM_COL32(90, 92, 98, 255));
  // The curve as it is now (re-timed while a handle is dragged).
  // (A re-timed stroke has a sample more at each handle: its own arc lengths.)
  const Sketch shown = dragging ? RetimeStroke(ctx.memory.retime.original, ctx.memory.retime.from, ctx.memory.retime.to) : ctx.memory.retime.original;
  const std::vector<double> shown_arc = ArcLengths(shown);
  for (size_t k = 1; k < shown.size(); ++k) {
    dl->AddLine(ImVec2(px(shown.t[k - 1]), py(shown_arc[k - 1])), ImVec2(px(shown.t[k]), py(shown_arc[k])),
                IM_COL32(120, 200, 255, 255), 1.5f);
  }
  const ImGuiIO& io = ImGui::GetIO();
  int hovered = -1;
  for (int k = 1; k <= kHandles; ++k) {
    const ImVec2 c(px(ctx.memory.retime.to[k]), py(length * k / kHandles));
    const bool near = std::abs(io.MousePos.x - c.x) < 7 && std::abs(io.MousePos.y - c.y) < 7;
    if (near) hovered = k;
    dl->AddCircleFilled(c, k == ctx.memory.retime.handle || near ? 5.0f : 4.0f,
                        k == kHandles ? IM_COL32(255, 200, 90, 255) : IM_COL32(230, 230, 230, 255));
    ctx.widgets.Remember("stroke_handle " + std::to_string(k), Eigen::Vector4d(c.x - 2, c.y - 2, c.x + 2, c.y + 2));
  }
  if (ImGui::IsItemActivated() && hovered > 0) ctx.memory.retime.handle = hovered;
  if (ctx.memory.retime.handle > 0 && ImGui::IsItemActive()) {
    // Between its neighbours (the last handle sets the end: no neighbour after it).
    const int k = ctx.memory.retime.handle;
    const double t = t0 + (io.MousePos.x - lo.x - 6) / (width - 12) * span;
    const double lo_t = ctx.memory.retime.to[k - 1] + 0.02;
    const double hi_t = k == kHandles ? 1e9 : ctx.memory.retime.to[k + 1] - 0.02;
    ctx.memory.retime.to[k] = std::clamp(t, lo_t, std::max(lo_t, hi_t));
    stroke = RetimeStroke(ctx.memory.retime.original, ctx.memory.retime.from, ctx.memory.retime.to);
  }
  if (ctx.memory.retime.handle > 0 && !ImGui::IsItemActive()) {
    const bool changed = ctx.memory.retime.to != ctx.memory.retime.from;
    ctx.memory.retime.handle = 0;
    if (changed) {
      ctx.state.CommitEdit();  // a new timing: solved afresh
      ctx.messages.Set("re-timed the stroke of " + ctx.state.model()->links()[doc.points[doc.active_point].point.link].name +
                     " (Ctrl+Z takes it back)",
                 false);
    }
  }
  if (hovered > 0 && !dragging) {
    ImGui::SetTooltip("reaches %d/%d of its length at %.2f s: drag sideways to re-time%s", hovered, kHandles,
                      ctx.memory.retime.to[hovered] - t0, hovered == kHandles ? " (sets its end)" : "");
  }
  ImGui::TextDisabled("%.2f m in %.2f s", length, shown.duration());
}

}  // namespace

void PanelStrokeEditing(const PanelContext& ctx) {
  Document& doc = ctx.state.edit();
  if (doc.active_point < 0 || doc.active_point >= static_cast<int>(doc.points.size()) ||
      !doc.points[doc.active_point].drawn()) {
    ctx.viewport.edit_stroke = false;
    return;
  }
  ImGui::Checkbox("edit the active stroke (E)", &ctx.viewport.edit_stroke);
  if (ImGui::IsItemHovered()) {
    ImGui::SetTooltip("drag the stroke to move it (its timing kept); drag the handles below to re-time it");
  }
  if (!ctx.viewport.edit_stroke) return;
  float falloff = static_cast<float>(ctx.viewport.falloff);
  if (ImGui::SliderFloat("falloff (m)", &falloff, 0.0f, 1.0f, "%.2f")) ctx.viewport.falloff = falloff;
  StrokeTimingEditor(ctx, doc);
  // Timing clean-up: the speed along the stroke smoothed, the shape kept (one undo step).
  ImGui::SetNextItemWidth(std::max(60.0f, ImGui::GetContentRegionAvail().x * 0.4f));
  ImGui::SliderFloat("##smooth_timing", &ctx.memory.smooth_timing, 0.0f, 1.0f, "%.2f");
  ctx.widgets.Remember("smooth timing strength");
  ImGui::SameLine();
  if (ImGui::SmallButton("smooth timing")) SmoothActiveStrokeTiming(ctx.state, ctx.memory.smooth_timing);
  ctx.widgets.Remember("smooth timing");
  if (ImGui::IsItemHovered()) {
    ImGui::SetTooltip("evens out the stroke's speed (pauses, jerky drawing) without moving it; Ctrl+Z undoes it");
  }
}

bool SmoothActiveStrokeTiming(EditorState& state, double strength) {
  Document& doc = state.edit();
  if (doc.active_point < 0 || doc.active_point >= static_cast<int>(doc.points.size()) ||
      !doc.points[doc.active_point].drawn() || !(strength > 0.0)) {
    return false;
  }
  Sketch& stroke = doc.points[doc.active_point].stroke;
  stroke = SmoothStrokeTiming(stroke, strength);
  state.CommitEdit();
  return true;
}

}  // namespace sketchmimic::ui
