#include "script/script.hpp"

#include <imgui.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "app/app.hpp"
#include "state/clock.hpp"
#include "core/file_util.hpp"

namespace sketchmimic::ui {

namespace {

int ButtonIndex(const std::string& name) {
  if (name == "right") return 1;
  if (name == "middle") return 2;
  return 0;
}

}  // namespace

Expected<ScriptPlayer> ScriptPlayer::Load(const std::string& path) {
  auto text = ReadFile(path, size_t(16) << 20);
  if (!text.ok()) return text.status();
  ScriptPlayer player;
  player.source_ = path;
  std::istringstream in(*text);
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    const size_t start = line.find_first_not_of(" \t\r");
    if (start == std::string::npos || line[start] == '#') continue;
    player.commands_.push_back(Command{number, line.substr(start)});
  }
  return player;
}

void ScriptPlayer::Fail(const Command& c, const std::string& why) {
  error_ = source_ + ":" + std::to_string(c.line) + ": " + why;
  finished_ = true;
}

void ScriptPlayer::BeforeFrame(App& app, ImGuiIO& io) {
  const double real = SteadySeconds();
  frame_started_real_ = real;
  if (waiting_solve_ && last_frame_real_ >= 0) {
    solve_max_frame_ms_ = std::max(solve_max_frame_ms_, 1e3 * (real - last_frame_real_));
    ++solve_frames_;
  }
  last_frame_real_ = real;
  io.DeltaTime = static_cast<float>(frame_step_);
  // Held keys whose time is up are released (last pressed, first released).
  for (auto it = releases_.begin(); it != releases_.end();) {
    if (now_ + 1e-9 < it->first) {
      ++it;
      continue;
    }
    for (auto k = it->second.rbegin(); k != it->second.rend(); ++k) input_->Key(*k, false);
    it = releases_.erase(it);
  }
  // Timed drag in progress: interpolate between waypoints, and report the
  // moves in between as a mouse does (every 8 ms, whatever the frame rate).
  if (!motion_.empty()) {
    PushPointerSamples();
    const double t = now_ - motion_start_;
    const auto [x, y] = MotionAt(t);
    mouse_x_ = x;
    mouse_y_ = y;
    if (t >= motion_.back().first) {
      motion_.clear();
      if (release_after_motion_) down_[0] = false;
    }
  }
  // Run commands until one needs more frames.
  while (!finished_ && motion_.empty()) {
    if (wait_until_ >= 0) {
      if (now_ < wait_until_) break;
      wait_until_ = -1;
    }
    if (WaitingPreviews(app) || WaitingFile() || WaitingInput() || WaitingVideo(app)) break;
    if (waiting_solve_) {
      if (app.solving() || app.state().comparing() || app.state().replaying()) {
        if (SteadySeconds() > real_deadline_) {
          error_ = source_ + ": the solve did not finish in time";
          finished_ = true;
        }
        break;
      }
      waiting_solve_ = false;
      solve_wait_ms_ = 1e3 * (SteadySeconds() - solve_wait_start_);
    }
    if (commands_.empty()) {
      finished_ = true;
      break;
    }
    const Command c = commands_.front();
    commands_.pop_front();
    if (!Step(app, io, c)) break;  // the command spans frames
  }
  if (real_input_) return;  // the pointer is the window's own
  io.MousePos = ImVec2(mouse_x_, mouse_y_);
  for (int b = 0; b < 3; ++b) io.MouseDown[b] = down_[b];
}

