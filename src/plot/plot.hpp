// Line and bar charts rendered to PNG without any UI library, for the results
// page (`sketchmimic bench paper`) and reports. Anti-aliased lines, axes with
// "nice" ticks (linear or log10), legends and titles; text from stb_easy_font.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/status.hpp"

namespace sketchmimic {

using Rgb = std::array<uint8_t, 3>;

/// A colour-blind-friendly palette (Okabe-Ito), then black.
Rgb PlotColor(int index);
inline constexpr Rgb kPlotBlack{0, 0, 0};

struct PlotSeries {
  std::vector<double> x, y;
  Rgb color = kPlotBlack;
  std::string label;       ///< Empty: not in the legend.
  double width = 2.0;      ///< Line width in pixels.
  bool points = false;     ///< Draw markers instead of a line.
};

/// Grouped bars: one group per category, one bar per set.
struct PlotBarSet {
  std::string label;
  Rgb color = kPlotBlack;
  std::vector<double> values;  ///< One per category.
};

struct PlotAxes {
  std::string title, x_label, y_label;
  std::vector<PlotSeries> series;
  std::vector<std::string> categories;  ///< Bar charts: the x axis' categories.
  std::vector<PlotBarSet> bars;
  bool log_y = false;
  bool equal_aspect = false;            ///< Same scale on both axes (paths in a plane).
  std::optional<std::pair<double, double>> x_range, y_range;
  bool legend = true;
  enum class Corner { kTopLeft, kTopRight, kBottomLeft, kBottomRight } legend_corner = Corner::kTopRight;
};

struct PlotImage {
  int width = 0, height = 0;
  std::vector<uint8_t> rgba;
};

/// Renders one chart.
PlotImage RenderPlot(const PlotAxes& axes, int width, int height);
/// Renders several charts in a grid, row by row.
PlotImage RenderPlotGrid(const std::vector<PlotAxes>& panels, int columns, int panel_width, int panel_height);
/// Writes a PNG atomically.
Status WritePlotPng(const std::string& path, const PlotImage& image);

}  // namespace sketchmimic
