// Script commands for input from outside the editor (issue 24, item 12): a
// test moves the real pointer with xdotool under Xvfb while the script only
// slows the frames down, says where a link is on screen, waits and saves.
#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "app/app.hpp"
#include "state/clock.hpp"
#include "script/script.hpp"

namespace sketchmimic::ui {

// real_input: the script stops driving the pointer and its clock is the real one.
bool ScriptPlayer::CmdRealInput(App& app, ImGuiIO& io, const Command& c, std::istringstream& in) {
  real_input_ = true;
  return true;
}

// frame_sleep MS: every frame from now on lasts at least MS milliseconds (a slow machine, a big robot).
bool ScriptPlayer::CmdFrameSleep(App& app, ImGuiIO& io, const Command& c, std::istringstream& in) {
  double ms = 0;
  if (!(in >> ms) || !(ms >= 0 && ms <= 2000)) return Fail(c, "frame_sleep needs MS in [0, 2000]"), true;
  frame_sleep_ms_ = ms;
  return true;
}

namespace {

// "x y" into FILE whole (a reader polling for it never sees half of it).
std::string WritePosition(const std::string& file, double x, double y) {
  const std::string tmp = file + ".tmp";
  std::ofstream(tmp) << static_cast<int>(std::lround(x)) << " " << static_cast<int>(std::lround(y)) << "\n";
  std::error_code ec;
  std::filesystem::rename(tmp, file, ec);
  return ec ? "cannot write " + file + ": " + ec.message() : std::string();
}

}  // namespace

// write_link_position LINK FILE: "x y", the link's origin in window pixels.
bool ScriptPlayer::CmdWriteLinkPosition(App& app, ImGuiIO& io, const Command& c, std::istringstream& in) {
  std::string link, file;
  if (!(in >> link >> file)) return Fail(c, "write_link_position needs LINK FILE"), true;
  const auto at = app.LinkScreenPosition(link);
  if (!at) return Fail(c, "link '" + link + "' is not on screen"), true;
  const std::string error = WritePosition(file, at->x(), at->y());
  if (!error.empty()) Fail(c, error);
  return true;
}

// write_stroke_position FRACTION FILE: "x y", the active stroke's sample at
// FRACTION of its length in window pixels (grab_stroke's sample).
bool ScriptPlayer::CmdWriteStrokePosition(App& app, ImGuiIO& io, const Command& c, std::istringstream& in) {
  double fraction = 0.0;
  std::string file;
  if (!(in >> fraction >> file)) return Fail(c, "write_stroke_position needs FRACTION FILE"), true;
  const auto at = app.StrokeScreenPosition(fraction);
  if (!at) return Fail(c, "write_stroke_position: no active stroke, or that part of it is off screen"), true;
  const std::string error = WritePosition(file, at->x(), at->y());
  if (!error.empty()) Fail(c, error);
  return true;
}

// write_widget_position NAME FILE: "x y", the middle of a slider or field in window pixels.
bool ScriptPlayer::CmdWriteWidgetPosition(App& app, ImGuiIO& io, const Command& c, std::istringstream& in) {
  std::string name, file;
  if (!(in >> name >> file)) return Fail(c, "write_widget_position needs NAME FILE"), true;
  Eigen::Vector4d r;
  std::string spaced = name;  // "new_take": the widget "new take"
  std::replace(spaced.begin(), spaced.end(), '_', ' ');
  if (!app.WidgetRect(name, &r) && !app.WidgetRect(spaced, &r)) return Fail(c, "no widget '" + name + "' on screen"), true;
  const std::string error = WritePosition(file, 0.5 * (r[0] + r[2]), 0.5 * (r[1] + r[3]));
  if (!error.empty()) Fail(c, error);
  return true;
}

// wait_file FILE [TIMEOUT]: frames go on until FILE exists (real time, 60 s by default).
bool ScriptPlayer::CmdWaitFile(App& app, ImGuiIO& io, const Command& c, std::istringstream& in) {
  double timeout = 60;
  if (!(in >> waited_file_)) return Fail(c, "wait_file needs FILE [TIMEOUT]"), true;
  in >> timeout;
  if (!(timeout > 0 && timeout <= 3600)) return Fail(c, "wait_file's TIMEOUT must be in (0, 3600] s"), true;
  file_deadline_ = SteadySeconds() + timeout;
  waited_file_line_ = c.line;
  return false;
}

bool ScriptPlayer::WaitingFile() {
  if (waited_file_.empty()) return false;
  std::error_code ec;
  if (std::filesystem::exists(waited_file_, ec)) {
    waited_file_.clear();
    return false;
  }
  if (SteadySeconds() > file_deadline_) {
    error_ = source_ + ":" + std::to_string(waited_file_line_) + ": " + waited_file_ + " did not appear in time";
    finished_ = true;
    waited_file_.clear();
  }
  return true;
}

// wait_input [TIMEOUT]: frames go on until every key, character and button
// the window reported has reached ImGui (real time, 60 s by default).
bool ScriptPlayer::CmdWaitInput(App& app, ImGuiIO& io, const Command& c, std::istringstream& in) {
  double timeout = 60;
  in >> timeout;
  if (!(timeout > 0 && timeout <= 3600)) return Fail(c, "wait_input's TIMEOUT must be in (0, 3600] s"), true;
  input_deadline_ = SteadySeconds() + timeout;
  waited_input_line_ = c.line;
  return false;
}

bool ScriptPlayer::WaitingInput() {
  if (input_deadline_ < 0.0) return false;
  if (!input_ || input_->empty()) {
    input_deadline_ = -1.0;
    return false;
  }
  if (SteadySeconds() > input_deadline_) {
    error_ = source_ + ":" + std::to_string(waited_input_line_) + ": the input queue did not empty in time";
    finished_ = true;
    input_deadline_ = -1.0;
  }
  return true;
}

void ScriptPlayer::SleepOutTheFrame() {
  if (frame_sleep_ms_ <= 0.0) return;
  const double until = frame_started_real_ + 1e-3 * frame_sleep_ms_;
  const double left = until - SteadySeconds();
  if (left > 0) std::this_thread::sleep_for(std::chrono::duration<double>(left));
}

}  // namespace sketchmimic::ui