bool ScriptPlayer::Step(App& app, ImGuiIO& io, const Command& c) {
  using Handler = bool (ScriptPlayer::*)(App&, ImGuiIO&, const Command&, std::istringstream&);
  static const std::map<std::string, Handler> kCommands = {
      {"wait", &ScriptPlayer::CmdWait},
      {"move", &ScriptPlayer::CmdMove},
      {"down", &ScriptPlayer::CmdDown},
      {"up", &ScriptPlayer::CmdDown},
      {"drag", &ScriptPlayer::CmdDrag},
      {"wait_previews", &ScriptPlayer::CmdWaitPreviews},
      {"stroke", &ScriptPlayer::CmdStroke},
      {"key", &ScriptPlayer::CmdKey},
      {"hold", &ScriptPlayer::CmdHold},
      {"frame_rate", &ScriptPlayer::CmdFrameRate},
      {"expect", &ScriptPlayer::CmdExpect},
      {"expect_robot", &ScriptPlayer::CmdExpectRobot},
      {"expect_status", &ScriptPlayer::CmdExpectStatus},
      {"expect_message", &ScriptPlayer::CmdExpectMessage},
      {"expect_no_message", &ScriptPlayer::CmdExpectNoMessage},
      {"undo", &ScriptPlayer::CmdUndo},
      {"wait_solve", &ScriptPlayer::CmdWaitSolve},
      {"obstacle", &ScriptPlayer::CmdObstacle},
      {"set", &ScriptPlayer::CmdSet},
      {"view", &ScriptPlayer::CmdView},
      {"pause_at", &ScriptPlayer::CmdPauseAt},
      {"screenshot", &ScriptPlayer::CmdScreenshot},
      {"export", &ScriptPlayer::CmdExport},
      {"export_path", &ScriptPlayer::CmdExportPath},
      {"save_scene", &ScriptPlayer::CmdSaveScene},
      {"open_scene", &ScriptPlayer::CmdOpenScene},
      {"open_robot", &ScriptPlayer::CmdOpenRobot},
      {"point", &ScriptPlayer::CmdPoint},
      {"import_sketch", &ScriptPlayer::CmdImportSketch},
      {"expect_smooth_solve", &ScriptPlayer::CmdExpectSmoothSolve},
      {"expect_fails", &ScriptPlayer::CmdExpectFails},
      {"expect_restore_offer", &ScriptPlayer::CmdExpectRestoreOffer},
      {"expect_no_restore_offer", &ScriptPlayer::CmdExpectNoRestoreOffer},
      {"restore_autosave", &ScriptPlayer::CmdRestoreAutosave},
      {"discard_autosave", &ScriptPlayer::CmdDiscardAutosave},
      {"expect_points", &ScriptPlayer::CmdExpectPoints},
      {"expect_no_clipping", &ScriptPlayer::CmdExpectNoClipping},
      {"expect_timeline", &ScriptPlayer::CmdExpectTimeline},
      {"expect_view", &ScriptPlayer::CmdExpectView},
      {"expect_time", &ScriptPlayer::CmdExpectTime},
      {"grab_stroke", &ScriptPlayer::CmdGrabStroke},
      {"drag_handle", &ScriptPlayer::CmdDragHandle},
      {"expect_grown", &ScriptPlayer::CmdExpectGrown},
      {"expect_time_aware", &ScriptPlayer::CmdExpectTimeAware}, {"wait_status", &ScriptPlayer::CmdWaitStatus},
      {"expect_plot", &ScriptPlayer::CmdExpectPlot},
      {"expect_result", &ScriptPlayer::CmdExpectResult},
      {"expect_music_sync", &ScriptPlayer::CmdExpectMusicSync},
      {"smooth_timing", &ScriptPlayer::CmdSmoothTiming},
      {"pin", &ScriptPlayer::CmdPin},
      {"drag_obstacle", &ScriptPlayer::CmdDragObstacle},
      {"expect_obstacle", &ScriptPlayer::CmdExpectObstacle},
      {"expect_pin", &ScriptPlayer::CmdExpectPin},
      {"take", &ScriptPlayer::CmdTake},
      {"video", &ScriptPlayer::CmdVideo},
      {"expect_takes", &ScriptPlayer::CmdExpectTakes},
      {"expect_compare", &ScriptPlayer::CmdExpectCompare}, {"expect_replay", &ScriptPlayer::CmdExpectReplay},
      {"stance", &ScriptPlayer::CmdStance}, {"expect_balance", &ScriptPlayer::CmdExpectBalance},
      {"drag_slider", &ScriptPlayer::CmdDragSlider},
      {"expect_stroke_samples", &ScriptPlayer::CmdExpectStrokeSamples},
      {"expect_previews", &ScriptPlayer::CmdExpectPreviews},
      {"expect_drawing_fits", &ScriptPlayer::CmdExpectDrawingFits},
      {"move_to_slider", &ScriptPlayer::CmdMoveToSlider},
      {"type", &ScriptPlayer::CmdType},
      {"dialog", &ScriptPlayer::CmdDialog},
      {"dialog_choose", &ScriptPlayer::CmdDialogChoose},
      {"expect_dialog", &ScriptPlayer::CmdExpectDialog},
      {"real_input", &ScriptPlayer::CmdRealInput},
      {"frame_sleep", &ScriptPlayer::CmdFrameSleep},
      {"write_link_position", &ScriptPlayer::CmdWriteLinkPosition},
      {"write_widget_position", &ScriptPlayer::CmdWriteWidgetPosition},
      {"write_stroke_position", &ScriptPlayer::CmdWriteStrokePosition},
      {"wait_input", &ScriptPlayer::CmdWaitInput},
      {"wait_file", &ScriptPlayer::CmdWaitFile},
      {"quit", &ScriptPlayer::CmdQuit},
  };
  std::istringstream in(c.text);
  std::string verb;
  in >> verb;
  const auto it = kCommands.find(verb);
  if (it == kCommands.end()) {
    Fail(c, "unknown command '" + verb + "'");
    return true;
  }
  return (this->*(it->second))(app, io, c, in);
}

