// The file browser's logic (issue 14, defect 8), replaying the defect's
// steps without GL: it forgot its folder, hid a scene saved without its
// extension, listed PNGs for trajectories, had no path field or new-folder
// button, and closed on an error.
#include "state/file_browser_state.hpp"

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
  b.set_home((root_ / "examples").string());
  b.Open("scene", (root_ / "examples").string(), {".scene.json"}, /*save=*/true, "sketch.scene.json");
  EXPECT_EQ(b.dir(), (root_ / "examples").string());
  ASSERT_TRUE(b.GoTo((root_ / "mine").string()).ok());
  ASSERT_TRUE(b.Confirm("take2", Write)) << b.error;  // typed without the extension
  EXPECT_TRUE(fs::exists(root_ / "mine" / "take2.scene.json"));
  b.Open("scene", (root_ / "examples").string(), {".scene.json"}, /*save=*/false, "");
  EXPECT_EQ(b.dir(), (root_ / "mine").string()) << "Open starts in the folder the scene was saved to";
  ASSERT_EQ(b.files().size(), 1u);
  EXPECT_EQ(b.files()[0], "take2.scene.json");
  // Issue 27, item 4: every kind starts in the last folder used, of any kind.
  b.Open("trajectory csv", "", {".csv"}, true, "trajectory.csv");
  EXPECT_EQ(b.dir(), (root_ / "mine").string());
}

// Issue 27, item 4: dialogs started in the program's working folder. Now:
// the last folder used (any kind), else the scene's folder, else home.
TEST_F(FileBrowserStateTest, StartsInTheLastFolderUsedThenTheScenesFolderThenHome) {
  fs::create_directories(root_ / "home");
  FileBrowserState b;
  b.set_home((root_ / "home").string());
  b.Open("robot", (root_ / "examples").string(), {".urdf"}, false, "");
  EXPECT_EQ(b.dir(), (root_ / "home").string()) << "nothing used, no scene: home";
  EXPECT_EQ(b.examples_dir(), (root_ / "examples").string()) << "the shipped files are a place to go to";
  b.set_scene_dir((root_ / "mine").string());
  b.Open("trajectory csv", "", {".csv"}, true, "trajectory.csv");
  EXPECT_EQ(b.dir(), (root_ / "mine").string()) << "the scene's folder";
  ASSERT_TRUE(b.GoTo((root_ / "examples").string()).ok());
  ASSERT_TRUE(b.Confirm("t.csv", Write)) << b.error;
  b.Open("screenshot", "", {".png"}, true, "shot.png");
  EXPECT_EQ(b.dir(), (root_ / "examples").string()) << "the last folder used comes first";
  // A last folder that has gone: the scene's folder again.
  fs::remove_all(root_ / "examples");
  b.Open("screenshot", "", {".png"}, true, "shot.png");
  EXPECT_EQ(b.dir(), (root_ / "mine").string());
}

// Issue 27, item 4: a refused export forgot the folder the user had gone to.
TEST_F(FileBrowserStateTest, ARefusedChoiceKeepsItsFolder) {
  FileBrowserState b;
  b.set_home(root_.string());
  b.Open("trajectory csv", "", {".csv"}, true, "trajectory.csv");
  ASSERT_TRUE(b.GoTo("mine").ok());
  EXPECT_FALSE(b.Confirm("t.csv", [](const std::string&) { return InvalidInput("the result is not feasible"); }));
  EXPECT_NE(b.error.find("not feasible"), std::string::npos);
  EXPECT_TRUE(b.RecentOfKind().empty()) << "a refused file is not a recent one";
  b.Open("trajectory csv", "", {".csv"}, true, "trajectory.csv");
  EXPECT_EQ(b.dir(), (root_ / "mine").string());
}

