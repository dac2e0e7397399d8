// Pose pins (issue 27, item 9): "the tip is here at 2.50 s". A pin is made
// at the playhead (the sample the result passes then, snapped to a beat when
// the grid is on), then its sample and time can be typed or dragged; each
// shows when the result passes it. Every change is one undo step and
// re-times the motion (stage 1's path is kept).
#include <imgui.h>

#include <algorithm>
#include <string>

#include "core/text.hpp"
#include "panels/panels.hpp"

namespace sketchmimic::ui {

void PinAtPlayhead(const PanelContext& ctx) {
  const ResultView* view = ctx.state.view();
  const double t = view ? ctx.playback.Shown(view->result.trajectory.duration()) : 0.0;
  auto pin = ctx.state.PinAt(t, ctx.memory.snap_pins);
  if (!pin.ok()) {
    ctx.messages.Set("cannot pin: " + pin.status().message(), true);
    return;
  }
  ctx.state.AddPin(*pin);
  ctx.messages.Set(StrFormat("pinned sample %d at %.3f s: the motion is re-timed to pass it then (Ctrl+Z takes it back)",
                             pin->sample, pin->time),
                   false);
}

void PanelPins(const PanelContext& ctx) {
  if (!ctx.widgets.PanelHeader("Pins", false)) return;
  EditorState& state = ctx.state;
  Document& doc = state.edit();
  const int active = doc.active_point;
  if (active < 0 || active >= static_cast<int>(doc.points.size()) || !doc.points[active].drawn()) {
    ImGui::TextDisabled("draw a stroke to pin it");
    return;
  }
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
  ImGui::TextWrapped("a pin makes the point pass a sample of its stroke at a time");
  ImGui::PopStyleColor();
  ImGui::BeginDisabled(state.view() == nullptr);
  if (ctx.widgets.FlowButton("Pin at playhead (P)", true)) PinAtPlayhead(ctx);
  ctx.widgets.Remember("pin at playhead");
  ImGui::EndDisabled();
  if (doc.audio.beats.on()) {
    ImGui::SameLine();
    ImGui::Checkbox("on the beat", &ctx.memory.snap_pins);
  }
  const int samples = static_cast<int>(doc.points[active].stroke.size());
  int remove = -1;
  bool commit = false;
  for (int i = 0; i < static_cast<int>(doc.pins.size()); ++i) {
    PosePin& pin = doc.pins[i];
    if (pin.target != active) continue;
    ImGui::PushID(i);
    ImGui::SetNextItemWidth(std::max(50.0f, ImGui::GetContentRegionAvail().x * 0.25f));
    if (ImGui::DragInt("##sample", &pin.sample, 0.25f, 1, samples - 1, "sample %d")) {
      pin.sample = std::clamp(pin.sample, 1, samples - 1);
    }
    commit |= ImGui::IsItemDeactivatedAfterEdit();
    ctx.widgets.Remember(StrFormat("pin %d sample", i).c_str());
    ImGui::SameLine();
    float time = static_cast<float>(pin.time);
    ImGui::SetNextItemWidth(std::max(50.0f, ImGui::GetContentRegionAvail().x * 0.35f));
    if (ImGui::DragFloat("##time", &time, 0.01f, 0.0f, 3600.0f, "%.3f s")) pin.time = std::max(0.0f, time);
    commit |= ImGui::IsItemDeactivatedAfterEdit();
    ctx.widgets.Remember(StrFormat("pin %d time", i).c_str());
    ImGui::SameLine();
    if (ImGui::SmallButton("x")) remove = i;
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("remove this pin");
    if (const PinOutcome* o = state.PinResult(i)) {
      if (o->met()) {
        ImGui::TextDisabled("  passed at %.3f s", o->achieved);
      } else {
        ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1, 0.45f, 0.4f, 1));
        ImGui::TextWrapped("  missed: passed at %.3f s%s", o->achieved,
                           o->earliest > pin.time + kPinTolerance
                               ? StrFormat(" (the limits allow %.3f s at the earliest)", o->earliest).c_str()
                               : "");
        ImGui::PopStyleColor();
      }
    }
    ImGui::PopID();
  }
  if (remove >= 0) {
    doc.pins.erase(doc.pins.begin() + remove);
    commit = true;
  }
  if (commit) state.CommitEdit();
}

}  // namespace sketchmimic::ui