void ScriptPlayer::Report(const Command& c, const Status& s) {
  if (!s.ok()) Fail(c, s.message());
}

bool ScriptPlayer::CmdWait(App& app, ImGuiIO& io, const Command& c, std::istringstream& in) {
  double seconds = 0;
  if (!(in >> seconds) || !(seconds >= 0 && seconds <= 3600)) return Fail(c, "wait needs SECONDS in [0, 3600]"), true;
  wait_until_ = now() + seconds;
  return false;
}

bool ScriptPlayer::CmdMove(App& app, ImGuiIO& io, const Command& c, std::istringstream& in) {
  if (!(in >> mouse_x_ >> mouse_y_)) Fail(c, "move needs X Y");
  return false;  // the move takes effect this frame
}

bool ScriptPlayer::CmdDown(App& app, ImGuiIO& io, const Command& c, std::istringstream& in) {
  std::string button = "left";
  in >> button;
  down_[ButtonIndex(button)] = c.text.rfind("down", 0) == 0;
  return false;
}

bool ScriptPlayer::CmdDrag(App& app, ImGuiIO& io, const Command& c, std::istringstream& in) {
  float x1, y1, x2, y2;
  double seconds;
  if (!(in >> x1 >> y1 >> x2 >> y2 >> seconds) || !(seconds >= 0 && seconds <= 3600)) {
    return Fail(c, "drag needs X1 Y1 X2 Y2 SECONDS (SECONDS in [0, 3600])"), true;
  }
  mouse_x_ = x1;
  mouse_y_ = y1;
  down_[0] = true;
  motion_ = {{0.0, {x1, y1}}, {seconds, {x2, y2}}};
  motion_start_ = now_ + frame_step_;  // the press registers first
  release_after_motion_ = true;
  return false;
}

bool ScriptPlayer::CmdStroke(App& app, ImGuiIO& io, const Command& c, std::istringstream& in) {
  std::string link;
  double seconds;
  if (!(in >> link >> seconds) || !(seconds > 0 && seconds <= 3600)) {
    return Fail(c, "stroke needs LINK SECONDS DX DY ... (SECONDS in (0, 3600])"), true;
  }
  // LINK@DX,DY: the press that many pixels from the link's origin.
  float px = 0.0f, py = 0.0f;
  if (const size_t at = link.find('@'); at != std::string::npos) {
    if (std::sscanf(link.c_str() + at + 1, "%f,%f", &px, &py) != 2) return Fail(c, "stroke's LINK@DX,DY is malformed"), true;
    link.resize(at);
  }
  const auto start = app.LinkScreenPosition(link);
  if (!start) return Fail(c, "link '" + link + "' is not on screen"), true;
  std::vector<std::pair<float, float>> points = {{static_cast<float>(start->x()) + px, static_cast<float>(start->y()) + py}};
  float dx, dy;
  while (in >> dx >> dy) points.push_back({points.front().first + dx, points.front().second + dy});
  if (points.size() < 2) return Fail(c, "stroke needs at least one DX DY"), true;
  motion_.clear();
  for (size_t k = 0; k < points.size(); ++k) motion_.push_back({seconds * k / (points.size() - 1), points[k]});
  mouse_x_ = points.front().first;
  mouse_y_ = points.front().second;
  down_[0] = true;
  motion_start_ = now_ + frame_step_;
  release_after_motion_ = true;
  return false;
}

