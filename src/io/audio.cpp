#include "io/audio.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "core/plugin.hpp"

namespace sketchmimic {

Expected<AudioClip> ReadAudioFile(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    return NotFound(path + (std::filesystem::exists(path, ec) ? ": not a file" : ": audio file not found"));
  }
  using Read = bool(const std::string&, double, sketchmimic::AudioClip&, std::string&) noexcept;
  static const Expected<Read*> read = PluginFunction<Read>("sndfile", "sketchmimic_read_audio");
  if (!read.ok()) return Status(read.status().code(), path + ": " + read.status().message());
  AudioClip clip;
  std::string error;
  if (!(**read)(path, kMaxAudioSeconds, clip, error)) return InvalidInput(path + ": cannot read audio: " + error);
  clip.path = path;
  if (clip.sample_rate <= 0 || clip.channels <= 0 || clip.frames() == 0) {
    return InvalidInput(path + ": the audio file has no samples");
  }
  for (float& s : clip.samples) {
    if (!std::isfinite(s)) return InvalidInput(path + ": the audio file has samples that are not numbers");
    s = std::clamp(s, -1.0f, 1.0f);
  }
  return clip;
}

Waveform MakeWaveform(const AudioClip& clip, double bucket_seconds) {
  Waveform w;
  if (!(bucket_seconds > 0.0) || clip.sample_rate <= 0 || clip.channels <= 0) return w;
  w.bucket_seconds = bucket_seconds;
  const long frames = clip.frames();
  const long per_bucket = std::max(1L, std::lround(bucket_seconds * clip.sample_rate));
  w.bucket_seconds = static_cast<double>(per_bucket) / clip.sample_rate;
  const long buckets = (frames + per_bucket - 1) / per_bucket;
  w.low.assign(static_cast<size_t>(buckets), 0.0f);
  w.high.assign(static_cast<size_t>(buckets), 0.0f);
  for (long b = 0; b < buckets; ++b) {
    const long f0 = b * per_bucket, f1 = std::min(frames, f0 + per_bucket);
    const auto first = clip.samples.begin() + f0 * clip.channels, last = clip.samples.begin() + f1 * clip.channels;
    const auto [lo, hi] = std::minmax_element(first, last);
    w.low[static_cast<size_t>(b)] = *lo;
    w.high[static_cast<size_t>(b)] = *hi;
  }
  return w;
}

std::pair<float, float> Waveform::Range(double t0, double t1) const {
  if (!(bucket_seconds > 0.0) || low.empty() || !(t1 > t0)) return {0.0f, 0.0f};
  const double n = static_cast<double>(low.size());
  const long b0 = static_cast<long>(std::clamp(std::floor(t0 / bucket_seconds), 0.0, n));
  const long b1 = static_cast<long>(std::clamp(std::ceil(t1 / bucket_seconds), 0.0, n));
  if (b1 <= b0) return {0.0f, 0.0f};
  float lo = low[static_cast<size_t>(b0)], hi = high[static_cast<size_t>(b0)];
  for (long b = b0 + 1; b < b1; ++b) {
    lo = std::min(lo, low[static_cast<size_t>(b)]);
    hi = std::max(hi, high[static_cast<size_t>(b)]);
  }
  return {lo, hi};
}

std::vector<double> BeatGrid::Beats(double t0, double t1, int max_beats) const {
  std::vector<double> beats;
  if (!on() || !(t1 >= t0) || !std::isfinite(t0) || !std::isfinite(t1)) return beats;
  const double period = 60.0 / bpm;
  for (double k = std::ceil((t0 - phase) / period - 1e-9); static_cast<int>(beats.size()) < max_beats; k += 1.0) {
    const double t = phase + k * period;
    if (t > t1 + 1e-9) break;
    beats.push_back(t);
  }
  return beats;
}

double BeatGrid::Snap(double t) const {
  if (!on()) return t;
  const double period = 60.0 / bpm;
  return phase + std::round((t - phase) / period) * period;
}

Status ValidateBeatGrid(const BeatGrid& grid) {
  if (!(grid.bpm == 0.0 || (grid.bpm >= 1.0 && grid.bpm <= 1000.0))) {
    return InvalidInput("the beat grid's bpm must be 0 (none) or in [1, 1000] beats a minute");
  }
  if (!std::isfinite(grid.phase)) return InvalidInput("the beat grid's phase must be a finite number of seconds");
  return Status::Ok();
}

}  // namespace sketchmimic
