// The file browser's choice acted on off the UI thread (an export; issue 26,
// item 4): busy until its future is ready, taking no other choice meanwhile,
// then closed (the file a recent one) or open with the error.
#include "panels/file_browser.hpp"

#include <gtest/gtest.h>

#include <future>

#include "support/test_support.hpp"

namespace sketchmimic::ui {
namespace {

struct ChoiceRun {
  std::promise<Status> promise;
  std::vector<std::string> started, done;
  std::vector<Status> outcomes;
};

void OpenAsync(FileBrowser& browser, ChoiceRun& run, const std::string& dir) {
  browser.OpenAsync(
      "Export", "trajectory csv", "", {".csv"}, true, "t.csv",
      [&run](const std::string& p) {
        run.started.push_back(p);
        return run.promise.get_future().share();
      },
      [&run](const std::string& p, const Status& s) {
        run.done.push_back(p);
        run.outcomes.push_back(s);
      });
  ASSERT_TRUE(browser.state().GoTo(dir).ok());
}

TEST(FileBrowser, AChoiceWrittenOffTheUiThreadKeepsItBusyThenCloses) {
  testing::TempDir dir;
  FileBrowser browser;
  ChoiceRun run;
  OpenAsync(browser, run, dir.path());
  browser.Choose("first");
  ASSERT_EQ(run.started.size(), 1u);
  EXPECT_EQ(run.started[0], dir.path() + "/first.csv");
  EXPECT_TRUE(browser.busy());
  browser.Choose("second");  // busy: no second choice
  EXPECT_EQ(run.started.size(), 1u);
  browser.Poll();
  EXPECT_TRUE(browser.is_open());
  EXPECT_TRUE(run.done.empty());
  run.promise.set_value(Status::Ok());
  browser.Poll();
  EXPECT_FALSE(browser.busy());
  EXPECT_FALSE(browser.is_open());
  ASSERT_EQ(run.done.size(), 1u);
  EXPECT_TRUE(run.outcomes[0].ok());
  ASSERT_FALSE(browser.state().recent().empty());
  EXPECT_EQ(browser.state().recent().front(), dir.path() + "/first.csv");
}

TEST(FileBrowser, AChoiceThatFailsOffTheUiThreadKeepsItOpenWithTheError) {
  testing::TempDir dir;
  FileBrowser browser;
  ChoiceRun run;
  OpenAsync(browser, run, dir.path());
  browser.Choose("late");
  run.promise.set_value(InvalidInput("the result breaks a limit when re-sampled at 1 kHz"));
  browser.Wait();
  EXPECT_FALSE(browser.busy());
  EXPECT_TRUE(browser.is_open());
  EXPECT_EQ(browser.state().error, "the result breaks a limit when re-sampled at 1 kHz");
  ASSERT_EQ(run.outcomes.size(), 1u);
  EXPECT_FALSE(run.outcomes[0].ok());
  EXPECT_EQ(browser.state().dir(), dir.path());  // the folder is kept for the next try
}

}  // namespace
}  // namespace sketchmimic::ui