std::vector<int> ScriptPlayer::KeyCodes(const ImGuiIO& io, const std::string& text) const {
  std::vector<int> codes;
  std::string name = text;
  for (const auto& [prefix, code] : {std::pair<const char*, int>{"ctrl+", 341}, {"shift+", 340}, {"alt+", 342}}) {
    const std::string p = prefix;
    if (name.rfind(p, 0) == 0) {
      codes.push_back(code);
      name = name.substr(p.size());
    }
  }
  // A second modifier after the first (ctrl+shift+z).
  if (name.rfind("shift+", 0) == 0) {
    codes.push_back(340);
    name = name.substr(6);
  }
  int key = -1;
  if (name == "space") key = io.KeyMap[ImGuiKey_Space];
  else if (name == "enter") key = io.KeyMap[ImGuiKey_Enter];
  else if (name == "delete") key = io.KeyMap[ImGuiKey_Delete];
  else if (name == "escape") key = io.KeyMap[ImGuiKey_Escape];
  else if (name == "home") key = io.KeyMap[ImGuiKey_Home];
  else if (name == "left" || name == "right") key = io.KeyMap[name == "left" ? ImGuiKey_LeftArrow : ImGuiKey_RightArrow];
  else if (name == "f1") key = 290;  // GLFW_KEY_F1
  else if (name == "f3") key = 292;
  else if (name == "f4") key = 293;
  else if (name.size() == 1) key = std::toupper(static_cast<unsigned char>(name[0]));
  if (key < 0) return {};
  codes.push_back(key);
  return codes;
}

// A tap: every event of the key within one frame, as a quick press at a low frame rate gives.
bool ScriptPlayer::CmdKey(App& app, ImGuiIO& io, const Command& c, std::istringstream& in) {
  std::string name;
  in >> name;
  const std::vector<int> codes = KeyCodes(io, name);
  if (codes.empty() || !input_) return Fail(c, "unknown key '" + name + "'"), true;
  for (int k : codes) input_->Key(k, true);
  for (auto k = codes.rbegin(); k != codes.rend(); ++k) input_->Key(*k, false);
  return false;
}

bool ScriptPlayer::CmdHold(App& app, ImGuiIO& io, const Command& c, std::istringstream& in) {
  std::string name;
  double seconds = 0;
  if (!(in >> name >> seconds) || !(seconds > 0 && seconds <= 3600)) return Fail(c, "hold needs NAME SECONDS in (0, 3600]"), true;
  const std::vector<int> codes = KeyCodes(io, name);
  if (codes.empty() || !input_) return Fail(c, "unknown key '" + name + "'"), true;
  for (int k : codes) input_->Key(k, true);
  releases_.push_back({now_ + seconds, codes});
  wait_until_ = now_ + seconds;
  return false;
}

bool ScriptPlayer::CmdFrameRate(App& app, ImGuiIO& io, const Command& c, std::istringstream& in) {
  double fps = 0;
  if (!(in >> fps) || !(fps >= 1 && fps <= 1000)) return Fail(c, "frame_rate needs FPS in [1, 1000]"), true;
  frame_step_ = 1.0 / fps;
  return true;
}

