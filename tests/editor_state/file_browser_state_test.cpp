// The file browser's logic (issue 14, defect 8), replaying the defect's
// steps without GL: it forgot its folder, hid a scene saved without its
// extension, listed PNGs for trajectories, had no path field or new-folder
// button, and closed on an error.
#include "file_browser_state.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "support/test_support.hpp"

namespace sketchmimic::ui {
namespace {

namespace fs = std::filesystem;

class FileBrowserStateTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("sketchmimic_browser_" + std::to_string(::getpid()) + "_" +
                                         ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    fs::create_directories(root_ / "examples");
    fs::create_directories(root_ / "mine");
  }
  void TearDown() override { fs::remove_all(root_); }
  static Status Write(const std::string& path) {
    std::ofstream(path) << "{}";
    return Status::Ok();
  }
  fs::path root_;
};

TEST_F(FileBrowserStateTest, OpenStartsWhereTheSceneWasSavedWithItsExtensionAppended) {
  FileBrowserState b;
  b.Open("scene", (root_ / "examples").string(), {".scene.json"}, /*save=*/true, "sketch.scene.json");
  EXPECT_EQ(b.dir(), (root_ / "examples").string());
  ASSERT_TRUE(b.GoTo((root_ / "mine").string()).ok());
  ASSERT_TRUE(b.Confirm("take2", Write)) << b.error;  // typed without the extension
  EXPECT_TRUE(fs::exists(root_ / "mine" / "take2.scene.json"));
  b.Open("scene", (root_ / "examples").string(), {".scene.json"}, /*save=*/false, "");
  EXPECT_EQ(b.dir(), (root_ / "mine").string()) << "Open starts in the folder the scene was saved to";
  ASSERT_EQ(b.files().size(), 1u);
  EXPECT_EQ(b.files()[0], "take2.scene.json");
  // Other kinds keep their own folders.
  b.Open("trajectory csv", root_.string(), {".csv"}, true, "trajectory.csv");
  EXPECT_EQ(b.dir(), root_.string());
}

TEST_F(FileBrowserStateTest, ListsOnlyTheKindAskedFor) {
  for (const char* f : {"a.csv", "b.png", "c.scene.json", "d.json"}) Write((root_ / "mine" / f).string());
  FileBrowserState b;
  b.Open("trajectory csv", (root_ / "mine").string(), {".csv"}, true, "trajectory.csv");
  EXPECT_EQ(b.files(), std::vector<std::string>{"a.csv"});
  b.Open("scene", (root_ / "mine").string(), {".scene.json"}, false, "");
  EXPECT_EQ(b.files(), std::vector<std::string>{"c.scene.json"});
  b.Open("path", (root_ / "mine").string(), {".json"}, true, "path.json");
  EXPECT_EQ(b.files(), (std::vector<std::string>{"c.scene.json", "d.json"}));
}

TEST_F(FileBrowserStateTest, ThePathFieldAndNewFolderGoWhereTheySay) {
  FileBrowserState b;
  b.Open("screenshot", root_.string(), {".png"}, true, "shot.png");
  EXPECT_EQ(b.folders(), (std::vector<std::string>{"examples", "mine"}));
  const Status missing = b.GoTo((root_ / "nowhere").string());
  EXPECT_EQ(missing.code(), StatusCode::kNotFound);
  EXPECT_NE(missing.message().find("nowhere"), std::string::npos);
  EXPECT_EQ(b.dir(), root_.string()) << "a bad path leaves the folder shown";
  ASSERT_TRUE(b.MakeFolder("renders").ok());
  EXPECT_EQ(b.dir(), (root_ / "renders").string());
  EXPECT_TRUE(fs::is_directory(root_ / "renders"));
  EXPECT_FALSE(b.MakeFolder("a/b").ok());
  EXPECT_FALSE(b.MakeFolder("").ok());
  b.Up();
  EXPECT_EQ(b.dir(), root_.string());
  EXPECT_FALSE(b.MakeFolder("renders").ok()) << "it exists";
  ASSERT_TRUE(b.GoTo("mine").ok()) << "relative to the folder shown";
  EXPECT_EQ(b.dir(), (root_ / "mine").string());
}

TEST_F(FileBrowserStateTest, AnErrorKeepsTheDialogOpenWithItsMessage) {
  FileBrowserState b;
  b.Open("scene", (root_ / "mine").string(), {".scene.json"}, false, "");
  EXPECT_FALSE(b.Confirm("gone.scene.json", Write));
  EXPECT_NE(b.error.find("gone.scene.json"), std::string::npos) << b.error;
  // The callback's own failure (a file that does not read) is shown the same way.
  Write((root_ / "mine" / "bad.scene.json").string());
  EXPECT_FALSE(b.Confirm("bad.scene.json", [](const std::string& p) { return InvalidInput(p + ": line 1: bad"); }));
  EXPECT_NE(b.error.find("line 1: bad"), std::string::npos);
  EXPECT_EQ(b.dir(), (root_ / "mine").string());
  // Saving into a folder that does not exist names it.
  b.Open("path", (root_ / "mine").string(), {".json"}, true, "path.json");
  EXPECT_FALSE(b.Confirm((root_ / "nowhere" / "p.json").string(), Write));
  EXPECT_NE(b.error.find("nowhere"), std::string::npos);
  EXPECT_TRUE(b.Confirm("p", Write));
  EXPECT_TRUE(b.error.empty());
  EXPECT_TRUE(fs::exists(root_ / "mine" / "p.json"));
}

}  // namespace
}  // namespace sketchmimic::ui
