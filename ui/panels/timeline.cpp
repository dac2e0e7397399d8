// The timeline under the viewport (issue 14): the robot's clock and the
// sketch's side by side, scrubbing on either, the loop range (shift-drag on
// the robot's bar, or I and O at the playhead), frame stepping, and ticks
// where a limit binds, coloured as the binding legend.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "panels/panels.hpp"
#include "panels/colors.hpp"

namespace sketchmimic::ui {

namespace {

ImU32 U32(const Eigen::Vector4f& c) { return ImGui::ColorConvertFloat4ToU32(ImVec4(c.x(), c.y(), c.z(), c.w())); }

// The robot time at which the sketch's clock reaches `sketch_t` (the plot
// samples' t_x(s(t)) is non-decreasing).
double RobotTimeAtSketchTime(const ResultView& view, double sketch_t) {
  const auto& st = view.sketch_time;
  if (st.empty()) return 0.0;
  const auto it = std::lower_bound(st.begin(), st.end(), static_cast<float>(sketch_t));
  if (it == st.begin()) return view.t.front();
  if (it == st.end()) return view.t.back();
  const size_t k = static_cast<size_t>(it - st.begin());
  const double a = st[k - 1], b = st[k], w = b > a ? (sketch_t - a) / (b - a) : 0.0;
  return view.t[k - 1] + w * (view.t[k] - view.t[k - 1]);
}

// The music under a clock's bar (the timeline's time t plays the file at
// t - offset): its waveform, a column per pixel, and the beat grid's ticks.
void DrawMusic(ImDrawList* dl, const EditorState& state, ImVec2 lo, ImVec2 hi, double length, double z0,
               double zspan) {
  if (!(length > 0.0)) return;
  const SceneAudio& audio = state.doc().audio;
  const float width = hi.x - lo.x, mid = 0.5f * (lo.y + hi.y), half = 0.5f * (hi.y - lo.y);
  const double shown = length * zspan, start = length * z0;  // seconds across the bar, and at its left
  if (const DecodedAudio* a = state.audio().audio()) {
    const int columns = static_cast<int>(width);
    for (int c = 0; c < columns; ++c) {
      const double t0 = start + shown * c / width - audio.offset, t1 = start + shown * (c + 1) / width - audio.offset;
      const auto [low, high] = a->waveform.Range(t0, t1);
      if (high - low < 1e-4f) continue;
      const float x = lo.x + static_cast<float>(c);
      dl->AddRectFilled(ImVec2(x, mid - high * half), ImVec2(x + 1.0f, mid - low * half + 1.0f),
                        IM_COL32(120, 170, 210, 200));
    }
  }
  for (const double beat : audio.beats.Beats(start, start + shown, static_cast<int>(width / 2.0f))) {
    const float x = lo.x + static_cast<float>((beat - start) / shown) * width;
    dl->AddRectFilled(ImVec2(x, lo.y), ImVec2(x + 1.0f, lo.y + 4.0f), IM_COL32(230, 230, 230, 200));
  }
}

// On the robot's clock: where a limit binds (a tick per timing-grid node,
// coloured by the limit), the pose pins (a diamond at the time asked: green
// when met, red with a line to when it is passed when missed, grey before
// the result has it), the markers (a line with the name's first letters)
// and, with a replay in MuJoCo, where a motor saturated (red along the top).
template <typename XOf>
void DrawRobotMarks(ImDrawList* dl, const EditorState& state, const ResultView& view, ImVec2 lo, ImVec2 hi,
                    const XOf& x_of) {
  for (const BindingPoint& b : view.binding) {
    if (b.kind == LimitKind::kNone) continue;
    const float x = x_of(b.t);
    dl->AddRectFilled(ImVec2(x, hi.y - 4), ImVec2(x + 1.5f, hi.y), U32(BindingColor(b.kind)));
  }
  const std::vector<PosePin>& pins = state.doc().pins;
  for (int i = 0; i < static_cast<int>(pins.size()); ++i) {
    const PinOutcome* o = state.PinResult(i);
    const ImU32 colour = !o ? IM_COL32(170, 170, 170, 255) : o->met() ? IM_COL32(110, 220, 120, 255)
                                                                      : IM_COL32(255, 90, 80, 255);
    const float x = x_of(pins[i].time), y = 0.5f * (lo.y + hi.y);
    dl->AddQuadFilled(ImVec2(x, lo.y - 2), ImVec2(x + 4, y), ImVec2(x, hi.y + 2), ImVec2(x - 4, y), colour);
    if (o && !o->met()) dl->AddLine(ImVec2(x, y), ImVec2(x_of(o->achieved), y), colour, 1.5f);
  }
  // The replay in MuJoCo: where a motor was at its effort limit, red along the bar's top.
  if (const ReplayView* replay = state.replay()) {
    for (size_t k = 0; k < replay->saturated.size(); ++k) {
      if (!replay->saturated[k]) continue;
      const float a = x_of(replay->t[k]), b = x_of(k + 1 < replay->t.size() ? replay->t[k + 1] : replay->t[k]);
      dl->AddRectFilled(ImVec2(a, lo.y), ImVec2(std::max(b, a + 1.0f), lo.y + 3), IM_COL32(255, 70, 60, 255));
    }
  }
  for (const TimelineMarker& m : state.doc().markers) {
    const float x = x_of(m.time);
    dl->AddLine(ImVec2(x, lo.y - 2), ImVec2(x, hi.y + 2), IM_COL32(240, 120, 230, 255), 2.0f);
    dl->AddText(ImVec2(x + 3, lo.y - 1), IM_COL32(240, 170, 235, 255), m.name.substr(0, 12).c_str());
  }
}

}  // namespace

void PanelTimeline(const PanelContext& ctx, int height) {
  const ResultView* view = ctx.state.view();
  if (!view || height <= 0) return;
  const double duration = view->result.trajectory.duration();
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(ImVec2(vp->Pos.x + ctx.viewport.x(), vp->Pos.y + ctx.viewport.height()));
  ImGui::SetNextWindowSize(ImVec2(static_cast<float>(ctx.viewport.width()), static_cast<float>(height)));
  ImGui::Begin("##timeline", nullptr,
               ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                   ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus);
  // Transport: start of the range, a frame back, play, a frame on, end.
  const double in = ctx.playback.RangeIn(duration), out = ctx.playback.RangeOut(duration);
  if (ImGui::SmallButton("|<")) ctx.playback.Seek(in, duration, false);
  ImGui::SameLine();
  const int fps = ctx.state.doc().frame_rate;
  if (ImGui::SmallButton("<")) ctx.playback.Step(-1, duration, fps);
  ImGui::SameLine();
  if (ImGui::SmallButton(ctx.playback.playing ? "||" : ">")) ctx.playback.playing = !ctx.playback.playing;
  ImGui::SameLine();
  if (ImGui::SmallButton(">##step")) ctx.playback.Step(1, duration, fps);
  ImGui::SameLine();
  if (ImGui::SmallButton(">|")) ctx.playback.Seek(out, duration, false);
  if (ctx.playback.HasRange(duration)) {
    ImGui::SameLine();
    if (ImGui::SmallButton("clear range")) ctx.playback.ClearRange();
  }
  ImGui::SameLine();
  const double shown = ctx.playback.Shown(duration), sketch_shown = SketchTimeAt(*view, shown);
  // The frame rate: frame steps, the frame number, a video's rate (one undo step).
  static const int kRates[] = {24, 25, 30, 60};
  static const char* kRateNames[] = {"24 fps", "25 fps", "30 fps", "60 fps"};
  int rate = 2;
  for (int i = 0; i < 4; ++i) rate = kRates[i] == fps ? i : rate;
  ImGui::SetNextItemWidth(ImGui::CalcTextSize("60 fps").x + ImGui::GetFrameHeight() + 8.0f);
  if (ImGui::Combo("##fps", &rate, kRateNames, 4)) {
    ctx.state.edit().frame_rate = kRates[rate];
    ctx.state.CommitEdit();
  }
  ctx.widgets.Remember("frame rate");
  ImGui::SameLine();
  ImGui::TextDisabled("frame %ld   robot %.2f / %.2f s   sketch %.2f / %.2f s", ctx.playback.Frame(duration, fps), shown,
                      duration, sketch_shown, view->sketch_duration);
  // Two bars: the robot's clock (binding ticks, loop range) and the sketch's.
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const float label_w = 48.0f, bar_h = 12.0f;
  const float x0 = ImGui::GetCursorScreenPos().x + label_w;
  const float width = std::max(10.0f, ImGui::GetContentRegionAvail().x - label_w);
  const auto bar = [&](const char* id, const char* label, double length, double at, bool robot) {
    ImGui::TextDisabled("%s", label);
    ImGui::SameLine(label_w + ImGui::GetStyle().WindowPadding.x);
    const ImVec2 lo = ImGui::GetCursorScreenPos();
    ImGui::InvisibleButton(id, ImVec2(width, bar_h));
    const ImVec2 hi(lo.x + width, lo.y + bar_h);
    // The zoomed window [zoom_from, zoom_to] of the length spans the bar.
    const double z0 = ctx.playback.zoom_from, zspan = std::max(1e-6, ctx.playback.zoom_to - ctx.playback.zoom_from);
    const auto x_of = [&](double t) {
      return x0 + static_cast<float>(((length > 0 ? t / length : 0.0) - z0) / zspan) * width;
    };
    dl->AddRectFilled(lo, hi, IM_COL32(60, 60, 66, 255));
    dl->PushClipRect(ImVec2(lo.x, lo.y - 2), ImVec2(hi.x, hi.y + 2), true);
    DrawMusic(dl, ctx.state, lo, hi, length, z0, zspan);
    if (robot) {
      if (ctx.playback.HasRange(duration)) {
        dl->AddRectFilled(ImVec2(x_of(in), lo.y), ImVec2(x_of(out), hi.y), IM_COL32(70, 110, 160, 255));
      }
      DrawRobotMarks(dl, ctx.state, *view, lo, hi, x_of);
    }
    const float px = x_of(at);
    dl->AddRectFilled(ImVec2(px - 1, lo.y - 1), ImVec2(px + 1, hi.y + 1), IM_COL32(255, 220, 90, 255));
    dl->PopClipRect();
    // Press or drag to scrub (paused); shift-drag on the robot's bar sets the
    // loop range; the wheel zooms about the pointer, a right drag pans.
    const ImGuiIO& io = ImGui::GetIO();
    const auto share_at = [&](float mx) { return z0 + std::clamp((mx - x0) / width, 0.0f, 1.0f) * zspan; };
    const double t_mouse = share_at(io.MousePos.x) * length;
    if (ImGui::IsItemHovered() && io.MouseWheel != 0.0f) ctx.playback.Zoom(std::pow(0.8, io.MouseWheel), share_at(io.MousePos.x));
    if (ImGui::IsItemHovered() && ImGui::IsMouseDragging(ImGuiMouseButton_Right)) {
      ctx.playback.Pan(-io.MouseDelta.x / width * zspan);
    }
    if (ImGui::IsItemActive()) {
      if (robot && io.KeyShift) {
        const double t_press = share_at(io.MouseClickedPos[0].x) * length;
        ctx.playback.range_in = std::min(t_press, t_mouse);
        ctx.playback.range_out = std::max(t_press, t_mouse);
      } else {
        ctx.playback.Seek(robot ? t_mouse : RobotTimeAtSketchTime(*view, t_mouse), duration, false);
      }
    }
    if (ImGui::IsItemHovered()) {
      std::string marker;
      for (const TimelineMarker& m : ctx.state.doc().markers) {
        if (robot && std::abs(x_of(m.time) - io.MousePos.x) < 4.0f) marker = "\nmarker \"" + m.name + "\"";
      }
      ImGui::SetTooltip(robot ? "robot %.2f s: press to scrub, shift-drag for a loop range (I, O at the playhead);\n"
                                "wheel zooms, right drag pans, M adds a marker%s"
                              : "sketch %.2f s: press to put the robot where the sketch is then%s",
                        t_mouse, marker.c_str());
    }
  };
  bar("##robot_bar", "robot", duration, shown, true);
  ctx.widgets.Remember("timeline_robot");
  bar("##sketch_bar", "sketch", view->sketch_duration, sketch_shown, false);
  ctx.widgets.Remember("timeline_sketch");
  ImGui::End();
}

}  // namespace sketchmimic::ui
