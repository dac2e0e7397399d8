// The editor's message line and its log (F4): what a message is about, so it
// leaves the screen when that changes; notes fade, errors stay until
// dismissed or their state changes. GL-free: the frame draws it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace sketchmimic::ui {

/// What a message is about: it leaves the screen when that changes (it stays
/// in the log).
enum class MessageTie {
  kDocument,  ///< The document as it is now (an edit, undo or robot switch ends it).
  kResult,    ///< The document and the result shown now (a new result ends it too).
  kNone,      ///< Nothing: only dismissing or fading ends it.
};

class MessageBoard {
 public:
  struct Logged {
    double time;
    std::string text;
    bool error;
  };
  static constexpr double kNoteSeconds = 8.0;  ///< A note (not an error) fades after this.
  static constexpr size_t kLogSize = 200;      ///< The log keeps the newest.

  /// The frame's time (seconds): messages set from now on are stamped with it.
  void SetTime(double now) { now_ = now; }
  /// Shows `text` ("" clears the line) and logs it.
  void Set(const std::string& text, bool error, MessageTie tie = MessageTie::kDocument);
  /// Once per frame: the first call after Set ties the message to the
  /// document `revision` and the result `view` it was set in; a later call
  /// with either changed (as its tie says), or a note older than
  /// kNoteSeconds, clears it.
  void Age(uint64_t revision, const void* view);
  void Dismiss() { text_.clear(); }
  const std::string& text() const { return text_; }
  bool error() const { return error_; }
  const std::vector<Logged>& log() const { return log_; }

 private:
  std::string text_;
  bool error_ = false;
  MessageTie tie_ = MessageTie::kDocument;
  bool bound_ = false;  ///< Tied to the state below (the frame after it was set).
  uint64_t revision_ = 0;
  const void* view_ = nullptr;
  double set_at_ = 0.0;
  double now_ = 0.0;
  std::vector<Logged> log_;  ///< Oldest first.
};

}  // namespace sketchmimic::ui
