// The music's sound in step with the robot (issue 27, item 8). A sound device
// (AudioSink: platform/sdl_audio, SDL2) pulls samples on its own thread;
// while the robot plays at x1 the music is the clock: the time shown is the
// timeline time of the sample heard now, so picture and sound cannot drift.
// A seek, a loop's wrap or a jump of more than 0.1 s moves the sound to the
// robot instead. At other speeds, paused, or without music it is silent.
#pragma once

#include <atomic>
#include <functional>
#include <limits>
#include <memory>
#include <mutex>
#include <string>

#include "io/scene_io.hpp"
#include "state/audio_track.hpp"
#include "state/playback.hpp"

namespace sketchmimic::ui {

/// A sound device that pulls interleaved float frames on its own thread.
class AudioSink {
 public:
  using Fill = std::function<void(float* out, int frames)>;
  virtual ~AudioSink() = default;
  /// Starts pulling `channels`-interleaved frames at `rate` Hz (paused);
  /// replaces what was open. The error says why there is no sound.
  virtual Status Open(int rate, int channels, Fill fill) = 0;
  virtual void Pause(bool paused) = 0;
  /// Seconds from a fill to its first sample being heard.
  virtual double latency() const = 0;
  /// "ALSA", "dummy (no sound device)", ...
  virtual std::string name() const = 0;
};

class MusicPlayer {
 public:
  /// `now` is the editor's clock (SteadySeconds; tests give their own).
  MusicPlayer(std::unique_ptr<AudioSink> sink, std::function<double()> now);
  ~MusicPlayer();
  MusicPlayer(const MusicPlayer&) = delete;
  MusicPlayer& operator=(const MusicPlayer&) = delete;

  /// Once a frame, after playback.Advance: sounds the music at the robot's
  /// time, or sets the robot's time to the music's (see above).
  void Follow(Playback& playback, const SceneAudio& audio, std::shared_ptr<const DecodedAudio> decoded);
  /// The timeline time of the sample heard now; NaN when silent.
  double HeardAt() const;
  bool sounding() const { return sounding_; }
  /// Why there is no sound ("" when there is, or nothing was asked yet).
  const std::string& error() const { return error_; }
  std::string device() const { return sink_ ? sink_->name() : std::string(); }
  /// What the device pulled since the last seek, and the clip frame that seek
  /// started at: an account of the sound independent of HeardAt (tests).
  long frames_pulled() const { return pulled_.load(); }
  long seek_frame() const;
  /// At the last Follow that set the robot's time: that time, and the device's
  /// own account of what it was playing then (timeline seconds: the frames it
  /// pulled since the seek, less one buffer). NaN before any.
  double followed_robot_time() const { return followed_robot_; }
  double followed_device_time() const { return followed_device_; }
  double latency() const { return sink_ ? sink_->latency() : 0.0; }

 private:
  void Fill(float* out, int frames);
  void Seek(double timeline_t);
  double HeardAtLocked() const;

  std::unique_ptr<AudioSink> sink_;
  std::function<double()> now_;
  std::string error_;
  bool sounding_ = false;
  int open_rate_ = 0, open_channels_ = 0;
  const Playback* clock_ = nullptr;  ///< The clock followed last, and its jumps then.
  unsigned clock_jumps_ = 0;

  mutable std::mutex mutex_;  ///< The fields below, shared with the device's thread.
  std::shared_ptr<const DecodedAudio> decoded_;
  double offset_ = 0.0;       ///< Timeline seconds of the clip's first frame.
  long next_frame_ = 0;       ///< The clip frame the next fill starts at (negative: silence first).
  long seek_frame_ = 0;
  long anchor_frame_ = 0;     ///< Heard at anchor_time_.
  double anchor_time_ = 0.0;
  std::atomic<long> pulled_{0};
  double followed_robot_ = std::numeric_limits<double>::quiet_NaN();
  double followed_device_ = std::numeric_limits<double>::quiet_NaN();
};

}  // namespace sketchmimic::ui