bool ScriptPlayer::CmdExpect(App& app, ImGuiIO& io, const Command& c, std::istringstream& in) {
  std::string name;
  double value = 0;
  if (!(in >> name >> value)) return Fail(c, "expect needs NAME VALUE"), true;
  const Document& d = app.document();
  double actual = 0;
  if (name == "alpha") actual = d.settings.alpha;
  else if (name == "beta") actual = d.settings.beta;
  else if (name == "gamma") actual = d.settings.gamma;
  else if (name == "control_points") actual = d.settings.control_points;
  else if (name == "playing") actual = app.playing() ? 1 : 0;
  else if (name == "limit_scale") actual = d.settings.limit_scale;
  else if (name == "weight") {
    if (d.active_point < 0) return Fail(c, "expect weight: no point is active"), true;
    actual = d.points[d.active_point].weight;
  }
  else if (name == "shortcuts") actual = app.shortcuts_shown() ? 1 : 0;
  else if (name == "timings") actual = app.timings_shown() ? 1 : 0;
  else if (name == "jerk_limits") actual = d.settings.jerk_limits ? 1 : 0;
  else if (name == "self_collision") actual = d.collision.self ? 1 : 0;
  else if (name == "floor") actual = d.collision.floor ? 1 : 0;
  else if (name == "collision_margin") actual = d.collision.margin;
  else if (name == "obstacles") actual = static_cast<double>(d.collision.obstacles.size());
  else if (name == "collision_free" || name == "min_distance") {
    const ResultView* view = app.state().view();
    if (!view) return Fail(c, "expect " + name + ": there is no result"), true;
    const ClearanceReport& r = view->result.metrics.clearance;
    if (!r.checked) return Fail(c, "expect " + name + ": the result was not checked for collisions"), true;
    actual = name == "collision_free" ? (r.clear() ? 1 : 0) : r.min_distance;
    if (name == "min_distance" && actual >= value) return true;  // a bound: at least VALUE
  }
  else if (name == "plot_clearance") {  // the clearance plot's smallest distance (m): at least VALUE
    const ResultView* view = app.state().view();
    if (!view || view->clearance_mm.empty()) return Fail(c, "expect plot_clearance: no clearance was sampled"), true;
    actual = 1e-3 * *std::min_element(view->clearance_mm.begin(), view->clearance_mm.end());
    if (actual >= value) return true;
  }
  else if (name == "jerk_limited" || name == "max_velocity") {
    const ResultView* view = app.state().view();
    if (!view) return Fail(c, "expect " + name + ": there is no result"), true;
    const SolveMetrics& m = view->result.metrics;
    actual = name == "jerk_limited" ? (m.jerk_limited ? 1 : 0) : m.ratios[LimitKind::kVelocity].ratio;
    if (name == "max_velocity" && actual <= value) return true;  // a bound: at most VALUE
  }
  else if (name == "min_objective" || name == "legend_speed") {  // bounds: at least VALUE
    const ResultView* view = app.state().view();
    if (!view) return Fail(c, "expect " + name + ": there is no result"), true;
    actual = name == "min_objective" ? view->result.metrics.objective : app.LegendSpeed();
    if (actual >= value) return true;
  }
  else if (name == "legend_matches_plot") {  // the legend's maximum is the speed plot's (VALUE: tolerance, m/s)
    const ResultView* view = app.state().view();
    if (!view) return Fail(c, "expect " + name + ": there is no result"), true;
    double plot = 0.0;
    for (const auto* series : {&view->speed_desired, &view->speed_executed}) {
      for (float v : *series) plot = std::max(plot, static_cast<double>(v));
    }
    actual = std::abs(app.LegendSpeed() - plot);
    if (actual <= value) return true;
  }
  else return Fail(c, "unknown setting '" + name + "'"), true;
  if (std::abs(actual - value) > 1e-9 * std::max(1.0, std::abs(value))) {
    Fail(c, "expected " + name + " " + std::to_string(value) + ", it is " + std::to_string(actual));
  }
  return true;
}

bool ScriptPlayer::CmdExpectRobot(App& app, ImGuiIO& io, const Command& c, std::istringstream& in) {
  std::string name;
  in >> name;
  const RobotModel* model = app.state().model();
  if (!model || model->name() != name) Fail(c, "expected robot '" + name + "', it is '" + (model ? model->name() : "") + "'");
  return true;
}

// expect_status TEXT...: the solve state line (the Result panel's and the viewport's) contains TEXT; "none": empty.
bool ScriptPlayer::CmdExpectStatus(App& app, ImGuiIO& io, const Command& c, std::istringstream& in) {
  std::string text;
  std::getline(in >> std::ws, text);
  const std::string status = app.state().StatusLine();
  if (text == "none" ? !status.empty() : status.find(text) == std::string::npos) {
    Fail(c, "the status is '" + status + "'");
  }
  return true;
}

