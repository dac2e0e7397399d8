#include "panels/plots.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace sketchmimic::ui {

namespace {

// A series' value at x (linear between its samples; x must be increasing).
bool ValueAt(const PlotSeries& s, float x, float* y) {
  const size_t n = std::min(s.x.size(), s.y.size());
  if (n == 0 || x < s.x.front() || x > s.x[n - 1]) return false;
  const size_t k = static_cast<size_t>(std::lower_bound(s.x.begin(), s.x.begin() + n, x) - s.x.begin());
  if (k == 0) {
    *y = s.y[0];
    return true;
  }
  const float a = s.x[k - 1], b = s.x[k], w = b > a ? (x - a) / (b - a) : 0.0f;
  *y = s.y[k - 1] + w * (s.y[k] - s.y[k - 1]);
  return true;
}

// Text clipped to a width, with an ellipsis when it does not fit.
std::string Fit(const std::string& text, float width) {
  if (ImGui::CalcTextSize(text.c_str()).x <= width) return text;
  std::string t = text;
  while (!t.empty() && ImGui::CalcTextSize((t + "...").c_str()).x > width) t.pop_back();
  return t + "...";
}

// Zoom (the wheel, about the pointer), pan (drag), reset (double-click):
// the visible share [f0, f1] of the x range, kept in ImGui's storage under
// the plot's ID.
void ZoomAndPan(bool hovered, bool active, ImVec2 a, ImVec2 b, float* f0_out, float* f1_out) {
  ImGuiStorage* store = ImGui::GetStateStorage();
  const ImGuiID key0 = ImGui::GetID("f0"), key1 = ImGui::GetID("f1");
  float f0 = store->GetFloat(key0, 0.0f), f1 = store->GetFloat(key1, 1.0f);
  const ImGuiIO& io = ImGui::GetIO();
  const float mouse_f = f0 + std::clamp((io.MousePos.x - a.x) / std::max(1.0f, b.x - a.x), 0.0f, 1.0f) * (f1 - f0);
  if (hovered && io.MouseWheel != 0.0f) {
    const float w = std::clamp((f1 - f0) * std::pow(0.8f, io.MouseWheel), 0.01f, 1.0f);
    f0 = mouse_f - (mouse_f - f0) / (f1 - f0) * w;
    f1 = f0 + w;
  }
  if (active && ImGui::IsMouseDragging(ImGuiMouseButton_Left)) {
    const float shift = -io.MouseDelta.x / std::max(1.0f, b.x - a.x) * (f1 - f0);
    f0 += shift;
    f1 += shift;
  }
  if (hovered && ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)) {
    f0 = 0.0f;
    f1 = 1.0f;
  }
  const float w = f1 - f0;
  f0 = std::clamp(f0, 0.0f, 1.0f - w);
  f1 = f0 + w;
  store->SetFloat(key0, f0);
  store->SetFloat(key1, f1);
  *f0_out = f0;
  *f1_out = f1;
}

// Hover readout: a line at the pointer, a dot on each curve, their values.
template <typename Px, typename Py>
void HoverReadout(const std::vector<PlotSeries>& series, const char* x_label, const char* y_label, ImVec2 a, ImVec2 b,
                  float vx0, float vx1, bool zoomed, const Px& px, const Py& py) {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.MousePos.x < a.x || io.MousePos.x > b.x) return;
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const float hover_x = vx0 + std::clamp((io.MousePos.x - a.x) / std::max(1.0f, b.x - a.x), 0.0f, 1.0f) * (vx1 - vx0);
  dl->AddLine(ImVec2(io.MousePos.x, a.y), ImVec2(io.MousePos.x, b.y), IM_COL32(150, 200, 255, 110));
  char head[64];
  std::snprintf(head, sizeof(head), "%s %.3f", x_label, hover_x);
  std::string tip = head;
  for (const auto& s : series) {
    float y = 0.0f;
    if (s.dashed || !ValueAt(s, hover_x, &y)) continue;
    char line[160];
    std::snprintf(line, sizeof(line), "\n%s: %.4g", s.label.empty() ? y_label : s.label.c_str(), y);
    tip += line;
    dl->AddCircleFilled(ImVec2(px(hover_x), py(y)), 3.0f, s.color);
  }
  if (zoomed) tip += "\n(double-click: whole range)";
  ImGui::SetTooltip("%s", tip.c_str());
}

}  // namespace

