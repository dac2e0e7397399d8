#include "platform/sdl_audio.hpp"

#include <SDL2/SDL.h>

#include <algorithm>
#include <string>

namespace sketchmimic::ui {

namespace {

class SdlSink : public AudioSink {
 public:
  explicit SdlSink(bool silent) : silent_(silent) {}
  ~SdlSink() override {
    Close();
    if (initialised_) SDL_QuitSubSystem(SDL_INIT_AUDIO);
  }

  Status Open(int rate, int channels, Fill fill) override {
    Close();
    if (!Init()) return IoError(std::string("no sound: ") + SDL_GetError());
    fill_ = std::move(fill);
    SDL_AudioSpec want{}, have{};
    want.freq = rate;
    want.format = AUDIO_F32SYS;
    want.channels = static_cast<Uint8>(channels);
    // About 10 ms a buffer (256 frames at 22.05 kHz, 512 at 44.1 or 48 kHz): the latency a frame can see.
    want.samples = static_cast<Uint16>(rate >= 32000 ? 512 : 256);
    want.callback = &SdlSink::Callback;
    want.userdata = this;
    device_ = SDL_OpenAudioDevice(nullptr, 0, &want, &have, 0);  // SDL converts to the device's format
    if (device_ == 0) return IoError(std::string("cannot open the sound device: ") + SDL_GetError());
    channels_ = channels;
    latency_ = static_cast<double>(have.samples) / have.freq;
    return Status::Ok();
  }
  void Pause(bool paused) override {
    if (device_ != 0) SDL_PauseAudioDevice(device_, paused ? 1 : 0);
  }
  double latency() const override { return latency_; }
  std::string name() const override {
    const char* driver = SDL_WasInit(SDL_INIT_AUDIO) ? SDL_GetCurrentAudioDriver() : nullptr;
    if (!driver) return "none";
    return std::string(driver) == "dummy" ? "none (silent)" : driver;
  }

 private:
  static void Callback(void* self, Uint8* stream, int bytes) {
    auto* sink = static_cast<SdlSink*>(self);
    const int frames = bytes / static_cast<int>(sizeof(float)) / std::max(1, sink->channels_);
    sink->fill_(reinterpret_cast<float*>(stream), frames);
  }
  // The system's output, else SDL's dummy driver (silent, at the same pace).
  bool Init() {
    if (initialised_) return true;
    if (silent_) SDL_SetHint(SDL_HINT_AUDIODRIVER, "dummy");
    if (SDL_InitSubSystem(SDL_INIT_AUDIO) == 0 && Probe()) return initialised_ = true;
    SDL_QuitSubSystem(SDL_INIT_AUDIO);
    SDL_SetHint(SDL_HINT_AUDIODRIVER, "dummy");
    return initialised_ = SDL_InitSubSystem(SDL_INIT_AUDIO) == 0;
  }
  // SDL_Init succeeds on ALSA without a card; whether a device opens is the test.
  static bool Probe() {
    SDL_AudioSpec want{}, have{};
    want.freq = 44100;
    want.format = AUDIO_F32SYS;
    want.channels = 2;
    want.samples = 1024;
    const SDL_AudioDeviceID d = SDL_OpenAudioDevice(nullptr, 0, &want, &have, 0);
    if (d == 0) return false;
    SDL_CloseAudioDevice(d);
    return true;
  }
  void Close() {
    if (device_ != 0) SDL_CloseAudioDevice(device_);  // waits for the callback to return
    device_ = 0;
  }

  bool silent_ = false, initialised_ = false;
  SDL_AudioDeviceID device_ = 0;
  Fill fill_;
  int channels_ = 1;
  double latency_ = 0.0;
};

}  // namespace

std::unique_ptr<AudioSink> MakeSoundDevice(bool silent) { return std::make_unique<SdlSink>(silent); }

}  // namespace sketchmimic::ui
