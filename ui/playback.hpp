// Playback of the result: the time shown, play/pause, loop and speed.
#pragma once

#include <algorithm>
#include <cstdio>
#include <string>

namespace sketchmimic::ui {

struct Playback {
  bool playing = true, loop = true;
  double time = 0.0;    ///< May run up to 0.75 s past the end (the last pose is held there).
  float speed = 1.0f;

  /// Advances by dt seconds of wall time; after holding the last pose for
  /// 0.75 s it starts over (loop) or stops at the end.
  void Advance(double dt, double duration) {
    if (!playing) return;
    time += dt * speed;
    if (time > duration + 0.75) {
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
  }
};

}  // namespace sketchmimic::ui
