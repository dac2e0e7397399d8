// The PNG chart renderer: lines land where their data are, in their colour;
// log axes skip non-positive values; files decode as PNG.
#include "plot/plot.hpp"

#include <gtest/gtest.h>
#include <stb/stb_image.h>

#include "support/test_support.hpp"

namespace sketchmimic {
namespace {

Rgb Pixel(const PlotImage& img, int x, int y) {
  const uint8_t* p = &img.rgba[(static_cast<size_t>(y) * img.width + x) * 4];
  return {p[0], p[1], p[2]};
}

int CountColor(const PlotImage& img, Rgb c, int tolerance = 8) {
  int n = 0;
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      const Rgb p = Pixel(img, x, y);
      if (std::abs(p[0] - c[0]) <= tolerance && std::abs(p[1] - c[1]) <= tolerance && std::abs(p[2] - c[2]) <= tolerance) ++n;
    }
  }
  return n;
}

TEST(Plot, HorizontalLineIsDrawnInItsColourAcrossThePlot) {
  PlotAxes axes;
  axes.legend = false;
  axes.y_range = std::make_pair(0.0, 2.0);
  axes.x_range = std::make_pair(0.0, 1.0);
  PlotSeries s;
  s.x = {0.0, 1.0};
  s.y = {1.0, 1.0};
  s.color = {200, 0, 0};
  s.width = 3.0;
  axes.series.push_back(s);
  const PlotImage img = RenderPlot(axes, 400, 300);
  ASSERT_EQ(img.rgba.size(), 400u * 300u * 4u);
  // Find the red row in the middle column: it must be a single band near the plot's vertical middle.
  int first = -1, last = -1;
  for (int y = 0; y < img.height; ++y) {
    if (Pixel(img, 200, y) == Rgb{200, 0, 0}) {
      if (first < 0) first = y;
      last = y;
    }
  }
  ASSERT_GE(first, 0) << "no red pixel in the middle column";
  EXPECT_LE(last - first, 4);
  EXPECT_GT(first, 80);
  EXPECT_LT(last, 220);
  // The band spans most of the width.
  EXPECT_GT(CountColor(img, {200, 0, 0}, 0), 250 * 2);
  // The background stays white.
  EXPECT_EQ(Pixel(img, 2, 2), (Rgb{255, 255, 255}));
}

TEST(Plot, LogAxisSkipsNonPositiveValuesAndBarsAreFilled) {
  PlotAxes axes;
  axes.log_y = true;
  axes.categories = {"a", "b"};
  axes.bars = {{"one", {0, 0, 200}, {10.0, 1000.0}}, {"two", {0, 160, 0}, {0.0, 100.0}}};
  const PlotImage img = RenderPlot(axes, 400, 300);
  const int blue = CountColor(img, {0, 0, 200}, 0), green = CountColor(img, {0, 160, 0}, 0);
  EXPECT_GT(blue, 500);
  EXPECT_GT(green, 200);
  // Bar "two" has one drawable value (0 is not on a log axis), "one" two taller ones.
  EXPECT_GT(blue, green);
}

TEST(Plot, WritesADecodablePng) {
  testing::TempDir dir;
  PlotAxes axes;
  axes.title = "title";
  PlotSeries s;
  s.x = {0, 1, 2};
  s.y = {0, 1, 4};
  s.label = "series";
  axes.series.push_back(s);
  const std::string path = dir.path() + "/plot.png";
  ASSERT_TRUE(WritePlotPng(path, RenderPlotGrid({axes, axes, axes}, 2, 300, 200)).ok());
  int w = 0, h = 0, channels = 0;
  unsigned char* data = stbi_load(path.c_str(), &w, &h, &channels, 4);
  ASSERT_NE(data, nullptr);
  stbi_image_free(data);
  EXPECT_EQ(w, 600);
  EXPECT_EQ(h, 400);
  EXPECT_FALSE(WritePlotPng(dir.path() + "/missing/plot.png", RenderPlot(axes, 100, 100)).ok());
}

}  // namespace
}  // namespace sketchmimic