bool ScriptPlayer::CmdExpectMessage(App& app, ImGuiIO& io, const Command& c, std::istringstream& in) {
  std::string text;
  std::getline(in >> std::ws, text);
  if (app.message().find(text) == std::string::npos) Fail(c, "the message is '" + app.message() + "'");
  return true;
}

// expect_no_message: nothing is shown in the message box (it may be in the log).
bool ScriptPlayer::CmdExpectNoMessage(App& app, ImGuiIO& io, const Command& c, std::istringstream& in) {
  if (!app.message().empty()) Fail(c, "the message is '" + app.message() + "'");
  return true;
}

bool ScriptPlayer::CmdUndo(App& app, ImGuiIO& io, const Command& c, std::istringstream& in) {
  app.Undo();
  return true;
}

bool ScriptPlayer::CmdWaitSolve(App& app, ImGuiIO& io, const Command& c, std::istringstream& in) {
  double timeout = 60;
  in >> timeout;
  if (!(timeout > 0 && timeout <= 3600)) return Fail(c, "wait_solve's TIMEOUT must be in (0, 3600] s"), true;
  waiting_solve_ = true;
  solve_max_frame_ms_ = 0;
  solve_frames_ = 0;
  solve_wait_start_ = SteadySeconds();
  real_deadline_ = SteadySeconds() + timeout;
  return false;
}

bool ScriptPlayer::CmdSet(App& app, ImGuiIO& io, const Command& c, std::istringstream& in) {
  std::string name;
  double value;
  if (!(in >> name >> value)) return Fail(c, "set needs NAME VALUE"), true;
  const Document& d = app.document();
  double alpha = d.settings.alpha, beta = d.settings.beta, gamma = d.settings.gamma;
  int cps = d.settings.control_points;
  if (name == "alpha") alpha = value;
  else if (name == "beta") beta = value;
  else if (name == "gamma") gamma = value;
  else if (name == "control_points") cps = static_cast<int>(value);
  else if (name == "self_collision" || name == "floor" || name == "collision_margin") {
    CollisionSettings collision = d.collision;
    if (name == "self_collision") collision.self = value != 0.0;
    if (name == "floor") collision.floor = value != 0.0;
    if (name == "collision_margin") collision.margin = value;
    app.SetCollision(collision);
    return true;
  }
  else if (SetTimeline(app, name, value)) return true;
  else if (name != "limit_scale" && name != "jerk_limits") return Fail(c, "unknown setting '" + name + "'"), true;
  if (name == "limit_scale" || name == "jerk_limits") {
    app.SetLimits(name == "limit_scale" ? value : d.settings.limit_scale,
                  name == "jerk_limits" ? value != 0.0 : d.settings.jerk_limits);
    return true;
  }
  app.SetWeights(alpha, beta, gamma, cps);
  return true;
}

// obstacle box X Y Z SX SY SZ | obstacle sphere X Y Z R: adds one (undoable).
bool ScriptPlayer::CmdObstacle(App& app, ImGuiIO& io, const Command& c, std::istringstream& in) {
  std::string kind;
  double x, y, z, a;
  if (!(in >> kind >> x >> y >> z >> a)) return Fail(c, "obstacle needs box X Y Z SX SY SZ or sphere X Y Z R"), true;
  Obstacle o;
  o.name = kind + " " + std::to_string(app.document().collision.obstacles.size() + 1);
  o.shape.frame_from_shape.translation = Eigen::Vector3d(x, y, z);
  if (kind == "box") {
    double b, h;
    if (!(in >> b >> h)) return Fail(c, "obstacle box needs X Y Z SX SY SZ"), true;
    o.shape.kind = CollisionShape::Kind::kBox;
    o.shape.box_size = Eigen::Vector3d(a, b, h);
  } else if (kind == "sphere") {
    o.shape.kind = CollisionShape::Kind::kSphere;
    o.shape.radius = a;
  } else {
    return Fail(c, "obstacle takes box or sphere, got '" + kind + "'"), true;
  }
  CollisionSettings collision = app.document().collision;
  collision.obstacles.push_back(o);
  app.SetCollision(collision);
  return true;
}

