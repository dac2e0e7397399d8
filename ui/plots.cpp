#include "plots.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace sketchmimic::ui {

void DrawPlot(const char* id, const std::vector<PlotSeries>& series, ImVec2 size, const char* x_label,
              const char* y_label, float cursor_x) {
  float x0 = 1e30f, x1 = -1e30f, y0 = 1e30f, y1 = -1e30f;
  for (const auto& s : series) {
    for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      x0 = std::min(x0, s.x[i]);
      x1 = std::max(x1, s.x[i]);
      y0 = std::min(y0, s.y[i]);
      y1 = std::max(y1, s.y[i]);
    }
  }
  if (x0 > x1) {
    x0 = 0;
    x1 = 1;
    y0 = 0;
    y1 = 1;
  }
  if (y1 - y0 < 1e-9f) {
    y0 -= 0.5f;
    y1 += 0.5f;
  }
  const float pad = 0.05f * (y1 - y0);
  y0 -= pad;
  y1 += pad;
  ImGui::PushID(id);
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  ImGui::InvisibleButton("##plot", size);
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const float left = 44, bottom = 16;
  const ImVec2 a(origin.x + left, origin.y + 2), b(origin.x + size.x - 4, origin.y + size.y - bottom);
  dl->AddRectFilled(a, b, IM_COL32(28, 30, 34, 255));
  dl->AddRect(a, b, IM_COL32(90, 92, 98, 255));
  const auto px = [&](float x) { return a.x + (x - x0) / (x1 - x0) * (b.x - a.x); };
  const auto py = [&](float y) { return b.y - (y - y0) / (y1 - y0) * (b.y - a.y); };
  if (y0 < 0 && y1 > 0) dl->AddLine(ImVec2(a.x, py(0)), ImVec2(b.x, py(0)), IM_COL32(70, 72, 78, 255));
  dl->PushClipRect(a, b, true);
  for (const auto& s : series) {
    const size_t n = std::min(s.x.size(), s.y.size());
    for (size_t i = 1; i < n; ++i) {
      if (s.dashed && (i / 3) % 2) continue;
      dl->AddLine(ImVec2(px(s.x[i - 1]), py(s.y[i - 1])), ImVec2(px(s.x[i]), py(s.y[i])), s.color, s.thickness);
    }
  }
  if (cursor_x >= x0 && cursor_x <= x1) dl->AddLine(ImVec2(px(cursor_x), a.y), ImVec2(px(cursor_x), b.y), IM_COL32(255, 255, 255, 120));
  dl->PopClipRect();
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.3g", y1 - pad);
  dl->AddText(ImVec2(origin.x, a.y), IM_COL32(180, 180, 180, 255), buf);
  std::snprintf(buf, sizeof(buf), "%.3g", y0 + pad);
  dl->AddText(ImVec2(origin.x, b.y - 14), IM_COL32(180, 180, 180, 255), buf);
  std::snprintf(buf, sizeof(buf), "%s %.3g .. %.3g", x_label, x0, x1);
  dl->AddText(ImVec2(a.x, b.y + 1), IM_COL32(180, 180, 180, 255), buf);
  dl->AddText(ImVec2(a.x + 4, a.y + 2), IM_COL32(200, 200, 200, 255), y_label);
  // Legend, on the line below the title.
  float lx = b.x - 4;
  for (auto it = series.rbegin(); it != series.rend(); ++it) {
    if (it->label.empty()) continue;
    const ImVec2 ts = ImGui::CalcTextSize(it->label.c_str());
    lx -= ts.x + 16;
    dl->AddLine(ImVec2(lx, a.y + 23), ImVec2(lx + 10, a.y + 23), it->color, 2.0f);
    dl->AddText(ImVec2(lx + 12, a.y + 16), IM_COL32(220, 220, 220, 255), it->label.c_str());
  }
  ImGui::PopID();
}

}  // namespace sketchmimic::ui
