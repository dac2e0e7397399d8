#include "state/messages.hpp"

#include <algorithm>

namespace sketchmimic::ui {

void MessageBoard::Set(const std::string& text, bool error, MessageTie tie) {
  text_ = text;
  error_ = error;
  tie_ = tie;
  bound_ = false;
  set_at_ = std::max(0.0, now_);
  if (text.empty()) return;
  if (log_.size() >= kLogSize) log_.erase(log_.begin());
  log_.push_back({set_at_, text, error});
}

void MessageBoard::Age(uint64_t revision, const void* view) {
  if (text_.empty()) return;
  if (!bound_) {  // the edit that set it is committed by now
    bound_ = true;
    revision_ = revision;
    view_ = view;
    return;
  }
  const bool stale = (tie_ != MessageTie::kNone && revision != revision_) ||
                     (tie_ == MessageTie::kResult && view != view_);
  const bool faded = !error_ && now_ - set_at_ > kNoteSeconds;
  if (stale || faded) text_.clear();
}

}  // namespace sketchmimic::ui