bool ScriptPlayer::CmdView(App& app, ImGuiIO& io, const Command& c, std::istringstream& in) {
  std::string what, value;
  if (!(in >> what >> value)) return Fail(c, "view needs WHAT VALUE"), true;
  Report(c, app.SetView(what, value));
  return true;
}

bool ScriptPlayer::CmdPauseAt(App& app, ImGuiIO& io, const Command& c, std::istringstream& in) {
  double t = 0.0;
  if (!(in >> t)) return Fail(c, "pause_at needs SECONDS"), true;
  app.SetPlayback(t, false);
  return true;
}

bool ScriptPlayer::CmdScreenshot(App& app, ImGuiIO& io, const Command& c, std::istringstream& in) {
  std::string file;
  in >> file;
  app.RequestScreenshot(file);
  return false;  // taken after this frame renders
}

bool ScriptPlayer::CmdExport(App& app, ImGuiIO& io, const Command& c, std::istringstream& in) {
  std::string file, format = "csv";
  double rate = 250.0;
  in >> file >> format >> rate;
  Report(c, app.ExportTrajectory(file, format, rate));
  return true;
}

bool ScriptPlayer::CmdExportPath(App& app, ImGuiIO& io, const Command& c, std::istringstream& in) {
  std::string file;
  in >> file;
  Report(c, app.ExportPath(file));
  return true;
}

bool ScriptPlayer::CmdSaveScene(App& app, ImGuiIO& io, const Command& c, std::istringstream& in) {
  std::string file;
  in >> file;
  Report(c, app.SaveScene(file));
  return true;
}

bool ScriptPlayer::CmdOpenScene(App& app, ImGuiIO& io, const Command& c, std::istringstream& in) {
  std::string file;
  in >> file;
  if (const Status s = app.OpenScene(file); !s.ok()) Fail(c, s.message());
  return true;
}

bool ScriptPlayer::CmdOpenRobot(App& app, ImGuiIO& io, const Command& c, std::istringstream& in) {
  std::string file;
  in >> file;
  if (const Status s = app.OpenRobot(file); !s.ok()) Fail(c, s.message());
  return true;
}

bool ScriptPlayer::CmdPoint(App& app, ImGuiIO& io, const Command& c, std::istringstream& in) {
  std::string link;
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  in >> link >> offset.x() >> offset.y() >> offset.z();
  Report(c, app.AddPoint(link, offset));
  return true;
}

bool ScriptPlayer::CmdImportSketch(App& app, ImGuiIO& io, const Command& c, std::istringstream& in) {
  std::string file;
  in >> file;
  Report(c, app.ImportSketch(file));
  return true;
}

bool ScriptPlayer::CmdExpectSmoothSolve(App& app, ImGuiIO& io, const Command& c, std::istringstream& in) {
  // A ratio measured in this run, not a frame time in ms: a UI thread blocked by
  // the solve draws one frame as long as the whole solve, however fast the machine.
  std::printf("smooth solve: %d frames in %.1f ms, the longest %.1f ms\n", solve_frames_, solve_wait_ms_,
              solve_max_frame_ms_);
  if (solve_frames_ < 2) {
    Fail(c, "only " + std::to_string(solve_frames_) + " frames were drawn while solving");
  } else if (solve_max_frame_ms_ > 0.5 * solve_wait_ms_) {
    Fail(c, "one frame took " + std::to_string(solve_max_frame_ms_) + " ms of the solve's " +
                std::to_string(solve_wait_ms_) + " ms: the UI waited for the solver");
  }
  return true;
}


bool ScriptPlayer::CmdDiscardAutosave(App& app, ImGuiIO& io, const Command& c, std::istringstream& in) {
  app.DiscardAutosave();
  return true;
}

bool ScriptPlayer::CmdQuit(App& app, ImGuiIO& io, const Command& c, std::istringstream& in) {
  finished_ = true;
  return false;
}

}  // namespace sketchmimic::ui
