#include "script.hpp"

#include <imgui.h>

#include <chrono>
#include <cstdio>
#include <sstream>

#include "app.hpp"
#include "io/file_util.hpp"

namespace sketchmimic::ui {

namespace {

double RealSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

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
  const double real = RealSeconds();
  if (waiting_solve_ && last_frame_real_ >= 0) {
    solve_max_frame_ms_ = std::max(solve_max_frame_ms_, 1e3 * (real - last_frame_real_));
    ++solve_frames_;
  }
  last_frame_real_ = real;
  // Key held last frame is released now.
  if (key_code_ >= 0) {
    io.KeysDown[key_code_] = false;
    io.KeyCtrl = false;
    key_code_ = -1;
  }
  // Timed drag in progress: interpolate between waypoints.
  if (!motion_.empty()) {
    const double t = now_ - motion_start_;
    size_t k = 1;
    while (k < motion_.size() && motion_[k].first < t) ++k;
    if (k >= motion_.size()) {
      mouse_x_ = motion_.back().second.first;
      mouse_y_ = motion_.back().second.second;
      motion_.clear();
      if (release_after_motion_) down_[0] = false;
    } else {
      const auto& a = motion_[k - 1];
      const auto& b = motion_[k];
      const double w = (t - a.first) / std::max(1e-9, b.first - a.first);
      mouse_x_ = static_cast<float>(a.second.first + w * (b.second.first - a.second.first));
      mouse_y_ = static_cast<float>(a.second.second + w * (b.second.second - a.second.second));
    }
  }
  // Run commands until one needs more frames.
  while (!finished_ && motion_.empty()) {
    if (wait_until_ >= 0) {
      if (now_ < wait_until_) break;
      wait_until_ = -1;
    }
    if (waiting_solve_) {
      if (app.solving()) {
        if (RealSeconds() > real_deadline_) {
          error_ = source_ + ": the solve did not finish in time";
          finished_ = true;
        }
        break;
      }
      waiting_solve_ = false;
      solve_wait_ms_ = 1e3 * (RealSeconds() - solve_wait_start_);
    }
    if (commands_.empty()) {
      finished_ = true;
      break;
    }
    const Command c = commands_.front();
    commands_.pop_front();
    if (!Step(app, io, c)) break;  // the command spans frames
  }
  io.MousePos = ImVec2(mouse_x_, mouse_y_);
  for (int b = 0; b < 3; ++b) io.MouseDown[b] = down_[b];
  if (key_code_ >= 0) {
    io.KeysDown[key_code_] = true;
    io.KeyCtrl = key_ctrl_;
  }
}

bool ScriptPlayer::Step(App& app, ImGuiIO& io, const Command& c) {
  std::istringstream in(c.text);
  std::string verb;
  in >> verb;
  const auto report = [&](const Status& s) {
    if (!s.ok()) Fail(c, s.message());
  };
  if (verb == "wait") {
    double seconds = 0;
    if (!(in >> seconds)) return Fail(c, "wait needs SECONDS"), true;
    wait_until_ = now_ + seconds;
    return false;
  }
  if (verb == "move") {
    if (!(in >> mouse_x_ >> mouse_y_)) Fail(c, "move needs X Y");
    return false;  // the move takes effect this frame
  }
  if (verb == "down" || verb == "up") {
    std::string button = "left";
    in >> button;
    down_[ButtonIndex(button)] = verb == "down";
    return false;
  }
  if (verb == "drag") {
    float x1, y1, x2, y2;
    double seconds;
    if (!(in >> x1 >> y1 >> x2 >> y2 >> seconds)) return Fail(c, "drag needs X1 Y1 X2 Y2 SECONDS"), true;
    mouse_x_ = x1;
    mouse_y_ = y1;
    down_[0] = true;
    motion_ = {{0.0, {x1, y1}}, {seconds, {x2, y2}}};
    motion_start_ = now_ + 1.0 / 60.0;  // the press registers first
    release_after_motion_ = true;
    return false;
  }
  if (verb == "stroke") {
    std::string link;
    double seconds;
    if (!(in >> link >> seconds)) return Fail(c, "stroke needs LINK SECONDS DX DY ..."), true;
    const auto start = app.LinkScreenPosition(link);
    if (!start) return Fail(c, "link '" + link + "' is not on screen"), true;
    std::vector<std::pair<float, float>> points = {{static_cast<float>(start->x()), static_cast<float>(start->y())}};
    float dx, dy;
    while (in >> dx >> dy) points.push_back({points.front().first + dx, points.front().second + dy});
    if (points.size() < 2) return Fail(c, "stroke needs at least one DX DY"), true;
    motion_.clear();
    for (size_t k = 0; k < points.size(); ++k) motion_.push_back({seconds * k / (points.size() - 1), points[k]});
    mouse_x_ = points.front().first;
    mouse_y_ = points.front().second;
    down_[0] = true;
    motion_start_ = now_ + 1.0 / 60.0;
    release_after_motion_ = true;
    return false;
  }
  if (verb == "key") {
    std::string name;
    in >> name;
    key_ctrl_ = name.rfind("ctrl+", 0) == 0;
    if (key_ctrl_) name = name.substr(5);
    if (name == "space") key_code_ = io.KeyMap[ImGuiKey_Space];
    else if (name == "delete") key_code_ = io.KeyMap[ImGuiKey_Delete];
    else if (name == "escape") key_code_ = io.KeyMap[ImGuiKey_Escape];
    else if (name == "home") key_code_ = io.KeyMap[ImGuiKey_Home];
    else if (name.size() == 1) key_code_ = std::toupper(static_cast<unsigned char>(name[0]));
    else return Fail(c, "unknown key '" + name + "'"), true;
    return false;
  }
  if (verb == "wait_solve") {
    double timeout = 60;
    in >> timeout;
    waiting_solve_ = true;
    solve_max_frame_ms_ = 0;
    solve_frames_ = 0;
    solve_wait_start_ = RealSeconds();
    real_deadline_ = RealSeconds() + timeout;
    return false;
  }
  if (verb == "set") {
    std::string name;
    double value;
    if (!(in >> name >> value)) return Fail(c, "set needs NAME VALUE"), true;
    const Document& d = app.document();
    double alpha = d.alpha, beta = d.beta, gamma = d.gamma;
    int cps = d.control_points;
    if (name == "alpha") alpha = value;
    else if (name == "beta") beta = value;
    else if (name == "gamma") gamma = value;
    else if (name == "control_points") cps = static_cast<int>(value);
    else return Fail(c, "unknown setting '" + name + "'"), true;
    app.SetWeights(alpha, beta, gamma, cps);
    return true;
  }
  if (verb == "screenshot") {
    std::string file;
    in >> file;
    app.RequestScreenshot(file);
    return false;  // taken after this frame renders
  }
  if (verb == "export") {
    std::string file, format = "csv";
    in >> file >> format;
    report(app.ExportTrajectory(file, format));
    return true;
  }
  if (verb == "export_path") {
    std::string file;
    in >> file;
    report(app.ExportPath(file));
    return true;
  }
  if (verb == "save_scene") {
    std::string file;
    in >> file;
    report(app.SaveScene(file));
    return true;
  }
  if (verb == "open_scene") {
    std::string file;
    in >> file;
    if (!app.OpenScene(file)) Fail(c, app.message());
    return true;
  }
  if (verb == "point") {
    std::string link;
    Eigen::Vector3d offset = Eigen::Vector3d::Zero();
    in >> link >> offset.x() >> offset.y() >> offset.z();
    report(app.AddPoint(link, offset));
    return true;
  }
  if (verb == "import_sketch") {
    std::string file;
    in >> file;
    report(app.ImportSketch(file));
    return true;
  }
  if (verb == "expect_smooth_solve") {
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
  if (verb == "expect_fails") {
    // expect_fails open_scene|import_sketch|open_bvh|open_robot FILE TEXT...: the operation fails
    // with a message containing TEXT and leaves the document as it was.
    std::string op, file, text;
    in >> op >> file;
    std::getline(in >> std::ws, text);
    const Document before = app.document();
    bool ok = true;
    std::string message;
    if (op == "open_scene") {
      ok = app.OpenScene(file);
      message = app.message();
    } else if (op == "import_sketch") {
      const Status s = app.ImportSketch(file);
      ok = s.ok();
      message = s.message();
    } else if (op == "open_bvh") {
      ok = app.OpenBvh(file);
      message = app.message();
    } else if (op == "open_robot") {
      ok = app.OpenRobot(file);
      message = app.message();
    } else {
      return Fail(c, "expect_fails: unknown operation '" + op + "'"), true;
    }
    if (ok) Fail(c, op + " " + file + " succeeded");
    else if (message.find(text) == std::string::npos) Fail(c, "message '" + message + "' lacks '" + text + "'");
    else if (!(app.document() == before)) Fail(c, op + " " + file + " changed the document");
    return true;
  }
  if (verb == "expect_restore_offer") {
    if (!app.has_restore_offer()) Fail(c, "no restore offer (no autosave of a crashed session was found)");
    return true;
  }
  if (verb == "expect_no_restore_offer") {
    if (app.has_restore_offer()) Fail(c, "unexpected restore offer");
    return true;
  }
  if (verb == "restore_autosave") {
    if (!app.RestoreAutosave()) Fail(c, "restore failed: " + app.message());
    return true;
  }
  if (verb == "discard_autosave") {
    app.DiscardAutosave();
    return true;
  }
  if (verb == "expect_points") {
    int n = -1;
    in >> n;
    if (app.document().DrawnPoints() != n) {
      Fail(c, "expected " + std::to_string(n) + " drawn points, have " + std::to_string(app.document().DrawnPoints()));
    }
    return true;
  }
  if (verb == "expect_result") {
    if (!app.has_current_result()) Fail(c, "no current result");
    else if (!app.result()->result.metrics.feasible) Fail(c, "the result is not feasible");
    return true;
  }
  if (verb == "quit") {
    finished_ = true;
    return false;
  }
  Fail(c, "unknown command '" + verb + "'");
  return true;
}

}  // namespace sketchmimic::ui
