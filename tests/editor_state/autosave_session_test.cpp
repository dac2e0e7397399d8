// The editor's autosave session, out of App (issue 26, item 3): a save once
// what it would write stays put for half a second, the first failure said
// once, an orphan offered and taken or discarded, and the file kept at exit
// only when a signal closed the editor.
#include "state/autosave.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "support/test_support.hpp"

namespace sketchmimic::ui {
namespace {

namespace fs = std::filesystem;

TEST(AutosaveSession, SavesOnceWhatItWouldWriteHasStayedPut) {
  AutosaveSession session;
  EXPECT_FALSE(session.Due(1, 0.0));  // changed just now
  EXPECT_FALSE(session.Due(1, 0.4));
  EXPECT_TRUE(session.Due(1, 0.6));   // quiet for half a second
  EXPECT_FALSE(session.Due(1, 5.0));  // saved already
  EXPECT_FALSE(session.Due(2, 5.0));  // a drag: every frame a new key
  EXPECT_FALSE(session.Due(3, 5.3));
  EXPECT_FALSE(session.Due(3, 5.7));
  EXPECT_TRUE(session.Due(3, 5.9));
}

TEST(AutosaveSession, SaysTheFirstFailureOnce) {
  AutosaveSession session;
  EXPECT_EQ(session.Saved(Status::Ok()), "");
  EXPECT_EQ(session.Saved(IoError("disk full")), "autosave failed: disk full");
  EXPECT_EQ(session.Saved(IoError("disk full")), "");
}

TEST(AutosaveSession, OffByChoiceOrWhenItsFolderCannotBeMade) {
  AutosaveSession off;
  EXPECT_TRUE(off.Start("").ok());
  EXPECT_TRUE(off.started());
  EXPECT_FALSE(off.enabled());
  EXPECT_EQ(off.path(), "");
  testing::TempDir dir;
  const std::string file = dir.Write("not_a_folder", "x");
  AutosaveSession blocked;
  const Status s = blocked.Start(file + "/state");
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("cannot create the autosave folder"), std::string::npos) << s.message();
  EXPECT_FALSE(blocked.enabled());
  EXPECT_FALSE(blocked.offer());
}

TEST(AutosaveSession, OffersAnOrphanOnceAndDiscardsIt) {
  testing::TempDir dir;
  // pid 2^22 + 1 is above Linux's pid_max: no process has it.
  const std::string orphan = dir.Write("autosave-4194305.scene.json", "{}");
  AutosaveSession session;
  ASSERT_TRUE(session.Start(dir.path()).ok());
  ASSERT_TRUE(session.offer());
  EXPECT_EQ(*session.offer(), orphan);
  EXPECT_TRUE(session.offer_popup());
  session.DiscardOffer();
  EXPECT_FALSE(session.offer());
  EXPECT_FALSE(fs::exists(orphan));
  std::ofstream(orphan) << "{}";
  AutosaveSession again;
  ASSERT_TRUE(again.Start(dir.path()).ok());
  EXPECT_EQ(again.TakeOffer(), orphan);
  EXPECT_FALSE(again.offer());
  EXPECT_TRUE(fs::exists(orphan));  // taken to be restored: the editor removes it once opened
}

TEST(AutosaveSession, KeepsItsFileOnlyWhenASignalClosedTheEditor) {
  testing::TempDir dir;
  AutosaveSession clean;
  ASSERT_TRUE(clean.Start(dir.path()).ok());
  ASSERT_TRUE(clean.enabled());
  std::ofstream(clean.path()) << "{}";
  clean.Finish();
  EXPECT_FALSE(fs::exists(clean.path()));
  AutosaveSession closed;
  ASSERT_TRUE(closed.Start(dir.path()).ok());
  EXPECT_FALSE(closed.KeepForSignal(/*saved=*/false, "SIGTERM"));  // nothing written: nothing to keep
  std::ofstream(closed.path()) << "{}";
  EXPECT_TRUE(closed.KeepForSignal(true, "SIGTERM"));
  closed.Finish();
  EXPECT_TRUE(fs::exists(closed.path()));
  EXPECT_EQ(Autosave::ClosedBy(closed.path()), "SIGTERM");
}

}  // namespace
}  // namespace sketchmimic::ui
