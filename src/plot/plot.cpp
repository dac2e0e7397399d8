#include "plot/plot.hpp"

#include <stb/stb_easy_font.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "io/png_io.hpp"

namespace sketchmimic {

Rgb PlotColor(int index) {
  static constexpr Rgb kColors[] = {{0, 114, 178},  {213, 94, 0},   {0, 158, 115}, {204, 121, 167},
                                    {230, 159, 0},  {86, 180, 233}, {240, 228, 66}, {0, 0, 0}};
  return kColors[static_cast<size_t>(index) % (sizeof(kColors) / sizeof(kColors[0]))];
}

namespace {

constexpr double kTextScale = 1.6;  // stb_easy_font glyphs are ~7 px tall.

// An RGBA canvas with coverage-based drawing.
class Canvas {
 public:
  Canvas(int w, int h) : w_(w), h_(h), rgba_(static_cast<size_t>(w) * h * 4, 255), cover_(static_cast<size_t>(w) * h) {}

  int width() const { return w_; }
  int height() const { return h_; }
  PlotImage Take() { return PlotImage{w_, h_, std::move(rgba_)}; }

  void Blend(int x, int y, Rgb c, double alpha) {
    if (x < 0 || y < 0 || x >= w_ || y >= h_ || alpha <= 0.0) return;
    alpha = std::min(1.0, alpha);
    uint8_t* p = &rgba_[(static_cast<size_t>(y) * w_ + x) * 4];
    for (int k = 0; k < 3; ++k) p[k] = static_cast<uint8_t>(std::lround(p[k] * (1.0 - alpha) + c[k] * alpha));
  }

  void FillRect(double x0, double y0, double x1, double y1, Rgb c, double alpha = 1.0) {
    if (x1 < x0) std::swap(x0, x1);
    if (y1 < y0) std::swap(y0, y1);
    for (int y = std::max(0, static_cast<int>(std::floor(y0))); y < std::min(h_, static_cast<int>(std::ceil(y1))); ++y) {
      const double cy = std::min(y1, y + 1.0) - std::max(y0, static_cast<double>(y));
      for (int x = std::max(0, static_cast<int>(std::floor(x0))); x < std::min(w_, static_cast<int>(std::ceil(x1)));
           ++x) {
        const double cx = std::min(x1, x + 1.0) - std::max(x0, static_cast<double>(x));
        Blend(x, y, c, alpha * cx * cy);
      }
    }
  }

