// The music's sound as the clock (issue 27, item 8), against a sound device
// made here: a thread that pulls 256 frames every 5.8 ms (22.05 kHz), as
// SDL's does. Also under ThreadSanitizer: the device's thread and the UI's.
#include "state/music_player.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>

#include "state/clock.hpp"
#include "support/test_support.hpp"

namespace sketchmimic::ui {
namespace {

class ThreadSink : public AudioSink {
 public:
  ~ThreadSink() override { Stop(); }
  Status Open(int rate, int channels, Fill fill) override {
    Stop();
    rate_ = rate;
    channels_ = channels;
    fill_ = std::move(fill);
    run_ = true;
    thread_ = std::thread([this] {
      std::vector<float> buffer(256 * static_cast<size_t>(channels_));
      auto next = std::chrono::steady_clock::now();
      while (run_) {
        if (!paused_) fill_(buffer.data(), 256);
        next += std::chrono::microseconds(static_cast<long>(256e6 / rate_));
        std::this_thread::sleep_until(next);
      }
    });
    return Status::Ok();
  }
  void Pause(bool paused) override { paused_ = paused; }
  double latency() const override { return 256.0 / rate_; }
  std::string name() const override { return "test"; }

 private:
  void Stop() {
    run_ = false;
    if (thread_.joinable()) thread_.join();
  }
  int rate_ = 1, channels_ = 1;
  Fill fill_;
  std::atomic<bool> run_{false}, paused_{true};
  std::thread thread_;
};

void PlayFor(MusicPlayer& music, Playback& playback, const SceneAudio& audio,
             const std::shared_ptr<const DecodedAudio>& decoded, double seconds) {
  const double end = SteadySeconds() + seconds;
  double last = SteadySeconds();
  while (SteadySeconds() < end) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    const double now = SteadySeconds();
    playback.Advance(now - last, 100.0);
    last = now;
    music.Follow(playback, audio, decoded);
  }
}

TEST(MusicPlayer, TheSoundIsTheClockAndFollowsSeeksAndPauses) {
  auto decoded = DecodeAudio(testing::SourcePath("assets/audio/click_120bpm.wav"));
  ASSERT_TRUE(decoded.ok()) << decoded.status().message();
  MusicPlayer music(std::make_unique<ThreadSink>(), SteadySeconds);
  SceneAudio audio;
  audio.offset = 0.5;  // the file starts half a second into the timeline
  Playback playback;
  playback.time = 1.0;
  const double start = SteadySeconds();
  PlayFor(music, playback, audio, *decoded, 0.4);
  ASSERT_TRUE(music.sounding()) << music.error();
  const double elapsed = SteadySeconds() - start;
  EXPECT_NEAR(playback.time, 1.0 + elapsed, 0.05) << "the sound keeps real time";
  EXPECT_EQ(playback.time, music.followed_robot_time());
  EXPECT_NEAR(music.followed_robot_time(), music.followed_device_time(), 1.0 / 30.0)
      << "the robot shows what the device plays (by the frames it pulled)";
  EXPECT_NEAR(music.seek_frame(), 0.5 * 22050, 0.03 * 22050) << "timeline 1.0 s (one frame later) is the file's 0.5 s";

  playback.Seek(5.0, 100.0, true);  // the timeline, a frame step, a loop's wrap
  PlayFor(music, playback, audio, *decoded, 0.1);
  EXPECT_NEAR(music.seek_frame(), 4.5 * 22050, 0.05 * 22050) << "the sound went where the robot went";
  EXPECT_NEAR(music.HeardAt(), playback.time, 1.0 / 30.0);
  // A slow frame (a G1 scene at 7 fps) is no seek: the sound plays on and the robot follows it.
  const long seek = music.seek_frame();
  std::this_thread::sleep_for(std::chrono::milliseconds(150));
  playback.Advance(0.15, 100.0);
  music.Follow(playback, audio, *decoded);
  EXPECT_EQ(music.seek_frame(), seek);
  EXPECT_EQ(playback.time, music.followed_robot_time());

  playback.playing = false;
  music.Follow(playback, audio, *decoded);
  EXPECT_FALSE(music.sounding());
  EXPECT_TRUE(std::isnan(music.HeardAt()));
  playback.playing = true;
  playback.speed = 2.0f;
  music.Follow(playback, audio, *decoded);
  EXPECT_FALSE(music.sounding()) << "silent at other speeds";
}

}  // namespace
}  // namespace sketchmimic::ui
