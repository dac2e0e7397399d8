// The viewport's overlay: the colour legend, the state line at the top, the
// hovered link, the frame timings (F3) and the message box.
#include <imgui.h>

#include <algorithm>
#include <cstdio>

#include "app/app.hpp"
#include "panels/colors.hpp"
#include "state/clock.hpp"

namespace sketchmimic::ui {

namespace {

ImU32 ToU32(const Eigen::Vector4f& c) { return ImGui::ColorConvertFloat4ToU32(ImVec4(c.x(), c.y(), c.z(), c.w())); }

}  // namespace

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
    if (view_.color_by_binding) label += " (sketch)";
    const float lw = ImGui::CalcTextSize(label.c_str()).x;
    dl->AddText(ImVec2(lx + std::max(0.0f, 100 - 0.5f * lw), ly - 16), IM_COL32(200, 200, 200, 255), label.c_str());
  }
  if (view_.color_by_binding && view) {
    // The executed path's colours: the limit that binds there.
    float by = ly - 40;
    for (const LimitKind kind : {LimitKind::kBalance, LimitKind::kTorque, LimitKind::kJerk, LimitKind::kAcceleration,
                                 LimitKind::kVelocity, LimitKind::kNone}) {
      if (kind == LimitKind::kBalance && !view->result.metrics.balance_checked) continue;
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
  if (view_.show_timings) {
    char timing[200];
    const SolveMetrics* m = view ? &view->result.metrics : nullptr;
    std::snprintf(timing, sizeof(timing),
                  "frame %.1f ms (%.0f fps)\nsolve %.0f ms (path %.0f, timing %.0f)\nedit to preview %.0f ms, to "
                  "result %.0f ms%s",
                  frame_ms_, frame_ms_ > 0.0 ? 1e3 / frame_ms_ : 0.0, m ? m->diagnostics.total_ms : 0.0,
                  m ? m->diagnostics.geometric_ms : 0.0, m ? m->diagnostics.timing_ms : 0.0,
                  state_.preview_latency_ms(), state_.latency_ms(),
                  m && m->diagnostics.geometric_grown ? "\npath grown from its fits while drawn" : "");
    const float tw = ImGui::CalcTextSize(timing).x;
    dl->AddText(ImVec2(x0 + w - tw - 12, vp->Pos.y + 10), IM_COL32(235, 235, 160, 255), timing);
  }
  const int hover = viewport_.hover_link();
  if (hover >= 0 && !viewport_.drawing() && state_.model()) {
    dl->AddText(ImVec2(x0 + 12, vp->Pos.y + 28), IM_COL32(250, 230, 120, 255), state_.model()->links()[hover].name.c_str());
  }
  // Errors and warnings, readable in the viewport; the work stays.
  std::string text = messages_.text();
  bool error = messages_.error();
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
  if (ImGui::SmallButton("dismiss")) messages_.Dismiss();
  ImGui::SameLine();
  if (ImGui::SmallButton("log (F4)")) view_.show_message_log = true;
  ImGui::End();
}
}  // namespace sketchmimic::ui
