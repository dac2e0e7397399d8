// Script commands for the live slider (issue 13): drag a slider by its label
// with the real mouse path through ImGui, and check that results followed it.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "app/app.hpp"
#include "panels/panels.hpp"
#include "state/clock.hpp"
#include "script/script.hpp"

namespace sketchmimic::ui {

std::pair<float, float> ScriptPlayer::MotionAt(double t) const {
  size_t k = 1;
  while (k < motion_.size() && motion_[k].first < t) ++k;
  if (k >= motion_.size()) return motion_.back().second;
  const auto& a = motion_[k - 1];
  const auto& b = motion_[k];
  const double w = std::clamp((t - a.first) / std::max(1e-9, b.first - a.first), 0.0, 1.0);
  return {static_cast<float>(a.second.first + w * (b.second.first - a.second.first)),
          static_cast<float>(a.second.second + w * (b.second.second - a.second.second))};
}

void ScriptPlayer::PushPointerSamples() {
  constexpr double kMouseInterval = 0.008;  // a 125 Hz mouse
  double from = std::max(last_pointer_time_, motion_start_);
  if (from < now_ - frame_step_ - 1e-9) from = now_ - frame_step_;
  for (double t = from + kMouseInterval; t < now_ - 1e-9; t += kMouseInterval) {
    const auto [x, y] = MotionAt(t - motion_start_);
    if (input_) input_->Pointer(x, y, t);
    last_pointer_time_ = t;
  }
  // And where the pointer is now, as a mouse reports its last move of a frame.
  const double at = std::min(now_, motion_start_ + motion_.back().first);
  if (at > last_pointer_time_ + 1e-9 && at >= motion_start_) {
    const auto [x, y] = MotionAt(at - motion_start_);
    if (input_) input_->Pointer(x, y, at);
  }
  last_pointer_time_ = std::max(last_pointer_time_, now_);
}

bool ScriptPlayer::CmdDragSlider(App& app, ImGuiIO& io, const Command& c, std::istringstream& in) {
  std::string name;
  double from, to, seconds;
  if (!(in >> name >> from >> to >> seconds)) return Fail(c, "drag_slider needs NAME FROM TO SECONDS [held]"), true;
  std::string held;
  in >> held;
  if (!held.empty() && held != "held") return Fail(c, "drag_slider's last word is 'held' or nothing"), true;
  Eigen::Vector4d r;
  if (!app.WidgetRect(name, &r)) return Fail(c, "no slider '" + name + "' on screen"), true;
  const float y = static_cast<float>(0.5 * (r[1] + r[3]));
  const float x1 = static_cast<float>(r[0] + from * (r[2] - r[0])), x2 = static_cast<float>(r[0] + to * (r[2] - r[0]));
  if (!down_[0]) {  // a new press (not the held drag going on)
    previews_at_drag_ = app.state().previews_shown();
    drag_real_start_ = SteadySeconds();
  }
  std::istringstream drag(std::to_string(x1) + " " + std::to_string(y) + " " + std::to_string(x2) + " " +
                          std::to_string(y) + " " + std::to_string(seconds));
  const bool spans = CmdDrag(app, io, c, drag);
  release_after_motion_ = held.empty();
  return spans;
}

// wait_previews N [TIMEOUT]: frames go on, the mouse as it is (a held
// drag_slider), until N live results were shown since its press.
bool ScriptPlayer::CmdWaitPreviews(App& app, ImGuiIO& io, const Command& c, std::istringstream& in) {
  double timeout = 60.0;
  if (!(in >> previews_wanted_) || previews_wanted_ < 1) return Fail(c, "wait_previews needs N >= 1"), true;
  in >> timeout;
  real_deadline_ = SteadySeconds() + timeout;
  waiting_previews_line_ = c.line;
  return false;
}

// wait_status TEXT: until the status line contains TEXT (real time, at most 60 s).
bool ScriptPlayer::CmdWaitStatus(App& app, ImGuiIO& io, const Command& c, std::istringstream& in) {
  std::getline(in >> std::ws, status_wanted_);
  if (status_wanted_.empty()) return Fail(c, "wait_status needs TEXT"), true;
  real_deadline_ = SteadySeconds() + 60.0;
  waiting_previews_line_ = c.line;
  return false;
}

bool ScriptPlayer::WaitingPreviews(App& app) {
  if (!status_wanted_.empty()) {
    const std::string status = app.state().StatusLine();
    if (status.find(status_wanted_) != std::string::npos) {
      status_wanted_.clear();
      return false;
    }
    if (SteadySeconds() > real_deadline_) {
      error_ = source_ + ":" + std::to_string(waiting_previews_line_) + ": the status never said '" + status_wanted_ +
               "' (it says '" + status + "')";
      finished_ = true;
    }
    return true;
  }
  if (previews_wanted_ < 1) return false;
  if (app.state().previews_shown() - previews_at_drag_ >= previews_wanted_) {
    previews_wanted_ = 0;
    return false;
  }
  if (SteadySeconds() > real_deadline_) {
    error_ = source_ + ":" + std::to_string(waiting_previews_line_) + ": only " +
             std::to_string(app.state().previews_shown() - previews_at_drag_) + " live results, waited for " +
             std::to_string(previews_wanted_);
    finished_ = true;
  }
  return true;
}

// move_to_slider NAME FRACTION: the pointer over the slider, FRACTION of
// the way along it (then down/up taps click it).
bool ScriptPlayer::CmdMoveToSlider(App& app, ImGuiIO& io, const Command& c, std::istringstream& in) {
  std::string name;
  double at = 0.5;
  if (!(in >> name >> at)) return Fail(c, "move_to_slider needs NAME FRACTION"), true;
  Eigen::Vector4d r;
  if (!app.WidgetRect(name, &r)) return Fail(c, "no slider '" + name + "' on screen"), true;
  mouse_x_ = static_cast<float>(r[0] + at * (r[2] - r[0]));
  mouse_y_ = static_cast<float>(0.5 * (r[1] + r[3]));
  return false;
}

// type TEXT: the characters, as typed into the focused text field.
bool ScriptPlayer::CmdType(App& app, ImGuiIO& io, const Command& c, std::istringstream& in) {
  std::string text;
  if (!(in >> text)) return Fail(c, "type needs TEXT"), true;
  for (char ch : text) {
    if (input_) {
      input_->Char(static_cast<unsigned char>(ch));  // in order with the keys around it
    } else {
      io.AddInputCharacter(static_cast<unsigned char>(ch));
    }
  }
  return false;
}

bool ScriptPlayer::CmdExpectPreviews(App& app, ImGuiIO& io, const Command& c, std::istringstream& in) {
  int at_least = 0;
  if (!(in >> at_least)) return Fail(c, "expect_previews needs N"), true;
  const int shown = app.state().previews_shown() - previews_at_drag_;
  const double seconds = SteadySeconds() - drag_real_start_;
  std::printf("live slider: %d results shown while dragging, %.2f s of real time (%.1f per second)\n", shown, seconds,
              seconds > 0.0 ? shown / seconds : 0.0);
  if (shown < at_least) Fail(c, "only " + std::to_string(shown) + " live results, expected " + std::to_string(at_least));
  return true;
}

// expect_drawing_fits N: at least N stage-1 fits ran while the last stroke was
// drawn, and (N > 0) the result shown, solved after its release, started from
// them. Prints the release-to-result latency (N = 0: only that).
bool ScriptPlayer::CmdExpectDrawingFits(App& app, ImGuiIO& io, const Command& c, std::istringstream& in) {
  int at_least = 0;
  if (!(in >> at_least)) return Fail(c, "expect_drawing_fits needs N"), true;
  const EditorState& state = app.state();
  const ResultView* view = state.view();
  const int fits = state.drawing_fits();
  const bool grown = view && view->result.metrics.diagnostics.geometric_grown;
  // Fits that fell behind (a slow machine): a cold fit competed at the release.
  const bool competed = view && view->result.metrics.diagnostics.geometric_competed;
  std::printf(
      "solve while drawing: %d fits while the stroke was drawn; release to preview %.1f ms, to result %.1f ms "
      "(stage 1 %.1f ms, %d iterations, %s; stage 2 %.1f ms)\n",
      fits, state.preview_latency_ms(), state.latency_ms(), view ? view->result.metrics.diagnostics.geometric_ms : 0.0,
      view ? view->result.metrics.diagnostics.geometric_iterations : 0,
      competed ? (grown ? "grown from them, a cold fit competing" : "a cold fit competed and won")
               : grown ? "grown from them" : "NOT grown",
      view ? view->result.metrics.diagnostics.timing_ms : 0.0);
  if (fits < at_least) Fail(c, "only " + std::to_string(fits) + " fits while drawing, expected " + std::to_string(at_least));
  else if (at_least > 0 && !grown && !competed) Fail(c, "the result did not start from the fits made while drawing");
  return true;
}

bool ScriptPlayer::CmdExpectStrokeSamples(App& app, ImGuiIO& io, const Command& c, std::istringstream& in) {
  size_t at_least = 0;
  if (!(in >> at_least)) return Fail(c, "expect_stroke_samples needs N"), true;
  const Document& d = app.document();
  const size_t n = d.points.empty() ? 0 : d.points[d.active_point].stroke.size();
  std::printf("stroke: %zu samples\n", n);
  if (n < at_least) Fail(c, "the stroke has " + std::to_string(n) + " samples, expected at least " + std::to_string(at_least));
  return true;
}

bool ScriptPlayer::SetTimeline(App& app, const std::string& name, double value) {
  if (name == "onion") {
    app.set_onion_poses(static_cast<int>(value));
    return true;
  }
  if (name == "edit_stroke") {
    app.set_edit_stroke(value != 0.0);
    return true;
  }
  if (name == "export_range") {
    app.set_export_range_only(value != 0.0);
    return true;
  }
  if (name == "simulate") {
    app.state().SetSimulate(value != 0.0);
    return true;
  }
  if (name == "speed") {
    app.set_playback_speed(static_cast<float>(std::clamp(value, 0.0, 16.0)));
    return true;
  }
  if (name != "tempo" && name != "align" && name != "quality") return false;
  Document& doc = app.state().edit();
  if (name == "quality") doc.settings.time_aware = value != 0.0;
  if (name == "tempo") doc.settings.tempo = value != 0.0 ? Tempo::kSketch : Tempo::kRelative;
  if (name == "align") doc.settings.align = static_cast<StrokeAlignment>(std::clamp(static_cast<int>(value), 0, 2));
  app.state().CommitEdit();
  return true;
}

bool ScriptPlayer::CmdExpectTimeline(App& app, ImGuiIO& io, const Command& c, std::istringstream& in) {
  std::string tempo, align, which;
  if (!(in >> tempo >> align >> which) || (which != "longest" && which != "shortest")) {
    return Fail(c, "expect_timeline needs TEMPO ALIGN longest|shortest"), true;
  }
  const Document& d = app.document();
  if (tempo != TempoName(d.settings.tempo) || align != StrokeAlignmentKey(d.settings.align)) {
    return Fail(c, std::string("the timeline is tempo ") + TempoName(d.settings.tempo) + ", align " +
                       StrokeAlignmentKey(d.settings.align)),
           true;
  }
  double longest = 0.0, shortest = 1e300;
  for (const MimicTarget& p : d.points) {
    if (!p.drawn()) continue;
    longest = std::max(longest, p.stroke.duration());
    shortest = std::min(shortest, p.stroke.duration());
  }
  const ResultView* view = app.state().view();
  if (!view) return Fail(c, "expect_timeline: there is no result"), true;
  const double want = which == "longest" ? longest : shortest, got = view->result.metrics.sketch_duration;
  std::printf("timeline: the result's sketch lasts %.3f s (strokes %.3f to %.3f s)\n", got, shortest, longest);
  if (std::abs(got - want) > 1e-6) {
    Fail(c, "the result's sketch lasts " + std::to_string(got) + " s, the " + which + " stroke " + std::to_string(want));
  }
  return true;
}

bool ScriptPlayer::CmdExpectTime(App& app, ImGuiIO& io, const Command& c, std::istringstream& in) {
  std::string what;
  if (!(in >> what)) return Fail(c, "expect_time needs T or sketch F"), true;
  const ResultView* view = app.state().view();
  if (!view || view->t.empty()) return Fail(c, "expect_time: there is no result"), true;
  const double duration = view->result.trajectory.duration(), shown = app.playback().Shown(duration);
  if (what == "sketch") {
    double fraction = 0.0;
    if (!(in >> fraction)) return Fail(c, "expect_time sketch needs F"), true;
    // The sketch's clock at the shown time, from the plot samples around it.
    size_t k = 0;
    while (k + 1 < view->t.size() && view->t[k + 1] <= shown) ++k;
    const double at = view->sketch_time.empty() ? 0.0 : view->sketch_time[k] / std::max(1e-9f, view->sketch_duration);
    if (std::abs(at - fraction) > 0.01) {
      return Fail(c, "the sketch's clock is at " + std::to_string(at) + " of its length, not " + std::to_string(fraction)),
             true;
    }
  } else if (what == "inrange") {
    const Playback& p = app.playback();
    if (shown < p.RangeIn(duration) - 1e-9 || shown > p.RangeOut(duration) + 1e-9) {
      return Fail(c, "the robot is shown at " + std::to_string(shown) + " s, outside the loop range"), true;
    }
  } else {
    const double t = std::atof(what.c_str());
    if (std::abs(shown - t) > 1e-4) return Fail(c, "the robot is shown at " + std::to_string(shown) + " s"), true;
  }
  std::string range;
  if (!(in >> range)) return true;
  const Playback& p = app.playback();
  if (range == "none") {
    if (p.HasRange(duration)) Fail(c, "a loop range is set");
    return true;
  }
  const double lo = std::atof(range.c_str());
  double hi = 0.0;
  in >> hi;
  if (std::abs(p.RangeIn(duration) - lo) > 1e-4 || std::abs(p.RangeOut(duration) - hi) > 1e-4) {
    Fail(c, "the loop range is " + std::to_string(p.RangeIn(duration)) + " to " + std::to_string(p.RangeOut(duration)));
  }
  return true;
}

// grab_stroke FRACTION DX DY SECONDS: press on the active stroke's sample at
// FRACTION of its length (on screen) and drag it by DX DY pixels.
bool ScriptPlayer::CmdGrabStroke(App& app, ImGuiIO& io, const Command& c, std::istringstream& in) {
  double fraction = 0.0, dx = 0.0, dy = 0.0, seconds = 0.0;
  if (!(in >> fraction >> dx >> dy >> seconds)) return Fail(c, "grab_stroke needs FRACTION DX DY SECONDS"), true;
  const auto at = app.StrokeScreenPosition(fraction);
  if (!at) return Fail(c, "grab_stroke: no active stroke, or that part of it is off screen"), true;
  std::istringstream drag(std::to_string(at->x()) + " " + std::to_string(at->y()) + " " + std::to_string(at->x() + dx) +
                          " " + std::to_string(at->y() + dy) + " " + std::to_string(seconds));
  return CmdDrag(app, io, c, drag);
}

// drag_handle K DX SECONDS: drag the stroke timing graph's handle K sideways.
bool ScriptPlayer::CmdDragHandle(App& app, ImGuiIO& io, const Command& c, std::istringstream& in) {
  int k = 0;
  double dx = 0.0, seconds = 0.0;
  if (!(in >> k >> dx >> seconds)) return Fail(c, "drag_handle needs K DX SECONDS"), true;
  Eigen::Vector4d r;
  if (!app.WidgetRect("stroke_handle " + std::to_string(k), &r)) return Fail(c, "no timing handle " + std::to_string(k)), true;
  const double x = 0.5 * (r[0] + r[2]), y = 0.5 * (r[1] + r[3]);
  std::istringstream drag(std::to_string(x) + " " + std::to_string(y) + " " + std::to_string(x + dx) + " " +
                          std::to_string(y) + " " + std::to_string(seconds));
  return CmdDrag(app, io, c, drag);
}

// expect_time_aware N: the result is the time-aware path stage's, after at
// least N outer steps, with a lower J than the decoupled solve it started from.
bool ScriptPlayer::CmdExpectTimeAware(App& app, ImGuiIO& io, const Command& c, std::istringstream& in) {
  int at_least = 0;
  if (!(in >> at_least)) return Fail(c, "expect_time_aware needs N"), true;
  const ResultView* view = app.state().view();
  if (!view) return Fail(c, "expect_time_aware: there is no result"), true;
  const SolveMetrics& m = view->result.metrics;
  std::printf("time-aware path: J %.5g from %.5g in %d outer steps, %.1f ms\n", m.objective, m.decoupled_objective,
              m.outer_iterations, m.diagnostics.total_ms);
  if (!(m.decoupled_objective > 0.0)) return Fail(c, "the result is not a time-aware one"), true;
  if (m.outer_iterations < at_least) Fail(c, "it took " + std::to_string(m.outer_iterations) + " outer steps");
  if (m.outer_iterations > 0 && !(m.objective < m.decoupled_objective)) Fail(c, "J did not fall");
  return true;
}

// expect_grown 0|1: the result's stage 1 started from an earlier path (a fit
// while drawing, or the last solve for a stroke edited in place).
bool ScriptPlayer::CmdExpectGrown(App& app, ImGuiIO& io, const Command& c, std::istringstream& in) {
  int want = 0;
  if (!(in >> want)) return Fail(c, "expect_grown needs 0 or 1"), true;
  const ResultView* view = app.state().view();
  if (!view) return Fail(c, "expect_grown: there is no result"), true;
  const bool grown = view->result.metrics.diagnostics.geometric_grown;
  std::printf("stroke edit: stage 1 %s, %d iterations, %.1f ms\n", grown ? "grown from the last path" : "from IK",
              view->result.metrics.diagnostics.geometric_iterations, view->result.metrics.diagnostics.geometric_ms);
  if (grown != (want != 0)) Fail(c, grown ? "the result was grown" : "the result was not grown from the last path");
  return true;
}

// expect_plot TEXT|moving: the plotted joint's name contains TEXT, or it is
// the joint that moves most in the result (and it moves).
bool ScriptPlayer::CmdExpectPlot(App& app, ImGuiIO& io, const Command& c, std::istringstream& in) {
  std::string what;
  if (!(in >> what)) return Fail(c, "expect_plot needs TEXT or moving"), true;
  const RobotModel* model = app.state().model();
  const ResultView* view = app.state().view();
  if (!model || !view) return Fail(c, "expect_plot: there is no result"), true;
  const int j = app.plotted_joint();
  const std::string name = model->DofName(j);
  std::printf("plot: joint %s\n", name.c_str());
  if (what != "moving") {
    if (name.find(what) == std::string::npos) Fail(c, "the plotted joint is " + name);
    return true;
  }
  const auto range = [&](int k) {
    const auto [lo, hi] = std::minmax_element(view->q[k].begin(), view->q[k].end());
    return *hi - *lo;
  };
  for (int k = 0; k < static_cast<int>(view->q.size()); ++k) {
    if (range(k) > range(j) + 1e-6f) return Fail(c, name + " is plotted, " + model->DofName(k) + " moves more"), true;
  }
  if (!(range(j) > 0.05f)) Fail(c, "the plotted joint " + name + " barely moves");
  return true;
}

bool ScriptPlayer::CmdExpectView(App& app, ImGuiIO& io, const Command& c, std::istringstream& in) {
  std::string from, projection;
  if (!(in >> from >> projection) || (projection != "perspective" && projection != "orthographic")) {
    return Fail(c, "expect_view needs front|side|top|any perspective|orthographic"), true;
  }
  const OrbitCamera& camera = app.camera();
  Eigen::Vector3d want = Eigen::Vector3d::Zero();
  if (from == "front") want = Eigen::Vector3d::UnitY();
  else if (from == "side") want = -Eigen::Vector3d::UnitX();
  else if (from == "top") want = -Eigen::Vector3d::UnitZ();
  else if (from != "any") return Fail(c, "unknown view '" + from + "'"), true;
  const Eigen::Vector3d f = camera.Forward();
  if (from != "any" && (f - want).norm() > 1e-3) {
    return Fail(c, "the camera looks along (" + std::to_string(f.x()) + ", " + std::to_string(f.y()) + ", " +
                       std::to_string(f.z()) + "), not the " + from + " view"),
           true;
  }
  if (camera.orthographic != (projection == "orthographic")) {
    Fail(c, std::string("the projection is ") + (camera.orthographic ? "orthographic" : "perspective"));
  }
  return true;
}

// expect_result [retimed|refitted]: a current, feasible result; "retimed":
// its path was not fitted again (stage 1 ran no iteration for it),
// "refitted": it was.
// The music sounds and the robot shows the time of the sample being heard:
// from what the device pulled since the music last moved (an account apart
// from the player's clock), within a frame at 30 fps. Prints both.
bool ScriptPlayer::CmdExpectMusicSync(App& app, ImGuiIO& io, const Command& c, std::istringstream& in) {
  const MusicPlayer& music = app.music();
  const DecodedAudio* audio = app.state().audio().audio();
  if (!audio) return Fail(c, "no music decoded"), true;
  if (!music.sounding()) return Fail(c, "the music is silent: " + music.error()), true;
  // Both taken when the frame set the robot's time (a check a frame later
  // would see the device a frame on).
  const double robot = music.followed_robot_time(), device = music.followed_device_time();
  std::printf("music sync: robot %.4f s, audio %.4f s (device %s, %.1f ms buffer)\n", robot, device,
              music.device().c_str(), 1e3 * music.latency());
  if (!(std::abs(robot - device) <= 1.0 / 30.0)) {
    Fail(c, "the robot shows " + std::to_string(robot) + " s while the music plays " + std::to_string(device) + " s");
  } else if (app.playback().time != robot) {
    Fail(c, "the robot's time " + std::to_string(app.playback().time) + " s is not the music's");
  }
  return true;
}

// The Mimicked points panel's timing clean-up on the active stroke; prints
// its samples and duration before and after.
bool ScriptPlayer::CmdSmoothTiming(App& app, ImGuiIO& io, const Command& c, std::istringstream& in) {
  double strength = 0.0;
  if (!(in >> strength) || !(strength > 0.0 && strength <= 1.0)) return Fail(c, "smooth_timing needs STRENGTH in (0, 1]"), true;
  const Document& d = app.document();
  if (d.active_point < 0 || d.active_point >= static_cast<int>(d.points.size())) return Fail(c, "no active point"), true;
  const Sketch before = d.points[d.active_point].stroke;
  if (!SmoothActiveStrokeTiming(app.state(), strength)) return Fail(c, "the active point has no stroke"), true;
  const Sketch& after = app.document().points[app.document().active_point].stroke;
  std::printf("smoothed timing: %zu samples over %.3f s -> %zu over %.3f s\n", before.size(), before.duration(),
              after.size(), after.duration());
  return true;
}

// drag_obstacle I DX DY SECONDS [ctrl]: drag obstacle I (0-based) from its
// centre on screen by (DX, DY) px, with Ctrl held throughout when asked.
bool ScriptPlayer::CmdDragObstacle(App& app, ImGuiIO& io, const Command& c, std::istringstream& in) {
  int i = -1;
  double dx = 0.0, dy = 0.0, seconds = 0.0;
  std::string modifier;
  if (!(in >> i >> dx >> dy >> seconds)) return Fail(c, "drag_obstacle needs I DX DY SECONDS [ctrl]"), true;
  in >> modifier;
  const std::vector<Obstacle>& obstacles = app.document().collision.obstacles;
  if (i < 0 || i >= static_cast<int>(obstacles.size())) return Fail(c, "no obstacle " + std::to_string(i)), true;
  const auto at = app.ScreenPosition(obstacles[i].shape.frame_from_shape.translation);
  if (!at) return Fail(c, "drag_obstacle: the obstacle is off screen"), true;
  if (modifier == "ctrl") {
    const std::vector<int> codes = {341};  // GLFW_KEY_LEFT_CONTROL, as KeyCodes' "ctrl+"
    if (!input_) return Fail(c, "no keyboard"), true;
    for (int k : codes) input_->Key(k, true);
    releases_.push_back({now_ + seconds + 0.2, codes});
  }
  std::istringstream drag(std::to_string(at->x()) + " " + std::to_string(at->y()) + " " + std::to_string(at->x() + dx) +
                          " " + std::to_string(at->y() + dy) + " " + std::to_string(seconds));
  return CmdDrag(app, io, c, drag);
}

// expect_obstacle I X Y Z TOL: obstacle I's centre (m); prints it.
bool ScriptPlayer::CmdExpectObstacle(App& app, ImGuiIO& io, const Command& c, std::istringstream& in) {
  int i = -1;
  Eigen::Vector3d want;
  double tol = 0.0;
  if (!(in >> i >> want.x() >> want.y() >> want.z() >> tol)) return Fail(c, "expect_obstacle needs I X Y Z TOL"), true;
  const std::vector<Obstacle>& obstacles = app.document().collision.obstacles;
  if (i < 0 || i >= static_cast<int>(obstacles.size())) return Fail(c, "no obstacle " + std::to_string(i)), true;
  const Eigen::Vector3d p = obstacles[i].shape.frame_from_shape.translation;
  std::printf("obstacle %d at %.4f %.4f %.4f\n", i, p.x(), p.y(), p.z());
  if ((p - want).norm() > tol) Fail(c, "the obstacle is " + std::to_string((p - want).norm()) + " m from there");
  return true;
}

// pin SAMPLE SECONDS: pins the active point's stroke sample at a time (one undo step).
bool ScriptPlayer::CmdPin(App& app, ImGuiIO& io, const Command& c, std::istringstream& in) {
  int sample = -1;
  double seconds = -1.0;
  if (!(in >> sample >> seconds)) return Fail(c, "pin needs SAMPLE SECONDS"), true;
  if (app.document().active_point < 0) return Fail(c, "no active point"), true;
  app.state().AddPin(PosePin{app.document().active_point, sample, seconds});
  return true;
}

// expect_pin I met|missed: document pin I (0-based) is in the shown result, met or missed; prints when it is passed.
bool ScriptPlayer::CmdExpectPin(App& app, ImGuiIO& io, const Command& c, std::istringstream& in) {
  int i = -1;
  std::string want;
  if (!(in >> i >> want) || (want != "met" && want != "missed")) return Fail(c, "expect_pin needs I met|missed"), true;
  const std::vector<PosePin>& pins = app.document().pins;
  if (i < 0 || i >= static_cast<int>(pins.size())) return Fail(c, "there are " + std::to_string(pins.size()) + " pins"), true;
  const PinOutcome* o = app.state().PinResult(i);
  if (!o) return Fail(c, "the shown result has no outcome for pin " + std::to_string(i)), true;
  std::printf("pin %d: sample %d asked %.4f s, passed at %.4f s\n", i, pins[i].sample, pins[i].time, o->achieved);
  if (o->met() != (want == "met")) Fail(c, std::string("the pin is ") + (o->met() ? "met" : "missed"));
  return true;
}

bool ScriptPlayer::CmdExpectResult(App& app, ImGuiIO& io, const Command& c, std::istringstream& in) {
  std::string what;
  in >> what;
  if (!what.empty() && what != "retimed" && what != "refitted") {
    return Fail(c, "expect_result takes nothing, \"retimed\" or \"refitted\", got \"" + what + "\""), true;
  }
  if (!app.has_current_result()) return Fail(c, "no current result"), true;
  const SolveMetrics& m = app.result()->result.metrics;
  if (!m.feasible) Fail(c, "the result is not feasible");
  else if (what == "retimed" && m.diagnostics.geometric_iterations != 0) {
    Fail(c, "stage 1 ran " + std::to_string(m.diagnostics.geometric_iterations) + " iterations for this result");
  } else if (what == "refitted" && m.diagnostics.geometric_iterations == 0) {
    Fail(c, "stage 1 did not run for this result");
  }
  return true;
}

// expect_no_clipping: the last frame cut nothing off (App::clipped).
bool ScriptPlayer::CmdExpectNoClipping(App& app, ImGuiIO& io, const Command& c, std::istringstream& in) {
  std::string all;
  for (const std::string& what : app.clipped()) all += (all.empty() ? "" : "; ") + what;
  if (!all.empty()) Fail(c, all);
  return true;
}

// expect_points N [LINK...]: N drawn points (on these links, in order).
bool ScriptPlayer::CmdExpectPoints(App& app, ImGuiIO& io, const Command& c, std::istringstream& in) {
  int n = -1;
  in >> n;
  if (app.document().DrawnPoints() != n) {
    Fail(c, "expected " + std::to_string(n) + " drawn points, have " + std::to_string(app.document().DrawnPoints()));
    return true;
  }
  // expect_points N LINK...: and they are on these links, in order.
  const RobotModel* model = app.state().model();
  std::vector<std::string> wanted, have;
  for (std::string link; in >> link;) wanted.push_back(link);
  std::string listed;
  for (const MimicTarget& p : app.document().points) {
    have.push_back(model && p.point.link >= 0 ? model->links()[p.point.link].name : "?");
    listed += (listed.empty() ? "" : " ") + have.back();
  }
  if (!wanted.empty() && wanted != have) Fail(c, "the points are on " + listed);
  return true;
}

}  // namespace sketchmimic::ui
