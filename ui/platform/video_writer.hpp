// A video of the editor's playback (issue 27, item 14): frames of RGBA pixels
// encoded to MP4 (H.264 where Debian's libavcodec has libx264, else MPEG-4
// Part 2) or an animated GIF, by FFmpeg's libraries, chosen by the file's
// extension. The only file that includes FFmpeg (the architecture test
// holds it). The stream is muxed in memory (fragmented MP4 needs no
// seeking) and written with WriteFileAtomic at Finish, like every output:
// a failed or cancelled video leaves nothing, a device is streamed into and
// a block device refused.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/status.hpp"

namespace sketchmimic::ui {

class VideoWriter {
 public:
  /// ".mp4" or ".gif" (case-insensitive); width and height >= 16 (an MP4's
  /// are made even by dropping a column or row). InvalidInput naming the file
  /// for another extension or size.
  static Expected<std::unique_ptr<VideoWriter>> Open(const std::string& path, int width, int height, int fps);
  /// The extension's check alone (before the frame's size is known).
  static Status CheckPath(const std::string& path);
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  /// One frame: width x height RGBA pixels, top row first (as ReadPixels gives them).
  Status AddFrame(const std::vector<uint8_t>& rgba);
  /// Flushes the encoder and writes the file.
  Status Finish();

  int frames() const;
  /// "H.264", "MPEG-4" or "GIF".
  const std::string& codec() const;

 private:
  struct Impl;
  explicit VideoWriter(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace sketchmimic::ui
