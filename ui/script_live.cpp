// Script commands for the live slider (issue 13): drag a slider by its label
// with the real mouse path through ImGui, and check that results followed it.
#include <imgui.h>

#include <chrono>
#include <cstdio>

#include "app.hpp"
#include "script.hpp"

namespace sketchmimic::ui {

namespace {

double WallSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

bool ScriptPlayer::CmdDragSlider(App& app, ImGuiIO& io, const Command& c, std::istringstream& in) {
  std::string name;
  double from, to, seconds;
  if (!(in >> name >> from >> to >> seconds)) return Fail(c, "drag_slider needs NAME FROM TO SECONDS"), true;
  const char* labels[] = {"alpha (smooth)", "beta (timing)", "gamma (time)"};
  Eigen::Vector4d r;
  bool found = false;
  for (const char* label : labels) {
    if (std::string(label).rfind(name, 0) == 0) found = app.WidgetRect(label, &r);
  }
  if (!found) return Fail(c, "no slider '" + name + "' on screen"), true;
  const float y = static_cast<float>(0.5 * (r[1] + r[3]));
  const float x1 = static_cast<float>(r[0] + from * (r[2] - r[0])), x2 = static_cast<float>(r[0] + to * (r[2] - r[0]));
  previews_at_drag_ = app.state().previews_shown();
  drag_real_start_ = WallSeconds();
  std::istringstream drag(std::to_string(x1) + " " + std::to_string(y) + " " + std::to_string(x2) + " " +
                          std::to_string(y) + " " + std::to_string(seconds));
  return CmdDrag(app, io, c, drag);
}

bool ScriptPlayer::CmdExpectPreviews(App& app, ImGuiIO& io, const Command& c, std::istringstream& in) {
  int at_least = 0;
  if (!(in >> at_least)) return Fail(c, "expect_previews needs N"), true;
  const int shown = app.state().previews_shown() - previews_at_drag_;
  const double seconds = WallSeconds() - drag_real_start_;
  std::printf("live slider: %d results shown while dragging, %.2f s of real time (%.1f per second)\n", shown, seconds,
              seconds > 0.0 ? shown / seconds : 0.0);
  if (shown < at_least) Fail(c, "only " + std::to_string(shown) + " live results, expected " + std::to_string(at_least));
  return true;
}

}  // namespace sketchmimic::ui
