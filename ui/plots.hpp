// Small line plots drawn with ImGui's draw list (no plotting library is packaged).
#pragma once

#include <imgui.h>

#include <string>
#include <vector>

namespace sketchmimic::ui {

struct PlotSeries {
  std::string label;
  std::vector<float> x, y;
  ImU32 color = IM_COL32(255, 255, 255, 255);
  float thickness = 1.5f;
  bool dashed = false;  ///< For limit lines.
};

/// A framed plot of the series with axes labelled by their ranges. Hovering
/// reads the values under the pointer; the wheel zooms the x axis about the
/// pointer, dragging pans it, a double-click shows the whole range again.
void DrawPlot(const char* id, const std::vector<PlotSeries>& series, ImVec2 size, const char* x_label,
              const char* y_label, float cursor_x = -1e30f);

}  // namespace sketchmimic::ui
