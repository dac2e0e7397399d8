// The music on the editor's timeline (issue 27, item 8): the document names a
// file (SceneAudio); this decodes it on a thread of its own (a few minutes of
// FLAC take a second) and keeps the clip and its waveform for drawing and
// playback. The UI thread only asks and draws.
#pragma once

#include <future>
#include <memory>
#include <string>

#include "io/audio.hpp"

namespace sketchmimic::ui {

struct DecodedAudio {
  AudioClip clip;
  Waveform waveform;
};

/// Decodes the file and makes its waveform (any thread).
Expected<std::shared_ptr<const DecodedAudio>> DecodeAudio(const std::string& path);

class AudioTrack {
 public:
  /// Shows `decoded`, decoded elsewhere (the file browser's thread), as `path`.
  void Adopt(const std::string& path, std::shared_ptr<const DecodedAudio> decoded);
  /// The file the document names ("": none). A new path starts its decode;
  /// the last decoded clip stays shown until the new one is ready.
  void Want(const std::string& path);
  /// Takes a finished decode; true when what is shown changed.
  bool Poll();
  /// Blocks until the decode asked for is done (scripts, headless, tests).
  void Wait();
  /// The decoded clip of the wanted path, or null (none, still decoding, or failed).
  const DecodedAudio* audio() const { return shown_path_ == wanted_ ? shown_.get() : nullptr; }
  std::shared_ptr<const DecodedAudio> shared_audio() const {
    return shown_path_ == wanted_ ? shown_ : nullptr;
  }
  /// Why the wanted file could not be decoded (names the file), else "".
  const std::string& error() const { return error_; }

 private:
  void Start(const std::string& path);

  std::string wanted_;
  std::string pending_path_;
  std::future<Expected<std::shared_ptr<const DecodedAudio>>> pending_;
  std::string shown_path_;
  std::shared_ptr<const DecodedAudio> shown_;
  std::string error_;
};

}  // namespace sketchmimic::ui
