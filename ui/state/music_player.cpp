#include "state/music_player.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sketchmimic::ui {

MusicPlayer::MusicPlayer(std::unique_ptr<AudioSink> sink, std::function<double()> now)
    : sink_(std::move(sink)), now_(std::move(now)) {}

MusicPlayer::~MusicPlayer() {
  if (sink_) sink_->Pause(true);
  sink_.reset();  // its thread stops before the fields it reads go
}

long MusicPlayer::seek_frame() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return seek_frame_;
}

void MusicPlayer::Fill(float* out, int frames) {
  std::lock_guard<std::mutex> lock(mutex_);
  const int channels = std::max(1, open_channels_);
  std::fill(out, out + static_cast<size_t>(frames) * channels, 0.0f);
  if (decoded_ && decoded_->clip.channels == channels) {
    const AudioClip& clip = decoded_->clip;
    const long first = std::max(0L, next_frame_), last = std::min(clip.frames(), next_frame_ + frames);
    if (last > first) {
      std::copy(clip.samples.begin() + first * channels, clip.samples.begin() + last * channels,
                out + (first - next_frame_) * channels);
    }
  }
  anchor_frame_ = next_frame_;
  anchor_time_ = now_() + (sink_ ? sink_->latency() : 0.0);
  next_frame_ += frames;
  pulled_ += frames;
}

void MusicPlayer::Seek(double timeline_t) {
  std::lock_guard<std::mutex> lock(mutex_);
  const double rate = decoded_ ? decoded_->clip.sample_rate : 0.0;
  next_frame_ = std::lround((timeline_t - offset_) * rate);
  seek_frame_ = anchor_frame_ = next_frame_;
  anchor_time_ = now_() + (sink_ ? sink_->latency() : 0.0);
  pulled_ = 0;
}

double MusicPlayer::HeardAt() const {
  if (!sounding_) return std::numeric_limits<double>::quiet_NaN();
  std::lock_guard<std::mutex> lock(mutex_);
  return HeardAtLocked();
}

double MusicPlayer::HeardAtLocked() const {
  if (!decoded_) return std::numeric_limits<double>::quiet_NaN();
  const double rate = decoded_->clip.sample_rate;
  // Before the anchor the samples of an earlier fill are still heard: hold.
  // Nothing past what the device was given can be heard (a stalled device thread).
  const double heard =
      std::min(static_cast<double>(next_frame_), anchor_frame_ + std::max(0.0, now_() - anchor_time_) * rate);
  return offset_ + heard / rate;
}

void MusicPlayer::Follow(Playback& playback, const SceneAudio& audio, std::shared_ptr<const DecodedAudio> decoded) {
  const bool want = sink_ && decoded && playback.playing && playback.speed == 1.0f;
  if (!want) {
    if (sounding_) sink_->Pause(true);
    sounding_ = false;
    return;
  }
  const AudioClip& clip = decoded->clip;
  if (clip.sample_rate != open_rate_ || clip.channels != open_channels_) {
    sink_->Pause(true);
    sounding_ = false;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      open_rate_ = clip.sample_rate;
      open_channels_ = clip.channels;
    }
    const Status s = sink_->Open(clip.sample_rate, clip.channels, [this](float* out, int frames) { Fill(out, frames); });
    if (!s.ok()) {
      error_ = s.message();
      open_rate_ = open_channels_ = 0;
      return;
    }
    error_.clear();
  }
  bool moved = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    moved = decoded_ != decoded || offset_ != audio.offset;
    decoded_ = std::move(decoded);
    offset_ = audio.offset;
  }
  double heard = std::numeric_limits<double>::quiet_NaN(), device = heard;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (sounding_) heard = HeardAtLocked();
    const double rate = decoded_->clip.sample_rate;
    device = offset_ + static_cast<double>(seek_frame_ + pulled_.load()) / rate - sink_->latency();
  }
  const bool jumped = &playback != clock_ || playback.jumps != clock_jumps_;
  clock_ = &playback;
  clock_jumps_ = playback.jumps;
  if (!sounding_ || moved || jumped || !std::isfinite(heard)) {
    Seek(playback.time);
    if (!sounding_) sink_->Pause(false);
    sounding_ = true;
    followed_robot_ = followed_device_ = std::numeric_limits<double>::quiet_NaN();
    return;
  }
  playback.time = heard;  // the sound is the clock
  followed_robot_ = heard;
  followed_device_ = device;
}

}  // namespace sketchmimic::ui
