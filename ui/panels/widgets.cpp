#include <imgui.h>
#include <imgui_internal.h>

#include <cfloat>
#include <cstdlib>

#include "panels/widgets.hpp"
#include "core/text.hpp"

namespace sketchmimic::ui {

bool Widgets::PanelHeader(const char* label, bool default_open) {
  if (open_all_panels_) ImGui::SetNextItemOpen(true);
  return ImGui::CollapsingHeader(label, default_open ? ImGuiTreeNodeFlags_DefaultOpen : 0);
}

bool Widgets::FlowButton(const char* label, bool first, bool small) {
  if (!first) {
    const ImGuiStyle& style = ImGui::GetStyle();
    const float width = ImGui::CalcTextSize(label, nullptr, true).x + 2.0f * (small ? 0.0f : style.FramePadding.x);
    const float right = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
    if (ImGui::GetItemRectMax().x + style.ItemSpacing.x + width <= right) ImGui::SameLine();
  }
  return small ? ImGui::SmallButton(label) : ImGui::Button(label);
}

const char* Widgets::FitCombo(const char* label, const char* preview, std::string& storage) {
  const ImGuiStyle& style = ImGui::GetStyle();
  const auto room = [&] { return ImGui::CalcItemWidth() - ImGui::GetFrameHeight() - 2.0f * style.FramePadding.x; };
  const float width = ImGui::CalcTextSize(preview).x;
  if (width <= room()) return label;
  ImGui::TextUnformatted(label);
  ImGui::SetNextItemWidth(-FLT_MIN);
  if (width > room()) clipped_.push_back(std::string(label) + ": '" + preview + "' is cut off");
  storage = std::string("##") + label;
  return storage.c_str();
}

Widgets::SliderEdit Widgets::EditSlider(const char* label, double& value, float lo, float hi, const char* format,
                                        int flags, double scale) {
  const ImGuiIO& io = ImGui::GetIO();
  const double now = ImGui::GetTime();
  const ImGuiID id = ImGui::GetID(label);
  SliderEdit out;
  if (clicks_.type_into == id) {
    ImGui::SetKeyboardFocusHere();
    clicks_.type_into = 0;
  }
  const double before = value;
  float v = static_cast<float>(value * scale);
  const bool edited = ImGui::SliderFloat(label, &v, lo, hi, format, flags);
  const bool typing = ImGui::TempInputIsActive(ImGui::GetItemID());
  const bool was_typing = clicks_.typing == id;
  if (typing) {
    clicks_.typing = id;
  } else if (was_typing && !ImGui::IsItemActive()) {
    clicks_.typing = 0;
  }
  if (ImGui::IsItemActivated() && !typing) {
    if (clicks_.pressed != id || now - clicks_.pressed_time > io.MouseDoubleClickTime) clicks_.pressed_value = before;
    clicks_.pressed = id;
    clicks_.pressed_time = now;
  }
  if (edited) {
    // A float's 7 digits, as the decimal they print as: "0.8" typed is 0.8 in
    // the document and the scene file, not 0.800000011920929.
    value = std::strtod(StrFormat("%.7g", static_cast<double>(v)).c_str(), nullptr) / scale;
    out.moved = ImGui::IsItemActive() && !typing && ImGui::IsMouseDragging(ImGuiMouseButton_Left);
  }
  if (!typing && ImGui::IsItemHovered() && ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left) &&
      clicks_.pressed == id) {
    value = clicks_.pressed_value;  // the two clicks' jump, taken back
    if (clicks_.pending == id) clicks_.pending = 0;
    clicks_.type_into = id;
  } else if (ImGui::IsItemDeactivatedAfterEdit()) {
    constexpr float kClick = 3.0f;  // px the pointer may move in a click
    if (!typing && !was_typing && io.MouseDragMaxDistanceSqr[0] <= kClick * kClick) {
      clicks_.pending = id;
      clicks_.pending_until = now + io.MouseDoubleClickTime;
    } else {
      out.committed = true;
    }
  }
  Remember(label);
  return out;
}

void Widgets::CommitPendingClick(EditorState& state) {
  // A click's value, once no second click came (even with the panel closed since).
  if (clicks_.pending != 0 && ImGui::GetTime() >= clicks_.pending_until) {
    clicks_.pending = 0;
    state.CommitEdit();
  }
}

void Widgets::Remember(const char* label) {
  const ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
  rects_[label] = Eigen::Vector4d(lo.x, lo.y, hi.x, hi.y);
}

bool Widgets::Rect(const std::string& prefix, Eigen::Vector4d* rect) const {
  auto it = rects_.lower_bound(prefix);
  if (it == rects_.end() || it->first.rfind(prefix, 0) != 0) return false;
  *rect = it->second;
  return true;
}

}  // namespace sketchmimic::ui