void DrawPlot(const char* id, const std::vector<PlotSeries>& series, ImVec2 size, const char* x_label,
              const char* y_label, float cursor_x, std::vector<std::string>* clipped, const char* short_title) {
  float x0 = 1e30f, x1 = -1e30f;
  for (const auto& s : series) {
    for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      x0 = std::min(x0, s.x[i]);
      x1 = std::max(x1, s.x[i]);
    }
  }
  if (x0 >= x1) {
    x0 = 0;
    x1 = 1;
  }
  ImGui::PushID(id);
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  ImGui::InvisibleButton("##plot", size);
  const bool hovered = ImGui::IsItemHovered(), active = ImGui::IsItemActive();
  const float left = 44, bottom = 16;
  const ImVec2 a(origin.x + left, origin.y + 2), b(origin.x + size.x - 4, origin.y + size.y - bottom);
  float f0 = 0.0f, f1 = 1.0f;
  ZoomAndPan(hovered, active, a, b, &f0, &f1);
  const float w = f1 - f0;
  const float vx0 = x0 + f0 * (x1 - x0), vx1 = x0 + f1 * (x1 - x0);
  // The y range of what is visible.
  float y0 = 1e30f, y1 = -1e30f;
  for (const auto& s : series) {
    for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (!std::isfinite(s.y[i]) || s.x[i] < vx0 || s.x[i] > vx1) continue;
      y0 = std::min(y0, s.y[i]);
      y1 = std::max(y1, s.y[i]);
    }
  }
  if (y0 > y1) {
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
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddRectFilled(a, b, IM_COL32(28, 30, 34, 255));
  dl->AddRect(a, b, IM_COL32(90, 92, 98, 255));
  const auto px = [&](float x) { return a.x + (x - vx0) / (vx1 - vx0) * (b.x - a.x); };
  const auto py = [&](float y) { return b.y - (y - y0) / (y1 - y0) * (b.y - a.y); };
  if (y0 < 0 && y1 > 0) dl->AddLine(ImVec2(a.x, py(0)), ImVec2(b.x, py(0)), IM_COL32(70, 72, 78, 255));
  dl->PushClipRect(a, b, true);
  for (const auto& s : series) {
    const size_t n = std::min(s.x.size(), s.y.size());
    for (size_t i = 1; i < n; ++i) {
      if (s.dashed && (i / 3) % 2) continue;
      if (s.x[i] < vx0 && s.x[i - 1] < vx0) continue;
      if (s.x[i] > vx1 && s.x[i - 1] > vx1) continue;
      dl->AddLine(ImVec2(px(s.x[i - 1]), py(s.y[i - 1])), ImVec2(px(s.x[i]), py(s.y[i])), s.color, s.thickness);
    }
  }
  if (cursor_x >= vx0 && cursor_x <= vx1) {
    dl->AddLine(ImVec2(px(cursor_x), a.y), ImVec2(px(cursor_x), b.y), IM_COL32(255, 255, 255, 120));
  }
  // The title, and the legend on the lines below it, inside the frame: the
  // legend wraps where its entries do not fit on one line; a title or label
  // wider than the whole plot is cut with an ellipsis (and noted) instead of
  // running into the next plot.
  const float inner = b.x - a.x - 8;
  const auto fit = [&](const std::string& text, const std::string& shorter, float width) {
    if (ImGui::CalcTextSize(text.c_str()).x <= width) return text;
    const std::string& cut = shorter.empty() ? text : shorter;
    std::string out = Fit(cut, width);
    if (clipped && out != cut) clipped->push_back("plot '" + std::string(y_label) + "': '" + cut + "' is cut off");
    return out;
  };
  const std::string title = fit(y_label, short_title ? short_title : "", inner);
  struct Entry {
    ImVec2 at;
    std::string label;
    ImU32 color;
  };
  std::vector<Entry> entries;
  float lx = a.x + 4, ly = a.y + 16;
  for (const auto& s : series) {
    if (s.label.empty()) continue;
    const float width = 12 + ImGui::CalcTextSize(s.label.c_str()).x;
    if (lx > a.x + 4 && lx + width > b.x - 4) {  // onto the next line
      lx = a.x + 4;
      ly += 14;
    }
    entries.push_back({ImVec2(lx, ly), fit(s.label, s.short_label, std::max(0.0f, b.x - lx - 16)), s.color});
    lx += 12 + ImGui::CalcTextSize(entries.back().label.c_str()).x + 10;
  }
  // A dark band under the title and legend keeps them readable over the curves.
  const float band = entries.empty() ? a.y + 17 : ly + 15;
  dl->AddRectFilled(ImVec2(a.x + 1, a.y + 1), ImVec2(b.x - 1, std::min(band, b.y - 1)), IM_COL32(28, 30, 34, 200));
  dl->AddText(ImVec2(a.x + 4, a.y + 2), IM_COL32(200, 200, 200, 255), title.c_str());
  for (const Entry& e : entries) {
    dl->AddLine(ImVec2(e.at.x, e.at.y + 7), ImVec2(e.at.x + 10, e.at.y + 7), e.color, 2.0f);
    dl->AddText(ImVec2(e.at.x + 12, e.at.y), IM_COL32(220, 220, 220, 255), e.label.c_str());
  }
  if (hovered) HoverReadout(series, x_label, y_label, a, b, vx0, vx1, w < 0.999f, px, py);
  dl->PopClipRect();
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.3g", y1 - pad);
  dl->AddText(ImVec2(origin.x, a.y), IM_COL32(180, 180, 180, 255), buf);
  std::snprintf(buf, sizeof(buf), "%.3g", y0 + pad);
  dl->AddText(ImVec2(origin.x, b.y - 14), IM_COL32(180, 180, 180, 255), buf);
  std::snprintf(buf, sizeof(buf), "%s %.3g .. %.3g%s", x_label, vx0, vx1, w < 0.999f ? " (zoomed)" : "");
  dl->AddText(ImVec2(a.x, b.y + 1), IM_COL32(180, 180, 180, 255), buf);
  ImGui::PopID();
}

}  // namespace sketchmimic::ui