  // A polyline (or markers) with anti-aliased edges, clipped to a rectangle.
  // Coverage is accumulated as a maximum so joints do not darken.
  void Polyline(const std::vector<std::pair<double, double>>& pts, double width, Rgb c, bool markers, double cx0,
                double cy0, double cx1, double cy1) {
    std::fill(cover_.begin(), cover_.end(), 0.0f);
    const double r = 0.5 * width;
    int bx0 = w_, by0 = h_, bx1 = -1, by1 = -1;
    const auto segment = [&](double ax, double ay, double bx, double by, double radius) {
      const int x0 = std::max(static_cast<int>(std::floor(std::min(ax, bx) - radius - 1)), static_cast<int>(cx0));
      const int x1 = std::min(static_cast<int>(std::ceil(std::max(ax, bx) + radius + 1)), static_cast<int>(cx1));
      const int y0 = std::max(static_cast<int>(std::floor(std::min(ay, by) - radius - 1)), static_cast<int>(cy0));
      const int y1 = std::min(static_cast<int>(std::ceil(std::max(ay, by) + radius + 1)), static_cast<int>(cy1));
      const double dx = bx - ax, dy = by - ay, len2 = dx * dx + dy * dy;
      for (int y = std::max(0, y0); y <= std::min(h_ - 1, y1); ++y) {
        for (int x = std::max(0, x0); x <= std::min(w_ - 1, x1); ++x) {
          const double px = x + 0.5 - ax, py = y + 0.5 - ay;
          const double t = len2 > 0 ? std::clamp((px * dx + py * dy) / len2, 0.0, 1.0) : 0.0;
          const double d = std::hypot(px - t * dx, py - t * dy);
          const float a = static_cast<float>(std::clamp(radius + 0.5 - d, 0.0, 1.0));
          float& cv = cover_[static_cast<size_t>(y) * w_ + x];
          cv = std::max(cv, a);
        }
      }
      bx0 = std::min(bx0, std::max(0, x0));
      by0 = std::min(by0, std::max(0, y0));
      bx1 = std::max(bx1, std::min(w_ - 1, x1));
      by1 = std::max(by1, std::min(h_ - 1, y1));
    };
    for (size_t i = 0; i < pts.size(); ++i) {
      if (!std::isfinite(pts[i].first) || !std::isfinite(pts[i].second)) continue;
      if (markers) {
        segment(pts[i].first, pts[i].second, pts[i].first, pts[i].second, r + 1.5);
      } else if (i + 1 < pts.size() && std::isfinite(pts[i + 1].first) && std::isfinite(pts[i + 1].second)) {
        segment(pts[i].first, pts[i].second, pts[i + 1].first, pts[i + 1].second, r);
      } else if (pts.size() == 1) {
        segment(pts[i].first, pts[i].second, pts[i].first, pts[i].second, r);
      }
    }
    for (int y = by0; y <= by1; ++y) {
      for (int x = bx0; x <= bx1; ++x) Blend(x, y, c, cover_[static_cast<size_t>(y) * w_ + x]);
    }
  }

  void Line(double ax, double ay, double bx, double by, double width, Rgb c) {
    Polyline({{ax, ay}, {bx, by}}, width, c, false, 0, 0, w_ - 1, h_ - 1);
  }

  // Text with its top-left corner at (x, y); rotated 90 degrees counter-clockwise if vertical.
  void Text(double x, double y, const std::string& text, Rgb c, bool vertical = false, double scale = kTextScale) {
    std::vector<char> buffer(64 * (text.size() * 40 + 16));
    const int quads = stb_easy_font_print(0, 0, const_cast<char*>(text.c_str()), nullptr, buffer.data(), static_cast<int>(buffer.size()));
    for (int q = 0; q < quads; ++q) {
      const float* v = reinterpret_cast<const float*>(buffer.data() + q * 64);
      const double qx0 = v[0] * scale, qy0 = v[1] * scale, qx1 = v[8] * scale, qy1 = v[9] * scale;
      if (!vertical) {
        FillRect(x + qx0, y + qy0, x + qx1, y + qy1, c);
      } else {
        FillRect(x + qy0, y - qx1, x + qy1, y - qx0, c);
      }
    }
  }

