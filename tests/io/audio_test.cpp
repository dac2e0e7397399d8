// Music on the timeline (issue 27, item 8): decoding through the sndfile
// plug-in, the waveform's peaks, the beat grid and the scene's "audio" part.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "io/audio.hpp"
#include "io/scene_io.hpp"
#include "support/test_support.hpp"

namespace sketchmimic {
namespace {

using testing::SourcePath;
using testing::TempDir;

// The shipped click track: a click on every beat at 120 bpm (0.5 s apart),
// decaying in ~0.1 s, over a pad of at most 0.12.
TEST(Audio, TheShippedClickTrackDecodesWithItsBeatsInTheWaveform) {
  auto clip = ReadAudioFile(SourcePath("assets/audio/click_120bpm.wav"));
  ASSERT_TRUE(clip.ok()) << clip.status().message();
  EXPECT_EQ(clip->sample_rate, 22050);
  EXPECT_EQ(clip->channels, 1);
  EXPECT_NEAR(clip->duration(), 8.0, 1e-9);
  const Waveform w = MakeWaveform(*clip, 0.01);
  EXPECT_NEAR(w.bucket_seconds, 0.01, 1e-4);
  EXPECT_NEAR(w.duration(), 8.0, 0.011);
  for (int beat = 0; beat < 16; ++beat) {
    const double t = 0.5 * beat;
    const auto [lo, hi] = w.Range(t, t + 0.02);
    EXPECT_GT(hi, 0.4f) << "a click at " << t << " s";
    EXPECT_LT(lo, -0.4f) << "a click at " << t << " s";
    const auto [qlo, qhi] = w.Range(t + 0.3, t + 0.45);
    EXPECT_LT(qhi, 0.15f) << "quiet between the clicks after " << t << " s";
    EXPECT_GT(qlo, -0.15f);
  }
  EXPECT_EQ(w.Range(-2.0, -1.0), (std::pair<float, float>(0.0f, 0.0f))) << "before the clip: silence";
  EXPECT_EQ(w.Range(9.0, 10.0), (std::pair<float, float>(0.0f, 0.0f))) << "after the clip: silence";
}

TEST(Audio, ABadFileIsRefusedNamingIt) {
  TempDir dir;
  const std::string missing = dir.path() + "/none.wav";
  auto read = ReadAudioFile(missing);
  ASSERT_FALSE(read.ok());
  EXPECT_EQ(read.status().code(), StatusCode::kNotFound);
  EXPECT_NE(read.status().message().find(missing), std::string::npos) << read.status().message();
  const std::string text = dir.path() + "/notes.wav";
  std::ofstream(text) << "these are not samples\n";
  read = ReadAudioFile(text);
  ASSERT_FALSE(read.ok());
  EXPECT_NE(read.status().message().find(text + ": cannot read audio"), std::string::npos) << read.status().message();
  const std::string empty = dir.path() + "/empty.flac";
  std::ofstream{empty};
  EXPECT_FALSE(ReadAudioFile(empty).ok());
  EXPECT_FALSE(ReadAudioFile(dir.path()).ok()) << "a folder";
}

TEST(Audio, TheBeatGridListsAndSnapsToItsBeats) {
  BeatGrid grid;
  EXPECT_TRUE(grid.Beats(0.0, 10.0).empty()) << "off";
  EXPECT_EQ(grid.Snap(1.234), 1.234);
  grid.bpm = 120.0;
  grid.phase = 0.25;
  const std::vector<double> beats = grid.Beats(0.0, 2.0);
  ASSERT_EQ(beats.size(), 4u);
  for (size_t k = 0; k < beats.size(); ++k) EXPECT_NEAR(beats[k], 0.25 + 0.5 * k, 1e-12);
  EXPECT_NEAR(grid.Snap(1.1), 1.25, 1e-12);
  EXPECT_NEAR(grid.Snap(-0.1), -0.25, 1e-12);
  EXPECT_EQ(grid.Beats(0.0, 1000.0, 10).size(), 10u) << "capped";
  EXPECT_TRUE(ValidateBeatGrid(grid).ok());
  grid.bpm = 0.5;
  EXPECT_FALSE(ValidateBeatGrid(grid).ok());
  grid.bpm = std::nan("");
  EXPECT_FALSE(ValidateBeatGrid(grid).ok());
}

TEST(Audio, ASceneKeepsItsMusicAndItsBeatGrid) {
  auto scene = ReadSceneFile(SourcePath("assets/scenes/planar4_loops_music.scene.json"));
  ASSERT_TRUE(scene.ok()) << scene.status().message();
  ASSERT_TRUE(scene->audio.has_value());
  EXPECT_EQ(scene->audio->file, "../audio/click_120bpm.wav");
  EXPECT_TRUE(ReadAudioFile(scene->audio->file_resolved).ok()) << scene->audio->file_resolved;
  EXPECT_EQ(scene->audio->beats.bpm, 120.0);
  scene->audio->offset = -1.5;
  scene->audio->beats.phase = 0.125;
  auto text = FormatSceneJson(*scene);
  ASSERT_TRUE(text.ok()) << text.status().message();
  auto again = ParseSceneJson(*text, "again.scene.json", SourcePath("assets/scenes"));
  ASSERT_TRUE(again.ok()) << again.status().message();
  ASSERT_TRUE(again->audio.has_value());
  EXPECT_EQ(*again->audio, *scene->audio);
  auto without = ReadSceneFile(SourcePath("assets/scenes/planar4_loops.scene.json"));
  ASSERT_TRUE(without.ok());
  EXPECT_FALSE(without->audio.has_value());
}

// Issue 27, item 11: the timeline's frame rate is kept; other rates are refused.
TEST(Audio, ASceneKeepsItsTimelinesFrameRate) {
  auto scene = ReadSceneFile(SourcePath("assets/scenes/planar4_loops_music.scene.json"));
  ASSERT_TRUE(scene.ok());
  EXPECT_FALSE(scene->frame_rate.has_value());
  scene->frame_rate = 24;
  auto text = FormatSceneJson(*scene);
  ASSERT_TRUE(text.ok());
  auto again = ParseSceneJson(*text, "fps.scene.json", SourcePath("assets/scenes"));
  ASSERT_TRUE(again.ok()) << again.status().message();
  EXPECT_EQ(again->frame_rate, 24);
  std::string t = *text;
  t.replace(t.find("\"frame_rate\": 24"), 17, "\"frame_rate\": 29");
  auto bad = ParseSceneJson(t, "fps.scene.json", SourcePath("assets/scenes"));
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("fps.scene.json: timeline.frame_rate: expected 24, 25, 30 or 60"), std::string::npos)
      << bad.status().message();
}

TEST(Audio, ASceneWithBadMusicSettingsIsRefusedNamingTheField) {
  auto base = ReadSceneFile(SourcePath("assets/scenes/planar4_loops_music.scene.json"));
  ASSERT_TRUE(base.ok());
  auto text = FormatSceneJson(*base);
  ASSERT_TRUE(text.ok());
  const auto refusal = [&](const std::string& from, const std::string& to) {
    std::string t = *text;
    const size_t at = t.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at == std::string::npos) return std::string();
    t.replace(at, from.size(), to);
    auto parsed = ParseSceneJson(t, "music.scene.json", SourcePath("assets/scenes"));
    return parsed.ok() ? std::string("(accepted)") : parsed.status().message();
  };
  EXPECT_NE(refusal("\"bpm\": 120.0", "\"bpm\": -3").find("music.scene.json: audio.bpm"), std::string::npos);
  EXPECT_NE(refusal("\"bpm\": 120.0", "\"bpm\": \"fast\"").find("audio.bpm"), std::string::npos);
  EXPECT_NE(refusal("\"offset\": 0.0", "\"offset\": 1e9").find("audio.offset"), std::string::npos);
  EXPECT_NE(refusal("\"offset\": 0.0", "\"ofset\": 0.0").find("unknown key \"ofset\""), std::string::npos);
  EXPECT_NE(refusal("\"file\": \"../audio/click_120bpm.wav\"", "\"file\": 7").find("audio.file"), std::string::npos);
}

}  // namespace
}  // namespace sketchmimic
