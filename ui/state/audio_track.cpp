#include "state/audio_track.hpp"

#include <chrono>

namespace sketchmimic::ui {

Expected<std::shared_ptr<const DecodedAudio>> DecodeAudio(const std::string& path) {
  auto clip = ReadAudioFile(path);
  if (!clip.ok()) return clip.status();
  auto decoded = std::make_shared<DecodedAudio>();
  decoded->waveform = MakeWaveform(*clip);
  decoded->clip = std::move(*clip);
  return std::shared_ptr<const DecodedAudio>(std::move(decoded));
}

void AudioTrack::Adopt(const std::string& path, std::shared_ptr<const DecodedAudio> decoded) {
  wanted_ = shown_path_ = path;
  shown_ = std::move(decoded);
  error_.clear();
}

void AudioTrack::Want(const std::string& path) {
  if (path == wanted_) return;
  wanted_ = path;
  error_.clear();
  if (path.empty() || path == shown_path_) return;
  // A decode of a path no longer wanted finishes on its own thread first
  // (Poll then starts the wanted one): dropping its future would block.
  if (!pending_.valid()) Start(path);
}

void AudioTrack::Start(const std::string& path) {
  pending_path_ = path;
  pending_ = std::async(std::launch::async, DecodeAudio, path);
}

bool AudioTrack::Poll() {
  if (!pending_.valid() || pending_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return false;
  auto decoded = pending_.get();
  const std::string path = pending_path_;
  pending_path_.clear();
  if (path != wanted_) {
    if (!wanted_.empty() && wanted_ != shown_path_) Start(wanted_);
    return false;
  }
  if (!decoded.ok()) {
    error_ = decoded.status().message();
    return true;
  }
  shown_ = std::move(*decoded);
  shown_path_ = path;
  return true;
}

void AudioTrack::Wait() {
  while (pending_.valid()) {
    pending_.wait();
    Poll();
  }
}

}  // namespace sketchmimic::ui
