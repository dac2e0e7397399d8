// The editor's one clock: steady seconds since an arbitrary origin, for frame
// times, solve latency and the pointer samples' timestamps.
#pragma once

#include <chrono>

namespace sketchmimic::ui {

inline double SteadySeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace sketchmimic::ui
