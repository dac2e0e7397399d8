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
  std::string short_label = "";  ///< The legend's label where `label` does not fit (empty: cut it).
};

/// A framed plot of the series with axes labelled by their ranges. Hovering
/// reads the values under the pointer; the wheel zooms the x axis about the
/// pointer, dragging pans it, a double-click shows the whole range again.
/// The legend wraps onto as many lines as it needs; a title or label wider
/// than the plot gives way to its short form (`short_title`, the series'
/// short_label) and whatever still has to be cut with an ellipsis is noted
/// in `clipped` when given.
void DrawPlot(const char* id, const std::vector<PlotSeries>& series, ImVec2 size, const char* x_label,
              const char* y_label, float cursor_x = -1e30f, std::vector<std::string>* clipped = nullptr,
              const char* short_title = nullptr);

}  // namespace sketchmimic::ui
