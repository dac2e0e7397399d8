// Status and Expected<T>: how the core reports failures a user can act on.
//
// Expected failures (a bad file, an unreachable IK target, an infeasible or
// cancelled solve) are values, never exceptions: every public function of the
// core that can fail for a reason outside the programmer's control returns a
// Status or an Expected<T>. The message names the file, line or field and the
// offending value, so that a CLI can print it as one line and the editor can
// show it without losing the user's work.
#pragma once

#include <cassert>
#include <optional>
#include <string>
#include <utility>
#include <variant>

namespace sketchmimic {

enum class StatusCode {
  kOk = 0,            ///< Success.
  kInvalidInput,      ///< Input (file, argument, value) is malformed or out of range.
  kNotFound,          ///< A file, link or joint that was named does not exist.
  kIoError,           ///< Reading or writing a file failed at the operating-system level.
  kUnsupported,       ///< Input is well-formed but uses a feature we do not handle.
  kInfeasible,        ///< The problem has no solution that respects the limits.
  kNotConverged,      ///< A solver stopped (iteration limit, numerical trouble) without a solution.
  kCancelled,         ///< The caller asked the solve to stop.
  kInternal,          ///< A bug: an invariant did not hold.
};

/// One-word name of a status code, e.g. "invalid_input" (used in reports).
const char* StatusCodeName(StatusCode code);

class [[nodiscard]] Status {
 public:
  Status() = default;
  Status(StatusCode code, std::string message) : code_(code), message_(std::move(message)) {}

  static Status Ok() { return Status(); }

  bool ok() const { return code_ == StatusCode::kOk; }
  StatusCode code() const { return code_; }
  const std::string& message() const { return message_; }

  /// Returns a copy whose message is "<context>: <message>".
  Status WithContext(const std::string& context) const {
    if (ok()) return *this;
    return Status(code_, context + ": " + message_);
  }

 private:
  StatusCode code_ = StatusCode::kOk;
  std::string message_;
};

inline Status InvalidInput(std::string message) { return Status(StatusCode::kInvalidInput, std::move(message)); }
inline Status NotFound(std::string message) { return Status(StatusCode::kNotFound, std::move(message)); }
inline Status IoError(std::string message) { return Status(StatusCode::kIoError, std::move(message)); }
inline Status Unsupported(std::string message) { return Status(StatusCode::kUnsupported, std::move(message)); }
inline Status Internal(std::string message) { return Status(StatusCode::kInternal, std::move(message)); }

/// Either a value or a non-ok Status.
template <typename T>
class [[nodiscard]] Expected {
 public:
  Expected(T value) : storage_(std::move(value)) {}  // NOLINT: implicit by design
  Expected(Status status) : storage_(std::move(status)) {  // NOLINT: implicit by design
    assert(!std::get<Status>(storage_).ok() && "Expected<T> built from an ok Status");
  }

  bool ok() const { return std::holds_alternative<T>(storage_); }
  explicit operator bool() const { return ok(); }

  const Status& status() const {
    static const Status kOkStatus;
    return ok() ? kOkStatus : std::get<Status>(storage_);
  }

  T& value() & { assert(ok()); return std::get<T>(storage_); }
  const T& value() const& { assert(ok()); return std::get<T>(storage_); }
  T&& value() && { assert(ok()); return std::get<T>(std::move(storage_)); }

  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }

 private:
  std::variant<T, Status> storage_;
};

}  // namespace sketchmimic

/// Evaluates an expression returning Status; returns it from the caller if not ok.
#define SM_RETURN_IF_ERROR(expr)                 \
  do {                                           \
    ::sketchmimic::Status sm_status_ = (expr);   \
    if (!sm_status_.ok()) return sm_status_;     \
  } while (0)
