// The core's promise that nothing throws past its API: public entry points run
// their body through GuardApi, so an exception a dependency throws (or
// std::bad_alloc on a huge input) comes back as a Status like any failure.
#pragma once

#include <exception>
#include <new>
#include <string>

#include "core/status.hpp"

namespace sketchmimic {

template <typename Fn>
auto GuardApi(const char* what, Fn&& body) -> decltype(body()) {
  try {
    return body();
  } catch (const std::bad_alloc&) {
    return Status(StatusCode::kInternal, std::string("out of memory while ") + what);
  } catch (const std::exception& e) {
    return Status(StatusCode::kInternal, std::string("internal error while ") + what + ": " + e.what());
  } catch (...) {
    return Status(StatusCode::kInternal, std::string("internal error while ") + what);
  }
}

}  // namespace sketchmimic
