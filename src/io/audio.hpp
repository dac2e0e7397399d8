// Music on the timeline (issue 27, item 8): an audio file decoded to float
// samples (WAV, FLAC, OGG and whatever else Debian's libsndfile reads, in the
// sndfile plug-in), its waveform as min/max peaks per bucket for drawing, and
// the beat grid a typed tempo makes. Header-only types, as the plug-in fills them.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "core/status.hpp"

namespace sketchmimic {

/// A decoded audio file: interleaved float samples in [-1, 1].
struct AudioClip {
  std::string path;
  int sample_rate = 0;
  int channels = 0;
  std::vector<float> samples;  ///< frames() * channels, interleaved.
  long frames() const { return channels > 0 ? static_cast<long>(samples.size()) / channels : 0; }
  double duration() const { return sample_rate > 0 ? static_cast<double>(frames()) / sample_rate : 0.0; }
};

/// The waveform at a fixed resolution: per bucket of `bucket_seconds`, the
/// lowest and highest sample of any channel. Drawing a span merges buckets.
struct Waveform {
  double bucket_seconds = 0.0;
  std::vector<float> low, high;
  double duration() const { return bucket_seconds * static_cast<double>(low.size()); }
  /// The lowest and highest sample over [t0, t1) seconds of the clip ({0, 0}
  /// outside it or for an empty span).
  std::pair<float, float> Range(double t0, double t1) const;
};

/// The longest clip the editor takes (20 minutes: about 400 MB of floats at 44.1 kHz stereo).
constexpr double kMaxAudioSeconds = 20.0 * 60.0;

/// Decodes the file. Errors name the file: missing, not audio, no frames,
/// longer than kMaxAudioSeconds, or samples that are not finite.
Expected<AudioClip> ReadAudioFile(const std::string& path);

/// The clip's waveform in buckets of `bucket_seconds` (> 0).
Waveform MakeWaveform(const AudioClip& clip, double bucket_seconds = 0.005);

/// A beat grid: `bpm` beats a minute, one of them at `phase` seconds of the
/// timeline. Off when bpm is 0.
struct BeatGrid {
  double bpm = 0.0;
  double phase = 0.0;
  bool on() const { return bpm > 0.0; }
  /// The beats in [t0, t1], in order (none when off; at most `max_beats`).
  std::vector<double> Beats(double t0, double t1, int max_beats = 4096) const;
  /// The beat nearest t (t itself when off).
  double Snap(double t) const;
  bool operator==(const BeatGrid& other) const = default;
};

/// The beat grid's own checks, naming the field: bpm 0 (off) or in [1, 1000],
/// a finite phase.
Status ValidateBeatGrid(const BeatGrid& grid);

}  // namespace sketchmimic