 private:
  int w_, h_;
  std::vector<uint8_t> rgba_;
  std::vector<float> cover_;
};

double TextWidth(const std::string& text, double scale = kTextScale) {
  return stb_easy_font_width(const_cast<char*>(text.c_str())) * scale;
}
constexpr double kTextHeight = 7.0 * kTextScale;

std::string FormatTick(double v, double step) {
  if (std::abs(v) < 1e-12 * std::max(1.0, step)) return "0";
  char buf[32];
  const double a = std::abs(v);
  if (a >= 1e5 || a < 1e-3) {
    std::snprintf(buf, sizeof(buf), "%.3g", v);
  } else {
    const int decimals = std::max(0, static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
    std::snprintf(buf, sizeof(buf), "%.*f", std::min(decimals, 6), v);
  }
  return buf;
}

// Tick positions covering [lo, hi] with a 1-2-5 step.
std::vector<double> NiceTicks(double& lo, double& hi, double& step) {
  if (!(hi > lo)) {
    const double pad = std::max(1e-9, std::abs(lo) * 0.1 + (lo == 0 ? 1.0 : 0.0));
    lo -= pad;
    hi += pad;
  }
  const double raw = (hi - lo) / 5.0;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / mag;
  step = (f < 1.5 ? 1 : f < 3 ? 2 : f < 7 ? 5 : 10) * mag;
  lo = std::floor(lo / step + 1e-9) * step;
  hi = std::ceil(hi / step - 1e-9) * step;
  std::vector<double> ticks;
  for (double t = lo; t <= hi + 0.5 * step; t += step) ticks.push_back(t);
  return ticks;
}

struct Range {
  double lo = std::numeric_limits<double>::infinity(), hi = -std::numeric_limits<double>::infinity();
  void Add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  bool valid() const { return lo <= hi; }
};

constexpr Rgb kGridColor{225, 225, 225}, kFrameColor{60, 60, 60}, kTextColor{20, 20, 20};

// The data's extent on both axes (bars span their categories and include 0).
std::pair<Range, Range> DataRanges(const PlotAxes& ax) {
  const bool bars = !ax.bars.empty();
  Range xr, yr;
  for (const auto& s : ax.series) {
    for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (ax.log_y && !(s.y[i] > 0)) continue;
      xr.Add(s.x[i]);
      yr.Add(s.y[i]);
    }
  }
  for (const auto& b : ax.bars) {
    for (double v : b.values) {
      if (!ax.log_y || v > 0) yr.Add(v);
    }
  }
  if (bars) {
    xr = Range{};
    xr.Add(-0.5);
    xr.Add(static_cast<double>(ax.categories.size()) - 0.5);
    if (!ax.log_y) yr.Add(0.0);
  }
  if (!xr.valid()) xr.Add(0), xr.Add(1);
  if (!yr.valid()) yr.Add(ax.log_y ? 1 : 0), yr.Add(ax.log_y ? 10 : 1);
  if (ax.x_range) xr.lo = ax.x_range->first, xr.hi = ax.x_range->second;
  if (ax.y_range) yr.lo = ax.y_range->first, yr.hi = ax.y_range->second;
  return {xr, yr};
}

// The plot area in pixels, the axes' ranges and ticks, and the mapping between them.
struct PlotFrame {
  double x0 = 0, y0 = 0, pw = 1, ph = 1;
  double xlo = 0, xhi = 1, ylo = 0, yhi = 1, xs = 1, ys = 1;
  std::vector<double> xt, yt;
  bool log_y = false;
  double X(double v) const { return x0 + (v - xlo) / (xhi - xlo) * pw; }
  double Y(double v) const {
    const double u = log_y ? (v > 0 ? std::log10(v) : -1e300) : v;
    return y0 + ph - (u - ylo) / (yhi - ylo) * ph;
  }
  double YT(double t) const { return y0 + ph - (t - ylo) / (yhi - ylo) * ph; }
};

// Layout: title on top, x label at the bottom, y label on the left.
PlotFrame MakeFrame(const PlotAxes& ax, const Range& xr, const Range& yr, int ox, int oy, int w, int h) {
  const bool bars = !ax.bars.empty();
  PlotFrame f;
  f.log_y = ax.log_y;
  const double left = ox + 24 + 7.5 * kTextScale * 6, right = ox + w - 14;
  const double top = oy + (ax.title.empty() ? 12 : 18 + kTextHeight), bottom = oy + h - 28 - 2 * kTextHeight;
  f.pw = right - left;
  f.ph = bottom - top;
  f.xlo = xr.lo, f.xhi = xr.hi, f.ylo = yr.lo, f.yhi = yr.hi;
  if (!bars) f.xt = NiceTicks(f.xlo, f.xhi, f.xs);
  if (ax.log_y) {
    f.ylo = std::floor(std::log10(yr.lo));
    f.yhi = std::ceil(std::log10(yr.hi));
    if (f.yhi <= f.ylo) f.yhi = f.ylo + 1;
    for (double e = f.ylo; e <= f.yhi + 1e-9; e += 1) f.yt.push_back(e);
  } else {
    f.yt = NiceTicks(f.ylo, f.yhi, f.ys);
  }
  f.x0 = left;
  f.y0 = top;
  if (ax.equal_aspect && !bars && !ax.log_y) {
    const double scale = std::min(f.pw / (f.xhi - f.xlo), f.ph / (f.yhi - f.ylo));
    const double nw = scale * (f.xhi - f.xlo), nh = scale * (f.yhi - f.ylo);
    f.x0 += 0.5 * (f.pw - nw);
    f.y0 += 0.5 * (f.ph - nh);
    f.pw = nw;
    f.ph = nh;
  }
  return f;
}

void DrawGridAndTicks(Canvas& cv, const PlotAxes& ax, const PlotFrame& f) {
  for (double t : f.yt) {
    const double y = f.YT(t);
    cv.Line(f.x0, y, f.x0 + f.pw, y, 1.0, kGridColor);
    char buf[32];
    if (ax.log_y) {
      std::snprintf(buf, sizeof(buf), "1e%d", static_cast<int>(std::lround(t)));
    } else {
      std::snprintf(buf, sizeof(buf), "%s", FormatTick(t, f.ys).c_str());
    }
    cv.Text(f.x0 - 6 - TextWidth(buf), y - 0.5 * kTextHeight, buf, kTextColor);
  }
  if (!ax.bars.empty()) {
    for (size_t c = 0; c < ax.categories.size(); ++c) {
      const double x = f.X(static_cast<double>(c));
      cv.Text(x - 0.5 * TextWidth(ax.categories[c]), f.y0 + f.ph + 6, ax.categories[c], kTextColor);
    }
    return;
  }
  for (double t : f.xt) {
    const double x = f.X(t);
    cv.Line(x, f.y0, x, f.y0 + f.ph, 1.0, kGridColor);
    const std::string label = FormatTick(t, f.xs);
    cv.Text(x - 0.5 * TextWidth(label), f.y0 + f.ph + 6, label, kTextColor);
  }
}

// Bars, then the series, clipped to the plot area.
void DrawData(Canvas& cv, const PlotAxes& ax, const PlotFrame& f) {
  if (!ax.bars.empty()) {
    const double group = 0.8, bw = group / std::max<size_t>(1, ax.bars.size());
    for (size_t b = 0; b < ax.bars.size(); ++b) {
      for (size_t c = 0; c < ax.categories.size() && c < ax.bars[b].values.size(); ++c) {
        const double v = ax.bars[b].values[c];
        if (!std::isfinite(v) || (ax.log_y && v <= 0)) continue;
        const double xa = f.X(static_cast<double>(c) - 0.5 * group + b * bw);
        const double xb = f.X(static_cast<double>(c) - 0.5 * group + (b + 1) * bw);
        const double base = ax.log_y ? f.y0 + f.ph : f.Y(0.0);
        cv.FillRect(xa + 1, std::clamp(f.Y(v), f.y0, f.y0 + f.ph), xb - 1, base, ax.bars[b].color);
      }
    }
  }
  for (const auto& s : ax.series) {
    std::vector<std::pair<double, double>> pts;
    for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (ax.log_y && !(s.y[i] > 0)) {
        pts.push_back({NAN, NAN});
        continue;
      }
      pts.push_back({f.X(s.x[i]), f.Y(s.y[i])});
    }
    cv.Polyline(pts, s.width, s.color, s.points, f.x0, f.y0, f.x0 + f.pw, f.y0 + f.ph);
  }
}

// Frame, axis labels and title.
void DrawLabels(Canvas& cv, const PlotAxes& ax, const PlotFrame& f, int ox, int oy, int w) {
  cv.Line(f.x0, f.y0, f.x0 + f.pw, f.y0, 1.0, kFrameColor);
  cv.Line(f.x0, f.y0 + f.ph, f.x0 + f.pw, f.y0 + f.ph, 1.0, kFrameColor);
  cv.Line(f.x0, f.y0, f.x0, f.y0 + f.ph, 1.0, kFrameColor);
  cv.Line(f.x0 + f.pw, f.y0, f.x0 + f.pw, f.y0 + f.ph, 1.0, kFrameColor);
  if (!ax.title.empty()) cv.Text(ox + 0.5 * w - 0.5 * TextWidth(ax.title), oy + 8, ax.title, kTextColor);
  if (!ax.x_label.empty()) {
    cv.Text(f.x0 + 0.5 * f.pw - 0.5 * TextWidth(ax.x_label), f.y0 + f.ph + 12 + kTextHeight, ax.x_label, kTextColor);
  }
  if (!ax.y_label.empty()) {
    cv.Text(ox + 6, f.y0 + 0.5 * f.ph + 0.5 * TextWidth(ax.y_label), ax.y_label, kTextColor, true);
  }
}

// The legend in the corner the axes ask for.
void DrawLegend(Canvas& cv, const PlotAxes& ax, const PlotFrame& f) {
  std::vector<std::pair<std::string, Rgb>> entries;
  for (const auto& s : ax.series) {
    if (!s.label.empty()) entries.push_back({s.label, s.color});
  }
  for (const auto& b : ax.bars) {
    if (!b.label.empty()) entries.push_back({b.label, b.color});
  }
  if (!ax.legend || entries.empty()) return;
  double lw = 0;
  for (const auto& e : entries) lw = std::max(lw, TextWidth(e.first));
  const double row = kTextHeight + 6, bw = lw + 40, bh = entries.size() * row + 8;
  const bool at_left = ax.legend_corner == PlotAxes::Corner::kTopLeft || ax.legend_corner == PlotAxes::Corner::kBottomLeft;
  const bool at_top = ax.legend_corner == PlotAxes::Corner::kTopLeft || ax.legend_corner == PlotAxes::Corner::kTopRight;
  const double bx = at_left ? f.x0 + 8 : f.x0 + f.pw - bw - 8, by = at_top ? f.y0 + 8 : f.y0 + f.ph - bh - 8;
  cv.FillRect(bx, by, bx + bw, by + bh, {255, 255, 255}, 0.85);
  for (size_t i = 0; i < entries.size(); ++i) {
    const double y = by + 4 + i * row + 0.5 * row;
    cv.FillRect(bx + 6, y - 2, bx + 26, y + 2, entries[i].second);
    cv.Text(bx + 32, y - 0.5 * kTextHeight, entries[i].first, kTextColor);
  }
}

void Draw(Canvas& cv, const PlotAxes& ax, int ox, int oy, int w, int h) {
  const auto [xr, yr] = DataRanges(ax);
  const PlotFrame f = MakeFrame(ax, xr, yr, ox, oy, w, h);
  DrawGridAndTicks(cv, ax, f);
  DrawData(cv, ax, f);
  DrawLabels(cv, ax, f, ox, oy, w);
  DrawLegend(cv, ax, f);
}

}  // namespace

PlotImage RenderPlot(const PlotAxes& axes, int width, int height) {
  Canvas cv(width, height);
  Draw(cv, axes, 0, 0, width, height);
  return cv.Take();
}

PlotImage RenderPlotGrid(const std::vector<PlotAxes>& panels, int columns, int panel_width, int panel_height) {
  columns = std::max(1, columns);
  const int rows = static_cast<int>((panels.size() + columns - 1) / columns);
  Canvas cv(columns * panel_width, std::max(1, rows) * panel_height);
  for (size_t i = 0; i < panels.size(); ++i) {
    Draw(cv, panels[i], static_cast<int>(i % columns) * panel_width, static_cast<int>(i / columns) * panel_height,
         panel_width, panel_height);
  }
  return cv.Take();
}

Status WritePlotPng(const std::string& path, const PlotImage& image) {
  return WritePng(path, image.width, image.height, image.rgba);
}

}  // namespace sketchmimic
