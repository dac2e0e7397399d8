// The editor renders the default robot offscreen (OSMesa) into a PNG with real content.
#include <gtest/gtest.h>

#include <stb/stb_image.h>

#include "support/run_command.hpp"
#include "support/test_support.hpp"

namespace sketchmimic {
namespace {

using testing::BuiltExecutable;
using testing::Quote;
using testing::RunCommand;

struct Image {
  int width = 0, height = 0;
  std::vector<unsigned char> rgba;
  const unsigned char* at(int x, int y) const { return &rgba[(static_cast<size_t>(y) * width + x) * 4]; }
};

Image LoadPng(const std::string& path) {
  Image image;
  int channels = 0;
  unsigned char* data = stbi_load(path.c_str(), &image.width, &image.height, &channels, 4);
  if (data) {
    image.rgba.assign(data, data + static_cast<size_t>(image.width) * image.height * 4);
    stbi_image_free(data);
  }
  return image;
}

// Pixels whose colour is the robots' orange (planar4's first link, the TX90L's body).
int CountOrangePixels(const Image& image) {
  int count = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const unsigned char* p = image.at(x, y);
      if (p[0] > 120 && p[0] > p[1] + 40 && p[1] > p[2] + 20) ++count;
    }
  }
  return count;
}

Image Screenshot(const std::string& extra_args) {
  testing::TempDir dir;
  const std::string png = dir.path() + "/shot.png";
  const auto r = RunCommand(Quote(BuiltExecutable("sketchmimic-editor")) + " --headless --size 640x400 --screenshot " +
                            Quote(png) + " " + extra_args);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return LoadPng(png);
}

TEST(HeadlessScreenshot, DefaultRobotIsDrawn) {
  const Image image = Screenshot("");
  ASSERT_EQ(image.width, 640);
  ASSERT_EQ(image.height, 400);
  EXPECT_GT(CountOrangePixels(image), 300) << "planar4's orange link is missing from the picture";
}

TEST(HeadlessScreenshot, Tx90lMeshesAreDrawn) {
  const Image image = Screenshot("--robot " + Quote(testing::SourcePath("robots/staubli_tx90l.urdf")));
  ASSERT_EQ(image.width, 640);
  EXPECT_GT(CountOrangePixels(image), 5000) << "the TX90L's orange meshes are missing from the picture";
}

TEST(HeadlessScreenshot, BadArgumentsExitTwo) {
  const auto r = RunCommand(Quote(BuiltExecutable("sketchmimic-editor")) + " --headless --size 12 --screenshot /tmp/x.png");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--size"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace sketchmimic
