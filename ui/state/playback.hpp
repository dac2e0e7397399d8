// Playback of the result: the time shown, play/pause, loop and speed.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace sketchmimic::ui {

struct Playback {
  bool playing = true, loop = true;
  double time = 0.0;    ///< May run up to 0.75 s past the end (the last pose is held there).
  float speed = 1.0f;
  /// Counts the jumps of `time` that are not playing on (a seek, a frame step,
  /// a loop's wrap): what the music follows the robot on (music_player.hpp).
  unsigned jumps = 0;
  /// The loop range (the timeline's in and out points); out < 0: the end.
  double range_in = 0.0, range_out = -1.0;
  /// The timeline's zoom: the share of each clock's length shown, [from, to] within [0, 1].
  double zoom_from = 0.0, zoom_to = 1.0;
  /// Zooms by `factor` (< 1: in) about the share `at`, keeping at least 1 % shown.
  void Zoom(double factor, double at) {
    const double span = std::clamp((zoom_to - zoom_from) * factor, 0.01, 1.0);
    const double w = zoom_to > zoom_from ? (at - zoom_from) / (zoom_to - zoom_from) : 0.5;
    Pan(at - w * span - zoom_from, span);
  }
  /// Moves the shown window by `shift` (a share of the length), `span` wide.
  void Pan(double shift, double span = -1.0) {
    if (span < 0.0) span = zoom_to - zoom_from;
    const double from = std::clamp(zoom_from + shift, 0.0, 1.0 - span);
    zoom_from = from;
    zoom_to = from + span;
  }

  double RangeIn(double duration) const { return std::clamp(range_in, 0.0, std::max(0.0, duration)); }
  double RangeOut(double duration) const {
    return range_out < 0.0 ? duration : std::clamp(range_out, RangeIn(duration), std::max(0.0, duration));
  }
  /// A range narrower than the whole motion is set.
  bool HasRange(double duration) const { return RangeIn(duration) > 0.0 || RangeOut(duration) < duration; }
  void ClearRange() {
    range_in = 0.0;
    range_out = -1.0;
  }
  /// One frame (1/fps s: the timeline's frame rate) forward or back, paused
  /// (the timeline's frame stepping), landing on a frame's time.
  void Step(int frames, double duration, int fps = 30) {
    playing = false;
    ++jumps;
    const double rate = fps > 0 ? fps : 30;
    const double frame = std::round(Shown(duration) * rate) + frames;
    time = std::clamp(frame / rate, 0.0, std::max(0.0, duration));
  }
  /// The frame shown at the frame rate (frame 0 at t = 0).
  long Frame(double duration, int fps) const { return std::lround(std::floor(Shown(duration) * fps + 1e-6)); }

  /// Advances by dt seconds of wall time; after holding the last pose for
  /// 0.75 s it starts over (loop) or stops at the end. Within a loop range it
  /// plays from the in point to the out point and over again.
  void Advance(double dt, double duration) {
    if (!playing) return;
    time += dt * speed;
    if (HasRange(duration)) {
      const double in = RangeIn(duration), out = RangeOut(duration);
      if (time < in) time = in;
      if (time > out) {
        ++jumps;
        time = loop ? in : out;
        if (!loop) playing = false;
      }
      return;
    }
    if (time > duration + 0.75) {
      ++jumps;
      time = loop ? 0.0 : duration;
      if (!loop) playing = false;
    }
  }
  /// The time the robot is shown at: within [0, duration].
  double Shown(double duration) const { return std::clamp(time, 0.0, std::max(0.0, duration)); }
  /// The viewport's readout, "t = 1.20 / 7.02 s   (sketch: 3.00 s)": the time
  /// shown, never past the end while the last pose is held.
  std::string Readout(double duration, double sketch_duration) const {
    char buf[96];
    std::snprintf(buf, sizeof(buf), "t = %.2f / %.2f s   (sketch: %.2f s)", Shown(duration), duration, sketch_duration);
    return buf;
  }
  /// Jumps to a time (clamped to the motion) and pauses or plays.
  void Seek(double t, double duration, bool play) {
    time = std::clamp(t, 0.0, std::max(0.0, duration));
    playing = play;
    ++jumps;
  }
};

}  // namespace sketchmimic::ui
