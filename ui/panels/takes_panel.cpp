// Takes (issue 27, item 10): several strokes kept for the active point. New
// take keeps the stroke (with its pins) and goes on with a copy to redraw or
// edit; a click on a take makes it the one solved and shown; "compare" shows
// another take's result beside it (a ghost robot and its path in the
// viewport, its figures here). Each change is one undo step.
#include <imgui.h>

#include <cmath>
#include <string>

#include "core/text.hpp"
#include "panels/panels.hpp"

namespace sketchmimic::ui {

namespace {

// Duration, J and RMS of the shown and the compared take, side by side.
void CompareTable(const std::string& shown_name, const ResultView& shown, const std::string& other_name,
                  const ResultView& other) {
  if (!ImGui::BeginTable("takes compared", 3, ImGuiTableFlags_SizingStretchProp)) return;
  ImGui::TableSetupColumn("");
  ImGui::TableSetupColumn(shown_name.c_str());
  ImGui::TableSetupColumn(other_name.c_str());
  ImGui::TableHeadersRow();
  const SolveMetrics& a = shown.result.metrics;
  const SolveMetrics& b = other.result.metrics;
  const auto row = [](const char* name, const char* fmt, double x, double y) {
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(name);
    ImGui::TableNextColumn();
    ImGui::Text(fmt, x);
    ImGui::TableNextColumn();
    ImGui::Text(fmt, y);
  };
  row("duration", "%.3f s", a.duration, b.duration);
  row("J", "%.4g", a.objective, b.objective);
  row("RMS", "%.1f mm", 1e3 * std::sqrt(a.geometric_mse), 1e3 * std::sqrt(b.geometric_mse));
  row("temporal", "%.3g s^2", a.temporal_mse, b.temporal_mse);
  ImGui::EndTable();
}

}  // namespace

void PanelTakes(const PanelContext& ctx) {
  if (!ctx.widgets.PanelHeader("Takes", false)) return;
  EditorState& state = ctx.state;
  const Document& doc = state.doc();
  const int active = doc.active_point;
  if (active < 0 || active >= static_cast<int>(doc.points.size()) || !doc.points[active].drawn()) {
    ImGui::TextDisabled("draw a stroke to keep takes of it");
    return;
  }
  const std::vector<int> own = doc.TakesOf(active);
  ImGui::BeginDisabled(static_cast<int>(own.size()) >= kMaxTakes);
  if (ctx.widgets.FlowButton("New take", true)) {
    if (state.NewTake()) {
      const std::vector<int> now = state.doc().TakesOf(active);
      ctx.messages.Set("kept " + state.doc().takes[now[now.size() - 2]].name + "; " +
                           state.doc().takes[now.back()].name +
                           " starts as a copy: draw or edit it (Ctrl+Z takes it back)",
                       false);
    }
  }
  ctx.widgets.Remember("new take");
  ImGui::EndDisabled();
  if (own.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    ImGui::TextWrapped("one stroke: New take keeps it and starts another to compare with");
    ImGui::PopStyleColor();
    return;
  }
  int use = -1, remove = -1, compare = -2;
  const int compared = state.compare_take();
  for (int k : own) {
    const StrokeTake& take = doc.takes[k];
    ImGui::PushID(k);
    if (ImGui::RadioButton(take.name.c_str(), take.active) && !take.active) use = k;
    ctx.widgets.Remember(("take " + take.name).c_str());
    if (ImGui::IsItemHovered()) ImGui::SetTooltip(take.active ? "the take solved and shown" : "solve and show this take");
    ImGui::SameLine();
    if (take.active) {
      ImGui::TextDisabled("shown");
    } else {
      bool on = compared == k;
      if (ImGui::Checkbox("compare", &on)) compare = on ? k : -1;
      ctx.widgets.Remember(("compare " + take.name).c_str());
    }
    ImGui::SameLine();
    if (ImGui::SmallButton("x")) remove = k;
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("delete this take");
    ImGui::PopID();
  }
  if (compared >= 0) {
    const ResultView* shown = state.view();
    const ResultView* other = state.compare_view();
    const int a = doc.ActiveTake(active);
    if (shown && other && a >= 0) {
      CompareTable(doc.takes[a].name, *shown, doc.takes[compared].name, *other);
    } else if (!state.compare_message().empty()) {
      ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1, 0.45f, 0.4f, 1));
      ImGui::TextWrapped("%s: %s", doc.takes[compared].name.c_str(), state.compare_message().c_str());
      ImGui::PopStyleColor();
    } else {
      ImGui::TextDisabled("solving %s to compare...", doc.takes[compared].name.c_str());
    }
  }
  // Edits after the list: each changes doc().takes.
  if (compare != -2) state.CompareTake(compare);
  if (use >= 0) {
    const std::string name = doc.takes[use].name;
    state.UseTake(use);
    ctx.messages.Set(name + " is shown" + (state.has_current_result() ? " (solved before)" : ": solving it"), false);
  } else if (remove >= 0) {
    const std::string name = doc.takes[remove].name;
    state.DeleteTake(remove);
    ctx.messages.Set("deleted " + name + " (Ctrl+Z brings it back)", false);
  }
}

}  // namespace sketchmimic::ui
