// The sndfile plug-in (core/plugin.hpp): decodes an audio file with Debian's
// libsndfile (WAV, FLAC, OGG/Vorbis, Opus, AIFF, ...) into float samples.
#include <sndfile.h>

#include <string>

#include "core/plugin.hpp"
#include "io/audio.hpp"

SKETCHMIMIC_PLUGIN_EXPORT bool sketchmimic_read_audio(const std::string& path, double max_seconds,
                                                      sketchmimic::AudioClip& out, std::string& error) noexcept {
  try {
    SF_INFO info{};
    SNDFILE* file = sf_open(path.c_str(), SFM_READ, &info);
    if (!file) {
      error = sf_strerror(nullptr);
      return false;
    }
    struct Closer {
      SNDFILE* f;
      ~Closer() { sf_close(f); }
    } closer{file};
    if (info.samplerate <= 0 || info.channels <= 0 || info.channels > 64) {
      error = "unsupported sample rate or channel count";
      return false;
    }
    if (info.frames > static_cast<sf_count_t>(max_seconds * info.samplerate)) {
      error = "longer than " + std::to_string(static_cast<int>(max_seconds / 60.0)) + " minutes";
      return false;
    }
    out.sample_rate = info.samplerate;
    out.channels = info.channels;
    out.samples.resize(static_cast<size_t>(info.frames) * static_cast<size_t>(info.channels));
    const sf_count_t read = sf_readf_float(file, out.samples.data(), info.frames);
    if (read < 0) {
      error = sf_strerror(file);
      return false;
    }
    out.samples.resize(static_cast<size_t>(read) * static_cast<size_t>(info.channels));
    return true;
  } catch (const std::exception& e) {
    error = e.what();
    return false;
  }
}