// Issue 27, item 4: Enter never saves into a folder the user did not choose.
// A folder typed but not gone to (or one that does not exist) leaves the
// field and the list disagreeing: Save refuses and says what to do.
TEST_F(FileBrowserStateTest, SaveRefusesWhileTheFolderFieldNamesAnotherFolder) {
  FileBrowserState b;
  b.set_home(root_.string());
  b.Open("path", "", {".json"}, true, "path.json");
  EXPECT_EQ(b.folder_field, root_.string());
  b.folder_field = (root_ / "mine").string();  // typed, Enter not pressed there
  EXPECT_FALSE(b.Confirm("p", Write));
  EXPECT_NE(b.error.find("press Go"), std::string::npos) << b.error;
  EXPECT_FALSE(fs::exists(root_ / "p.json")) << "nothing saved in the folder shown";
  b.folder_field = (root_ / "mine" / "typo").string();
  EXPECT_FALSE(b.GoTo(b.folder_field).ok());
  EXPECT_FALSE(b.Confirm("p", Write));
  EXPECT_FALSE(fs::exists(root_ / "p.json"));
  ASSERT_TRUE(b.GoTo((root_ / "mine").string()).ok());
  EXPECT_EQ(b.folder_field, (root_ / "mine").string()) << "going there sets the field";
  EXPECT_TRUE(b.Confirm("p", Write)) << b.error;
  EXPECT_TRUE(fs::exists(root_ / "mine" / "p.json"));
}

// Issue 27, item 4: recent files, newest first, of the kind asked for, kept
// between sessions; the first dialog of the next session starts where the
// last file was chosen.
TEST_F(FileBrowserStateTest, RecentFilesAreKeptBetweenSessions) {
  const std::string list = (root_ / "recent-files.txt").string();
  {
    FileBrowserState b;
    b.set_home(root_.string());
    b.Open("scene", "", {".scene.json"}, true, "a.scene.json");
    ASSERT_TRUE(b.GoTo("mine").ok());
    ASSERT_TRUE(b.Confirm("a", Write));
    b.Open("path", "", {".json"}, true, "p.json");
    ASSERT_TRUE(b.GoTo((root_ / "examples").string()).ok());
    ASSERT_TRUE(b.Confirm("p", Write));
    b.Open("scene", "", {".scene.json"}, true, "b.scene.json");
    ASSERT_TRUE(b.Confirm("a", Write));  // in the last folder used
    b.Open("path", "", {".json"}, true, "p.json");
    ASSERT_TRUE(b.Confirm("p", Write));
    ASSERT_TRUE(b.Confirm("a.scene.json", Write)) << "chosen again: to the front, once";
    EXPECT_EQ(b.recent(), (std::vector<std::string>{(root_ / "examples" / "a.scene.json").string(),
                                                    (root_ / "examples" / "p.json").string(),
                                                    (root_ / "mine" / "a.scene.json").string()}));
    b.SaveRecent(list);
  }
  fs::remove(root_ / "mine" / "a.scene.json");
  FileBrowserState next;
  next.set_home(root_.string());
  next.LoadRecent(list);
  next.Open("scene", "", {".scene.json"}, false, "");
  EXPECT_EQ(next.dir(), (root_ / "examples").string());
  EXPECT_EQ(next.RecentOfKind(), std::vector<std::string>{(root_ / "examples" / "a.scene.json").string()})
      << "of the kind, and still there";
}

TEST_F(FileBrowserStateTest, ListsOnlyTheKindAskedFor) {
  for (const char* f : {"a.csv", "b.png", "c.scene.json", "d.json"}) ASSERT_TRUE(Write((root_ / "mine" / f).string()).ok());
  FileBrowserState b;
  b.set_home((root_ / "mine").string());
  b.Open("trajectory csv", (root_ / "mine").string(), {".csv"}, true, "trajectory.csv");
  EXPECT_EQ(b.files(), std::vector<std::string>{"a.csv"});
  b.Open("scene", (root_ / "mine").string(), {".scene.json"}, false, "");
  EXPECT_EQ(b.files(), std::vector<std::string>{"c.scene.json"});
  b.Open("path", (root_ / "mine").string(), {".json"}, true, "path.json");
  EXPECT_EQ(b.files(), (std::vector<std::string>{"c.scene.json", "d.json"}));
}

TEST_F(FileBrowserStateTest, ThePathFieldAndNewFolderGoWhereTheySay) {
  FileBrowserState b;
  b.set_home(root_.string());
  b.Open("screenshot", "", {".png"}, true, "shot.png");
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
  b.set_home((root_ / "mine").string());
  b.Open("scene", (root_ / "mine").string(), {".scene.json"}, false, "");
  EXPECT_FALSE(b.Confirm("gone.scene.json", Write));
  EXPECT_NE(b.error.find("gone.scene.json"), std::string::npos) << b.error;
  // The callback's own failure (a file that does not read) is shown the same way.
  ASSERT_TRUE(Write((root_ / "mine" / "bad.scene.json").string()).ok());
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
