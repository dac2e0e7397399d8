// The sound device for the music (state/music_player.hpp's AudioSink), on
// SDL2's audio subsystem alone: the system's default output (PulseAudio,
// PipeWire or ALSA). Without one (a server, CI) SDL's dummy driver pulls the
// samples at the same real-time rate in silence, so the music still sets the
// clock; SDL_AUDIODRIVER chooses a driver as usual.
#pragma once

#include <memory>

#include "state/music_player.hpp"

namespace sketchmimic::ui {

/// `silent`: SDL's dummy driver unless SDL_AUDIODRIVER names one (headless runs).
std::unique_ptr<AudioSink> MakeSoundDevice(bool silent);

}  // namespace sketchmimic::ui
